#include <chrono>
#include <cstdio>
#include <filesystem>

#include "autoscan/render/render_errors.h"
#include "autoscan/render/renderer.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "command_script.h"
#include "commands.h"
#include "scene_builder.h"

namespace autoscan::app {

int RunRender(const RenderOptions& o) {
  if (std::filesystem::path(o.out).extension() != ".png") {
    throw sim::InputError("--out " + o.out + ": snapshots are PNG files; name it *.png");
  }
  CheckCameraName(o.camera);
  if (o.color != "height" && o.color != "label")
    throw sim::InputError("--color '" + o.color + "': use height or label");
  if (o.color == "label" && (!o.scan || !o.cloud.empty())) {
    throw sim::InputError(
        "--color label needs --scan and no --cloud (PCD files are read without labels)");
  }
  // EGL first: without a display nothing else is worth doing.
  render::Renderer renderer(o.width, o.height);
  sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  if (!o.pose.empty()) spec.robot.spawn = ParsePose(o.pose);
  std::vector<Eigen::Vector3f> cloud;
  std::vector<sim::SemanticClass> labels;  // with --scan: one per point
  if (!o.cloud.empty()) cloud = ReadPcdPoints(o.cloud);
  sim::Simulation simulation(spec);
  simulation.Settle();
  if (o.scan) {
    const sim::LidarSpec lidar_spec = SensorFor(spec, "");
    sim::Lidar lidar(simulation.world(), lidar_spec);
    sim::LidarScan scan;
    lidar.Sweep(simulation.vehicle().state().X_WR *
                    sim::LidarMount(lidar_spec, simulation.vehicle().model()),
                simulation.time(), scan);
    for (const sim::LidarPoint& p : scan.points) {
      cloud.push_back(p.p_W);
      labels.push_back(p.label);
    }
  }
  render::Scene scene = BuildScene(simulation.world(), simulation.vehicle());
  if (!cloud.empty()) {
    scene.points.push_back(o.color == "label" ? LabelColoredCloud(cloud, labels)
                                              : HeightColoredCloud(cloud));
  }
  const render::Camera camera =
      MakeCamera(o.camera, spec, simulation.vehicle().state().X_WR, o.width, o.height);
  const auto start = std::chrono::steady_clock::now();
  const render::Image image = renderer.Render(scene, camera);
  const double ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::filesystem::path parent = std::filesystem::absolute(o.out).parent_path();
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  render::WritePng(image, o.out,
                   {{"sim_time", std::to_string(simulation.time())},
                    {"world", spec.file},
                    {"camera", o.camera},
                    {"software", VersionString()}});
  std::printf("%s: %d x %d, %s camera, %zu points, %.0f ms (%s)\n", o.out.c_str(), o.width,
              o.height, o.camera.c_str(), cloud.size(), ms, renderer.Description().c_str());
  return 0;
}

}  // namespace autoscan::app

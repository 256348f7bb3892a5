#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/point_cloud_io.h"
#include "autoscan/sim/simulation.h"
#include "command_script.h"
#include "commands.h"

namespace autoscan::app {
namespace {

sim::ScanFrame ParseFrame(const std::string& frame) {
  if (frame == "sensor") return sim::ScanFrame::kSensor;
  if (frame == "world") return sim::ScanFrame::kWorld;
  throw core::InputError("--frame '" + frame + "': must be sensor or world");
}

}  // namespace

sim::LidarSpec SensorFor(const sim::WorldSpec& spec, const std::string& override_name) {
  if (override_name.empty()) {
    // LoadWorldSpec resolved it to a file; a spec built in code may still hold a preset name.
    if (std::filesystem::is_regular_file(spec.sensor)) return sim::LoadLidarSpec(spec.sensor);
    return sim::LoadLidarSpec(sim::ResolveLidarSpec(
        spec.sensor, std::filesystem::path(spec.file).parent_path().string()));
  }
  return sim::LoadLidarSpec(sim::ResolveLidarSpec(override_name, "."));
}

int RunScan(const ScanOptions& o) {
  sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  const sim::LidarSpec lidar_spec = SensorFor(spec, o.sensor);
  const sim::ScanFrame frame = ParseFrame(o.frame);
  spec.robot.spawn = ParsePose(o.pose);
  const std::string ext = std::filesystem::path(o.out).extension().string();
  if (ext != ".pcd" && ext != ".ply" && ext != ".bin") {
    throw core::InputError("--out " + o.out + ": use a .pcd, .ply or .bin (KITTI) file name");
  }
  const std::filesystem::path parent = std::filesystem::absolute(o.out).parent_path();
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (!std::filesystem::is_directory(parent)) {
    throw core::InputError("--out " + o.out + ": cannot create the folder " + parent.string());
  }
  sim::Simulation simulation(spec);
  simulation.Settle();
  const Eigen::Isometry3d X_WL =
      simulation.vehicle().state().X_WR * sim::LidarMount(lidar_spec, simulation.vehicle().model());
  sim::Lidar lidar(simulation.world(), lidar_spec, o.threads);
  sim::LidarScan scan;
  const auto start = std::chrono::steady_clock::now();
  lidar.Sweep(X_WL, simulation.time(), scan);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sim::WriteScan(scan, o.out, frame, X_WL);
  const Eigen::Vector3d p = X_WL.translation();
  std::printf(
      "%s: %zu returns of %zu rays (%s, %d threads, %.1f ms), sensor at (%.2f, %.2f, %.2f) m\n",
      o.out.c_str(), scan.points.size(), scan.rays, lidar_spec.name.c_str(), lidar.threads(),
      wall * 1e3, p.x(), p.y(), p.z());
  return 0;
}

}  // namespace autoscan::app

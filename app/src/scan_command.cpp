// `autoscan scan`: one LiDAR sweep from a robot pose into a point cloud file.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/point_cloud_io.h"
#include "autoscan/sim/simulation.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

sim::ScanFrame ParseFrame(const std::string& frame) {
  if (frame == "sensor") return sim::ScanFrame::kSensor;
  if (frame == "world") return sim::ScanFrame::kWorld;
  throw core::InputError("--frame '" + frame + "': must be sensor or world");
}

struct ScanOptions {
  std::string world;
  std::string pose;              // "x,y,yaw_deg"
  std::string sensor;            // spec name or file; default: the world's
  std::string out;               // .pcd, .ply or .bin
  std::string frame = "sensor";  // coordinates written: sensor or world
  int threads = 0;               // ray-casting threads, 0 = every core
};

int Run(const ScanOptions& o) {
  sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  const sim::LidarSpec lidar_spec = sim::SensorFor(spec, o.sensor);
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
  return kExitDone;
}

}  // namespace

void AddScanCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<ScanOptions>();
  CLI::App* cmd =
      Subcommand(app, "scan", "One LiDAR sweep from a robot pose; writes .pcd, .ply or KITTI .bin");
  Required(*cmd, "world", o->world, "World YAML file");
  Required(*cmd, "--pose", o->pose, "Robot pose x,y,yaw_deg (placed on the terrain)");
  Optional(*cmd, "--sensor", o->sensor,
           "Sensor preset (pandar40p, vlp16, paper) or spec file; default: the world's");
  Required(*cmd, "--out", o->out, "Point cloud file: .pcd, .ply or .bin");
  WithDefault(*cmd, "--frame", o->frame, "Coordinates to write: sensor or world");
  WithDefault(*cmd, "--threads", o->threads, "Ray-casting threads (0: every core)");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app

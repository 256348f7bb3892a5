#include "autoscan/trial/snapshot.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "autoscan/core/params.h"
#include "autoscan/core/version.h"
#include "autoscan/render/colormap.h"
#include "autoscan/render/render_errors.h"
#include "autoscan/render/renderer.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/field_cloud.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/scene.h"

namespace autoscan::trial {
namespace {

// The points to draw with what colouring needs: labels or one scalar per point.
struct CloudToDraw {
  std::vector<Eigen::Vector3f> points;
  std::vector<sim::SemanticClass> labels;
  std::vector<float> values;
};

// A cloud file in the world's coordinates: no origin shift; a sensor-frame scan placed by its
// VIEWPOINT when asked.
CloudToDraw FromFile(const std::string& file, bool apply_viewpoint, const std::string& color) {
  sim::ReadOptions read;
  read.origin = Eigen::Vector3d::Zero();
  read.apply_viewpoint = apply_viewpoint;
  sim::FieldCloud cloud = sim::ReadCloudFile(file, read);
  CloudToDraw c;
  c.points = std::move(cloud.points);
  if (color == "label") {
    for (const float v : cloud.Floats("label")) {
      c.labels.push_back(static_cast<sim::SemanticClass>(v));
    }
  } else if (color != "height") {
    c.values = cloud.Floats(color);
  }
  return c;
}

CloudToDraw FromSweep(const sim::Simulation& simulation, const sim::WorldSpec& spec,
                      const std::string& color) {
  if (color != "height" && color != "label" && color != "intensity") {
    throw core::InputError("--color " + color + " with --scan: use height, label or intensity");
  }
  const sim::LidarSpec lidar_spec = sim::SensorFor(spec);
  sim::Lidar lidar(simulation.world(), lidar_spec);
  sim::LidarScan scan;
  lidar.Sweep(
      simulation.vehicle().state().X_WR * sim::LidarMount(lidar_spec, simulation.vehicle().model()),
      simulation.time(), scan);
  CloudToDraw c;
  for (const sim::LidarPoint& p : scan.points) {
    c.points.push_back(p.p_W);
    c.labels.push_back(p.label);
    c.values.push_back(p.intensity);
  }
  return c;
}

render::PointItem Colored(const CloudToDraw& c, const std::string& color) {
  if (color == "height") return HeightColoredCloud(c.points);
  if (color == "label") return LabelColoredCloud(c.points, c.labels);
  // Confidence (1 - tau) has a fixed meaning in [0, 1]; other fields span their own range.
  // Non-finite values (NaN where a field was not computed) draw grey and stay out of the range.
  float lo = 0.0f, hi = 1.0f;
  if (color != "confidence") {
    lo = std::numeric_limits<float>::max();
    hi = -lo;
    for (const float v : c.values) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (lo > hi) lo = hi = 0.0f;
  }
  return render::ColorByValue(c.points, c.values, lo, hi);
}

// Points without a z (NaN) are put 0.1 m above the terrain.
Eigen::Vector3f OnTerrain(const Eigen::Vector3d& p, const sim::World& world) {
  double z = p.z();
  if (!std::isfinite(z)) z = world.TerrainHeight(p.x(), p.y()).value_or(0.0) + 0.1;
  return Eigen::Vector3d(p.x(), p.y(), z).cast<float>();
}

// The robot at the spec's spawn, settled; where an asked-for pose overlaps the world (a trial's
// last pose may touch a tree), placed there unsettled, with a note.
std::unique_ptr<sim::Simulation> PlacedRobot(const sim::WorldSpec& spec, bool pose_asked,
                                             std::string& note) {
  try {
    auto simulation = std::make_unique<sim::Simulation>(spec);
    simulation->Settle();
    return simulation;
  } catch (const sim::SpawnError& e) {
    if (!pose_asked || e.in_the_way().empty()) throw;
    note = "at (" + core::FormatNumber(spec.robot.spawn.x) + ", " +
           core::FormatNumber(spec.robot.spawn.y) + ") the robot overlaps " + e.in_the_way() +
           ": drawn there as asked, not settled on the ground";
    return std::make_unique<sim::Simulation>(spec, sim::SpawnCheck::kNone);
  }
}

core::Pose2 PoseOf(const TumPose& pose) {
  const Eigen::Isometry3d X(Eigen::Translation3d(pose.p) * pose.q);
  return {pose.p.x(), pose.p.y(), core::YawOf(X)};
}

// Straight down on the course and the trail, a metre of ground around them.
render::Camera CourseCamera(const std::vector<Eigen::Vector3d>& path,
                            const std::vector<TumPose>& trajectory, const Eigen::Isometry3d& X_WR,
                            int width, int height) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const Eigen::Vector3d& p : path) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  }
  for (const TumPose& pose : trajectory) {
    lo = lo.cwiseMin(pose.p.head<2>());
    hi = hi.cwiseMax(pose.p.head<2>());
  }
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(1.0);
  return TopCamera(lo - margin, hi + margin, static_cast<float>(X_WR.translation().z()), width,
                   height);
}

}  // namespace

SnapshotSummary RenderSnapshot(const SnapshotSpec& o) {
  if (std::filesystem::path(o.out).extension() != ".png") {
    throw core::InputError("--out " + o.out + ": snapshots are PNG files; name it *.png");
  }
  const bool course_camera = o.camera == "course";
  if (!course_camera) CheckCameraName(o.camera);
  if (o.color.empty()) throw core::InputError("--color: give height, label or a PCD field name");
  if (o.scan && !o.cloud.empty()) {
    throw core::InputError("--scan and --cloud: draw one of them (the sweep or the file)");
  }
  // Input files before EGL and physics, so a typo fails fast.
  CloudToDraw cloud;
  if (!o.cloud.empty()) cloud = FromFile(o.cloud, o.apply_viewpoint, o.color);
  std::vector<Eigen::Vector3d> path;
  if (!o.path.empty()) path = ReadPathCsv(o.path);
  std::vector<SiteRecord> sites;
  if (!o.sites.empty()) sites = ReadSitesCsv(o.sites);
  std::vector<TumPose> trajectory;
  if (!o.trajectory.empty()) trajectory = ReadTumTrajectory(o.trajectory);
  if (course_camera && path.empty() && trajectory.empty()) {
    throw core::InputError(
        "--camera course frames the --path and the --trajectory: give one of them (or --camera "
        "top for the world's region)");
  }
  sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  if (o.pose) {
    spec.robot.spawn = *o.pose;
  } else if (!trajectory.empty()) {
    spec.robot.spawn = PoseOf(trajectory.back());
  }
  // EGL next: without a display nothing else is worth doing.
  render::Renderer renderer(o.width, o.height);
  SnapshotSummary summary;
  const std::unique_ptr<sim::Simulation> placed =
      PlacedRobot(spec, o.pose || !trajectory.empty(), summary.note);
  const sim::Simulation& simulation = *placed;
  if (o.scan) cloud = FromSweep(simulation, spec, o.color);

  render::Scene scene = BuildScene(simulation.world(), simulation.vehicle());
  if (!cloud.points.empty()) scene.points.push_back(Colored(cloud, o.color));
  std::vector<Eigen::Vector3f> trail_W;
  for (const TumPose& pose : trajectory) trail_W.push_back(pose.p.cast<float>());
  AppendTrail(trail_W, scene);
  std::vector<Eigen::Vector3f> path_W;
  for (const Eigen::Vector3d& p : path) path_W.push_back(OnTerrain(p, simulation.world()));
  std::vector<std::pair<Eigen::Vector3f, std::string>> sites_W;
  for (const SiteRecord& s : sites)
    sites_W.emplace_back(OnTerrain(s.p, simulation.world()), s.kind);
  AppendPlan(path_W, sites_W, scene);
  if (o.overlay) {
    char line[128];
    std::snprintf(line, sizeof line, "T %.1f S   %zu POINTS", simulation.time(),
                  cloud.points.size());
    scene.overlay = {std::filesystem::path(spec.file).filename().string(), line};
    if (!sites.empty() || !path.empty()) {
      std::snprintf(line, sizeof line, "%zu SITES   PATH %zu POINTS", sites.size(), path.size());
      scene.overlay.emplace_back(line);
    }
    if (!trajectory.empty()) {
      std::snprintf(line, sizeof line, "TRAJECTORY %zu POSES TO T %.1f S", trajectory.size(),
                    trajectory.back().t);
      scene.overlay.emplace_back(line);
    }
  }
  const Eigen::Isometry3d& X_WR = simulation.vehicle().state().X_WR;
  const render::Camera camera = course_camera
                                    ? CourseCamera(path, trajectory, X_WR, o.width, o.height)
                                    : MakeCamera(o.camera, spec, X_WR, o.width, o.height);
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
                    {"software", core::VersionString()}});
  summary.points = cloud.points.size();
  summary.render_ms = ms;
  summary.renderer = renderer.Description();
  return summary;
}

}  // namespace autoscan::trial

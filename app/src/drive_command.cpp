#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/point_cloud_io.h"
#include "autoscan/sim/simulation.h"
#include "command_script.h"
#include "commands.h"
#include "trial_log.h"
#include "trial_recorder.h"

namespace autoscan::app {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnInterrupt(int) { g_interrupted = true; }

nlohmann::json PoseJson(const sim::VehicleState& s) {
  const Eigen::Vector3d p = s.X_WR.translation();
  const Eigen::Vector3d rpy = core::RpyFromRotation(s.X_WR.linear());
  return {{"x", p.x()},
          {"y", p.y()},
          {"z", p.z()},
          {"roll", rpy.x()},
          {"pitch", rpy.y()},
          {"yaw", rpy.z()},
          {"speed", s.v_W.norm()},
          {"upright", s.upright}};
}

// Saves each finished LiDAR revolution as DIR/scan_NNNNNN.pcd (sensor frame, each point as
// measured at its own time; VIEWPOINT = the sensor pose at the revolution's end) and lists
// them in DIR/scans.csv.
class RevolutionWriter {
 public:
  RevolutionWriter(const sim::World& world, const sim::LidarSpec& spec,
                   const sim::RobotModel& robot, std::string dir, int threads)
      : lidar_(world, spec, threads), X_RL_(sim::LidarMount(spec, robot)), dir_(std::move(dir)) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (!std::filesystem::is_directory(dir_))
      throw core::InputError("--scans " + dir_ + ": cannot create the folder");
    index_ = "index,file,start_time,end_time,points,x,y,z,qx,qy,qz,qw\n";
  }
  /// True when a revolution finished (and was written).
  bool Update(const Eigen::Isometry3d& X_WR, double time) {
    const Eigen::Isometry3d X_WL = X_WR * X_RL_;
    if (!lidar_.Update(X_WL, time)) return false;
    const sim::LidarScan& scan = lidar_.revolution();
    char name[32];
    std::snprintf(name, sizeof name, "scan_%06llu.pcd",
                  static_cast<unsigned long long>(scan.index));
    sim::WriteScan(scan, (std::filesystem::path(dir_) / name).string(), sim::ScanFrame::kSensor,
                   X_WL);
    const Eigen::Quaterniond q(X_WL.linear());
    char row[256];
    std::snprintf(row, sizeof row, "%llu,%s,%.6f,%.6f,%zu,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f\n",
                  static_cast<unsigned long long>(scan.index), name, scan.start_time, scan.end_time,
                  scan.points.size(), X_WL.translation().x(), X_WL.translation().y(),
                  X_WL.translation().z(), q.x(), q.y(), q.z(), q.w());
    index_ += row;
    ++count_;
    latest_.clear();
    for (const sim::LidarPoint& p : scan.points) latest_.push_back(p.p_W);
    return true;
  }
  /// World points of the last finished revolution.
  const std::vector<Eigen::Vector3f>& LatestCloud() const { return latest_; }
  void Finish() {
    core::WriteFileAtomically((std::filesystem::path(dir_) / "scans.csv").string(), index_);
  }
  std::size_t count() const { return count_; }

 private:
  sim::Lidar lidar_;
  Eigen::Isometry3d X_RL_;
  std::string dir_;
  std::string index_;
  std::size_t count_ = 0;
  std::vector<Eigen::Vector3f> latest_;
};

}  // namespace

int RunDrive(const DriveOptions& o) {
  // From the start, so that an interrupt while loading still ends with complete outputs.
  g_interrupted = false;
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  // Rendering first: without an EGL display (or with a bad size) nothing else is worth doing.
  std::unique_ptr<TrialRecorder> recorder;
  if (!o.video.empty() || o.snapshot_every > 0) {
    if (!(o.snapshot_every >= 0)) throw core::InputError("--snapshot-every must be >= 0 seconds");
    RecorderOptions r;
    r.video = o.video;
    r.fps = o.fps;
    r.camera = o.camera;
    r.width = o.width;
    r.height = o.height;
    r.snapshot_every = o.snapshot_every;
    r.display_points = o.display_points;
    r.overlay = !o.no_overlay;
    recorder = std::make_unique<TrialRecorder>(r);
  }
  const sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  const std::vector<CourseSegment> course = ParseCourse(o.course, spec.robot.drive);
  if (!(o.log_hz > 0) || o.log_hz > spec.physics.step_hz) {
    throw core::InputError("--log-hz " + std::to_string(o.log_hz) + ": must be in (0, " +
                           std::to_string(spec.physics.step_hz) + "] (the physics rate)");
  }
  core::StagedDir out(o.out, o.force);
  if (recorder && o.snapshot_every > 0) {
    std::filesystem::create_directories(out.File("snapshots"));
    recorder->SetSnapshotDir(out.File("snapshots"));
  }
  const sim::RobotModel robot = sim::LoadRobotFor(spec);
  if (!o.quiet) {
    for (const std::string& w : robot.warnings)
      std::fprintf(stderr, "autoscan drive: warning: %s\n", w.c_str());
  }
  std::optional<sim::LidarSpec> lidar_spec;
  if (!o.scans.empty()) lidar_spec = SensorFor(spec, o.sensor);
  sim::Simulation simulation(spec, robot);
  const sim::Vehicle& vehicle = simulation.vehicle();
  std::unique_ptr<RevolutionWriter> scans;
  if (lidar_spec) {
    scans = std::make_unique<RevolutionWriter>(simulation.world(), *lidar_spec, robot, o.scans,
                                               o.threads);
  }

  const auto wall_start = std::chrono::steady_clock::now();

  std::vector<TimelineRow> rows;
  // Rows fall due every 1 / log_hz seconds of simulated time, taken at the first step past.
  const double log_period = 1.0 / o.log_hz;
  double next_log = 0.0;
  double course_start = 0.0;
  long step = 0;
  double max_penetration = 0.0;
  double slip_sum = 0.0;
  auto record = [&] {
    if (scans && scans->Update(vehicle.state().X_WR, simulation.time()) && recorder) {
      recorder->AddPoints(simulation.world(), scans->LatestCloud());
    }
    if (recorder) recorder->Update(simulation);
    max_penetration = std::max(max_penetration, vehicle.state().max_penetration);
    slip_sum += vehicle.state().slip;
    ++step;
    if (simulation.time() - course_start >= next_log - 1e-9) {
      rows.push_back({simulation.time(), vehicle.state(), {}});
      next_log += log_period;
    }
  };

  rows.push_back({simulation.time(), vehicle.state(), {}});
  const double settle_time = simulation.Settle();
  course_start = simulation.time();
  next_log = log_period;
  if (scans) scans->Update(vehicle.state().X_WR, course_start);  // the first column, at the start
  std::string status = "completed";
  std::string reason = "course finished";
  double segment_end = course_start;
  double next_progress = course_start + 10.0;
  const double total = CourseDuration(course);
  for (std::size_t i = 0; i < course.size() && status == "completed"; ++i) {
    simulation.vehicle().SetCommand(course[i].twist);
    segment_end += course[i].duration;
    while (simulation.time() < segment_end - 0.5 * simulation.world().step()) {
      simulation.Step();
      record();
      if (!vehicle.state().upright) {
        status = "flipped";
        reason = "chassis turned over at t = " + std::to_string(simulation.time()) + " s";
        break;
      }
      if (g_interrupted) {
        status = "interrupted";
        reason = "stopped by a signal at t = " + std::to_string(simulation.time()) + " s";
        break;
      }
      if (!o.quiet && simulation.time() >= next_progress) {
        std::fprintf(stderr, "autoscan drive: %.0f / %.0f s simulated\n",
                     simulation.time() - course_start, total);
        next_progress += 10.0;
      }
    }
  }
  rows.push_back({simulation.time(), vehicle.state(), {}});
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  const sim::VehicleState& end = vehicle.state();
  const double sim_time = simulation.time();
  const double odom_error = std::hypot(end.odometry.x - end.X_WR.translation().x(),
                                       end.odometry.y - end.X_WR.translation().y());
  nlohmann::json metrics = {
      {"autoscan_version", VersionString()},
      {"world", spec.file},
      {"robot", vehicle.model().source_file},
      {"status", status},
      {"reason", reason},
      {"course", o.course},
      {"sim_time_s", sim_time},
      {"settle_time_s", settle_time},
      {"distance_m", end.distance},
      {"energy_j", end.energy},
      {"mean_slip_m_s", step > 0 ? slip_sum / static_cast<double>(step) : 0.0},
      {"max_penetration_m", max_penetration},
      {"end_state", PoseJson(end)},
      {"odometry_end", {{"x", end.odometry.x}, {"y", end.odometry.y}, {"yaw", end.odometry.yaw}}},
      {"odometry_error_m", odom_error},
      {"physics_steps", step},
      {"physics_hz", spec.physics.step_hz},
      {"effective_track_m", vehicle.params().effective_track},
      {"wall_time_s", wall},
      {"real_time_factor", wall > 0 ? sim_time / wall : 0.0},
  };
  core::WriteFileAtomically(out.File("timeline.csv"), TimelineCsv(rows, vehicle.wheels()));
  core::WriteFileAtomically(out.File("trajectory.tum"), TrajectoryTum(rows));
  if (recorder) {
    recorder->Close();
    metrics["video"] = {{"file", o.video},
                        {"points_scanned", recorder->points_added()},
                        {"points_drawn", recorder->display_cloud().size()},
                        {"display_voxel_m", recorder->display_cloud().voxel()},
                        {"frames", recorder->frames()},
                        {"fps", o.fps},
                        {"camera", o.camera},
                        {"snapshots", recorder->snapshots()}};
  }
  if (scans) {
    metrics["lidar"] = {
        {"sensor", lidar_spec->name}, {"revolutions", scans->count()}, {"folder", o.scans}};
    scans->Finish();
  }
  core::WriteFileAtomically(out.File("metrics.json"), metrics.dump(2) + "\n");
  out.Commit();
  if (!o.quiet) {
    std::fprintf(
        stderr,
        "autoscan drive: %s after %.1f s simulated (%.0fx real time): %.2f m, %.1f J -> %s\n",
        status.c_str(), sim_time, wall > 0 ? sim_time / wall : 0.0, end.distance, end.energy,
        o.out.c_str());
  }
  return status == "completed" ? 0 : 3;
}

}  // namespace autoscan::app

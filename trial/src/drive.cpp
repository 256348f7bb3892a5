#include "autoscan/trial/drive.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/version.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/point_cloud_io.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/course.h"
#include "autoscan/trial/timeline.h"
#include "localization_json.h"
#include "recorder.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;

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

// Runs the LiDAR; with a folder, saves each finished revolution as DIR/scan_NNNNNN.pcd (sensor
// frame, each point as measured at its own time; VIEWPOINT = the sensor pose at the revolution's
// end) and lists them in DIR/scans.csv. Without one (LiDAR odometry alone) it writes nothing.
class RevolutionWriter {
 public:
  RevolutionWriter(const sim::World& world, const sim::LidarSpec& spec,
                   const sim::RobotModel& robot, std::string dir, int threads)
      : lidar_(world, spec, threads), X_RL_(sim::LidarMount(spec, robot)), dir_(std::move(dir)) {
    if (dir_.empty()) return;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (!fs::is_directory(dir_))
      throw core::InputError("--scans " + dir_ + ": cannot create the folder");
    index_ = "index,file,start_time,end_time,points,x,y,z,qx,qy,qz,qw\n";
  }
  /// True when a revolution finished (and was written).
  bool Update(const Eigen::Isometry3d& X_WR, double time) {
    const Eigen::Isometry3d X_WL = X_WR * X_RL_;
    if (!lidar_.Update(X_WL, time)) return false;
    const sim::LidarScan& scan = lidar_.revolution();
    ++count_;
    latest_.clear();
    for (const sim::LidarPoint& p : scan.points) latest_.push_back(p.p_W);
    if (dir_.empty()) return true;
    char name[32];
    std::snprintf(name, sizeof name, "scan_%06llu.pcd",
                  static_cast<unsigned long long>(scan.index));
    sim::WriteScan(scan, (fs::path(dir_) / name).string(), sim::ScanFrame::kSensor, X_WL);
    const Eigen::Quaterniond q(X_WL.linear());
    char row[256];
    std::snprintf(row, sizeof row, "%llu,%s,%.6f,%.6f,%zu,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f\n",
                  static_cast<unsigned long long>(scan.index), name, scan.start_time, scan.end_time,
                  scan.points.size(), X_WL.translation().x(), X_WL.translation().y(),
                  X_WL.translation().z(), q.x(), q.y(), q.z(), q.w());
    index_ += row;
    return true;
  }
  const sim::LidarScan& revolution() const { return lidar_.revolution(); }
  const Eigen::Isometry3d& X_RL() const { return X_RL_; }
  /// World points of the last finished revolution.
  const std::vector<Eigen::Vector3f>& LatestCloud() const { return latest_; }
  void Finish() {
    if (!dir_.empty()) core::WriteFileAtomically((fs::path(dir_) / "scans.csv").string(), index_);
  }
  std::size_t count() const { return count_; }
  const sim::LidarSpec& spec() const { return lidar_.spec(); }

 private:
  sim::Lidar lidar_;
  Eigen::Isometry3d X_RL_;
  std::string dir_;
  std::string index_;
  std::size_t count_ = 0;
  std::vector<Eigen::Vector3f> latest_;
};

class Drive {
 public:
  Drive(const DriveSpec& spec, const std::string& out, bool force, const DriveHooks& hooks)
      : spec_(spec), hooks_(hooks) {
    Setup(out, force);
  }
  DriveSummary Run();

 private:
  void Setup(const std::string& out, bool force);
  void Record();
  bool Stopped();
  void Write();

  const DriveSpec& spec_;
  const DriveHooks& hooks_;
  std::unique_ptr<TrialRecorder> recorder_;
  sim::WorldSpec world_;
  std::vector<CourseSegment> course_;
  std::unique_ptr<core::StagedDir> out_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::unique_ptr<RevolutionWriter> scans_;
  std::unique_ptr<Localizer> localizer_;  // from the course's start
  std::chrono::steady_clock::time_point wall_start_;
  std::vector<TimelineRow> rows_;
  double log_period_ = 0, next_log_ = 0, course_start_ = 0, settle_time_ = 0;
  long steps_ = 0;
  double max_penetration_ = 0, slip_sum_ = 0;
  DriveSummary summary_;
};

void Drive::Setup(const std::string& out, bool force) {
  // Rendering first: without an EGL display (or with a bad size) nothing else is worth doing.
  CheckRecorderOptions(spec_.recorder);
  if (Records(spec_.recorder)) {
    recorder_ = std::make_unique<TrialRecorder>(spec_.recorder);
  }
  world_ = sim::LoadWorldSpec(spec_.world);
  course_ = ParseCourse(spec_.course, world_.robot.drive);
  if (!(spec_.log_hz > 0) || spec_.log_hz > world_.physics.step_hz) {
    throw core::InputError("--log-hz " + std::to_string(spec_.log_hz) + ": must be in (0, " +
                           std::to_string(world_.physics.step_hz) + "] (the physics rate)");
  }
  out_ = std::make_unique<core::StagedDir>(out, force);
  if (recorder_ && spec_.recorder.snapshot_every > 0) {
    fs::create_directories(out_->File("snapshots"));
    recorder_->SetSnapshotDir(out_->File("snapshots"));
  }
  const sim::RobotModel robot = sim::LoadRobotFor(world_);
  if (hooks_.warning) {
    for (const std::string& w : robot.warnings) hooks_.warning(w);
  }
  std::optional<sim::LidarSpec> lidar_spec;
  if (!spec_.scans.empty() || spec_.localization.mode == LocalizationMode::kLidar) {
    lidar_spec = sim::SensorFor(world_, spec_.sensor);
  }
  simulation_ = std::make_unique<sim::Simulation>(world_, robot);
  if (lidar_spec) {
    scans_ = std::make_unique<RevolutionWriter>(simulation_->world(), *lidar_spec, robot,
                                                spec_.scans, spec_.threads);
  }
}

// After each physics step: the LiDAR, the recording, and a timeline row when one falls due
// (every 1 / log_hz seconds of simulated time, at the first step past).
void Drive::Record() {
  const sim::Vehicle& vehicle = simulation_->vehicle();
  if (scans_ && scans_->Update(vehicle.state().X_WR, simulation_->time())) {
    localizer_->OnRevolution(scans_->revolution(), simulation_->time());
    if (recorder_) recorder_->AddPoints(simulation_->world(), scans_->LatestCloud());
  }
  if (recorder_) recorder_->Update(*simulation_);
  max_penetration_ = std::max(max_penetration_, vehicle.state().max_penetration);
  slip_sum_ += vehicle.state().slip;
  ++steps_;
  if (simulation_->time() - course_start_ >= next_log_ - 1e-9) {
    rows_.push_back({simulation_->time(), vehicle.state(), {}, localizer_->X_WR()});
    next_log_ += log_period_;
  }
}

bool Drive::Stopped() {
  const double t = simulation_->time();
  if (!simulation_->vehicle().state().upright) {
    summary_ = {"flipped", "chassis turned over at t = " + std::to_string(t) + " s"};
    return true;
  }
  if (hooks_.stop.stop_requested()) {
    summary_ = {"interrupted", "stopped by a signal at t = " + std::to_string(t) + " s"};
    return true;
  }
  return false;
}

DriveSummary Drive::Run() {
  wall_start_ = std::chrono::steady_clock::now();
  const sim::Vehicle& vehicle = simulation_->vehicle();
  log_period_ = 1.0 / spec_.log_hz;
  rows_.push_back({simulation_->time(), vehicle.state(), {}, std::nullopt});
  settle_time_ = simulation_->Settle();
  course_start_ = simulation_->time();
  localizer_ = std::make_unique<Localizer>(vehicle, spec_.localization, 0,
                                           scans_ ? scans_->X_RL() : Eigen::Isometry3d::Identity());
  next_log_ = log_period_;
  if (scans_)
    scans_->Update(vehicle.state().X_WR, course_start_);  // the first column, at the start
  summary_ = {"completed", "course finished"};
  double segment_end = course_start_;
  double next_progress = course_start_ + hooks_.every;
  const double total = CourseDuration(course_);
  bool stopped = false;
  for (std::size_t i = 0; i < course_.size() && !stopped; ++i) {
    simulation_->vehicle().SetCommand(course_[i].twist);
    segment_end += course_[i].duration;
    while (!stopped && simulation_->time() < segment_end - 0.5 * simulation_->world().step()) {
      simulation_->Step();
      localizer_->Step(simulation_->time(), simulation_->world().step());
      Record();
      stopped = Stopped();
      if (!stopped && hooks_.progress && simulation_->time() >= next_progress) {
        hooks_.progress(simulation_->time() - course_start_, total);
        next_progress += hooks_.every;
      }
    }
  }
  // The end, unless the last step already logged it.
  if (rows_.back().t != simulation_->time())
    rows_.push_back({simulation_->time(), vehicle.state(), {}, localizer_->X_WR()});
  Write();
  return summary_;
}

void Drive::Write() {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const sim::Vehicle& vehicle = simulation_->vehicle();
  const sim::VehicleState& end = vehicle.state();
  const double sim_time = simulation_->time();
  const double odom_error = std::hypot(end.odometry.x - end.X_WR.translation().x(),
                                       end.odometry.y - end.X_WR.translation().y());
  summary_.sim_time_s = sim_time;
  summary_.distance_m = end.distance;
  summary_.energy_j = end.energy;
  summary_.real_time_factor = wall > 0 ? sim_time / wall : 0.0;
  nlohmann::json metrics = {
      {"kind", "autoscan drive"},
      {"autoscan_version", core::VersionString()},
      {"world", world_.file},
      {"robot", vehicle.model().source_file},
      {"status", summary_.status},
      {"reason", summary_.reason},
      {"course", spec_.course},
      {"sim_time_s", sim_time},
      {"settle_time_s", settle_time_},
      {"distance_m", end.distance},
      {"energy_j", end.energy},
      {"mean_slip_m_s", steps_ > 0 ? slip_sum_ / static_cast<double>(steps_) : 0.0},
      {"max_penetration_m", max_penetration_},
      {"end_state", PoseJson(end)},
      {"odometry_end", {{"x", end.odometry.x}, {"y", end.odometry.y}, {"yaw", end.odometry.yaw}}},
      {"odometry_error_m", odom_error},
      {"localization",
       LocalizationJson(spec_.localization.mode, CompareRows(rows_), localizer_->registrations())},
      {"physics_steps", steps_},
      {"physics_hz", world_.physics.step_hz},
      {"effective_track_m", vehicle.params().effective_track},
      // Wall-clock figures: everything outside "compute" is a function of the inputs.
      {"compute", {{"wall_time_s", wall}, {"real_time_factor", summary_.real_time_factor}}},
  };
  core::WriteFileAtomically(out_->File("timeline.csv"), TimelineCsv(rows_, vehicle.wheels()));
  core::WriteFileAtomically(out_->File("trajectory.tum"), TrajectoryTum(rows_));
  core::WriteFileAtomically(out_->File("trajectory_estimated.tum"), TrajectoryTum(rows_, true));
  if (recorder_) {
    recorder_->Close();
    metrics["video"] = {{"file", spec_.recorder.video},
                        {"points_scanned", recorder_->points_added()},
                        {"points_drawn", recorder_->display_cloud().size()},
                        {"display_voxel_m", recorder_->display_cloud().voxel()},
                        {"frames", recorder_->frames()},
                        {"fps", spec_.recorder.fps},
                        {"camera", spec_.recorder.camera},
                        {"snapshots", recorder_->snapshots()}};
  }
  if (!spec_.scans.empty()) {
    metrics["lidar"] = {
        {"sensor", scans_->spec().name}, {"revolutions", scans_->count()}, {"folder", spec_.scans}};
    scans_->Finish();
  }
  core::WriteFileAtomically(out_->File("metrics.json"), metrics.dump(2) + "\n");
  out_->Commit();
}

}  // namespace

DriveSummary RunDriveToFolder(const DriveSpec& spec, const std::string& out, bool force,
                              const DriveHooks& hooks) {
  Drive drive(spec, out, force, hooks);
  return drive.Run();
}

}  // namespace autoscan::trial

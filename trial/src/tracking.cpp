#include "autoscan/trial/tracking.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/pose.h"
#include "autoscan/core/version.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/timeline.h"
#include "localization_json.h"
#include "recorder.h"

namespace autoscan::trial {
namespace {

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

// The error series and their sums.
struct Errors {
  std::string csv =
      "t,x,y,yaw,v_cmd,w_cmd,v,w,cross_track,heading_error,speed_error,progress,rotating,blocked\n";
  double sum_ct2 = 0, sum_he2 = 0, sum_se2 = 0, max_ct = 0;
  long samples = 0;

  void Add(double t, const sim::VehicleState& s, const planner::TrackerCommand& c,
           const std::vector<Eigen::Vector2d>& path) {
    const Eigen::Isometry3d& X = s.X_WR;
    const double yaw = core::YawOf(X);
    const double ct = planner::CrossTrackError(path, X.translation().head<2>());
    const double he =
        c.rotating ? 0.0 : core::WrapAngle(yaw - planner::PathHeadingAt(path, c.progress));
    const double se = c.v - s.forward_speed;
    char row[320];
    std::snprintf(row, sizeof row,
                  "%.4f,%.4f,%.4f,%.5f,%.4f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%zu,%d,%d\n", t,
                  X.translation().x(), X.translation().y(), yaw, c.v, c.w, s.forward_speed,
                  s.yaw_rate, ct, he, se, c.progress, c.rotating ? 1 : 0, c.blocked ? 1 : 0);
    csv += row;
    sum_ct2 += ct * ct;
    sum_he2 += he * he;
    sum_se2 += se * se;
    max_ct = std::max(max_ct, ct);
    ++samples;
  }
  double Rms(double sum) const { return std::sqrt(sum / (samples > 0 ? samples : 1)); }
};

// The recorder a spec asks for, drawing into the staged folder `dir` of `out` (a video inside
// `out`, the snapshots); none when it asks for nothing.
std::unique_ptr<TrialRecorder> StartRecorder(RecorderOptions options, const std::string& out,
                                             const core::StagedDir& dir) {
  CheckRecorderOptions(options);
  if (!Records(options)) return nullptr;
  options.video = VideoInStaging(options.video, out, dir);
  if (options.snapshot_every > 0) {
    options.snapshot_dir = dir.File("snapshots");
    std::filesystem::create_directories(options.snapshot_dir);
  }
  return std::make_unique<TrialRecorder>(options);
}

// The path drawn in the video: on the terrain, a little above it.
std::vector<Eigen::Vector3f> PathOnGround(const std::vector<Eigen::Vector2d>& path,
                                          const sim::World& world) {
  std::vector<Eigen::Vector3f> out;
  for (const Eigen::Vector2d& q : path) {
    const double z = world.TerrainHeight(q.x(), q.y()).value_or(0.0) + 0.05;
    out.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(z));
  }
  return out;
}

}  // namespace

ParamValues ValidateTrackingSpec(const TrackingSpec& spec) {
  if (!(spec.rate > 0)) throw core::InputError("--tracker.rate must be > 0 Hz");
  if (!(spec.timeout > 0)) throw core::InputError("--timeout must be > 0 seconds");
  if (spec.physics_hz != 0.0 && !(spec.physics_hz >= 30.0 && spec.physics_hz <= 10000.0)) {
    throw core::InputError("--physics-hz must be in [30, 10000] (0: the world's physics.step_hz)");
  }
  const TrackerEntry& entry = FindTracker(spec.tracker);
  ParamValues values = entry.resolve(spec.params);
  for (const auto& [key, value] : spec.params) {
    if (key.rfind(entry.prefix, 0) != 0) {
      throw core::InputError("--param " + key + ": not a parameter of tracker '" + entry.name +
                             "' (its keys start with " + entry.prefix + ")");
    }
  }
  if (spec.path.size() < 2) {
    throw core::InputError(spec.path_file + ": a path needs at least 2 points");
  }
  spec.localization.Validate();
  return values;
}

namespace {

// One run of a tracking spec, everything its files are made of.
struct TrackingRun {
  TrackingSummary summary;
  ParamValues values;
  std::string world_file;
  std::vector<TimelineRow> rows;
  Errors errors;
  nlohmann::json localization;
  double wall_s = 0.0;
  double physics_step = 0.0;  // [s]
};

// A spec checked and its world loaded: everything bad input can fail on before a run starts.
struct CheckedTracking {
  ParamValues values;
  sim::WorldSpec world;
};

CheckedTracking Check(const TrackingSpec& spec) {
  CheckedTracking c{ValidateTrackingSpec(spec), sim::LoadWorldSpec(spec.world)};
  if (spec.physics_hz > 0.0) c.world.physics.step_hz = spec.physics_hz;
  return c;
}

TrackingRun Drive(const TrackingSpec& spec, CheckedTracking checked, TrialRecorder* recorder,
                  std::stop_token stop) {
  TrackingRun run;
  run.values = std::move(checked.values);
  const TrackerEntry& entry = FindTracker(spec.tracker);
  sim::WorldSpec& world = checked.world;
  run.world_file = world.file;
  std::unique_ptr<PathTracker> tracker = entry.make(spec.params)(spec.path);
  const std::vector<Eigen::Vector2d>& path = spec.path;
  world.robot.spawn = {path[0].x(), path[0].y(),
                       std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x())};
  sim::Simulation simulation(world);
  run.physics_step = simulation.world().step();
  simulation.Settle();
  if (recorder) recorder->SetPlan(PathOnGround(path, simulation.world()), {});
  const sim::Vehicle& vehicle = simulation.vehicle();
  // LiDAR odometry needs the LiDAR, which tracking otherwise does without.
  std::optional<sim::Lidar> lidar;
  Eigen::Isometry3d X_RL = Eigen::Isometry3d::Identity();
  if (spec.localization.mode == LocalizationMode::kLidar) {
    const sim::LidarSpec lidar_spec = sim::SensorFor(world);
    lidar.emplace(simulation.world(), lidar_spec);
    X_RL = sim::LidarMount(lidar_spec, vehicle.model());
    lidar->Update(vehicle.state().X_WR * X_RL, simulation.time());
  }
  Localizer localizer(vehicle, spec.localization, 0, X_RL);
  const auto wall_start = std::chrono::steady_clock::now();
  std::vector<TimelineRow>& rows = run.rows;
  Errors& errors = run.errors;
  const double start = simulation.time();
  double next = start, slip_sum = 0;
  long steps = 0;
  TrackingSummary& summary = run.summary;
  summary = {"timeout", "did not reach the end within --timeout"};
  while (simulation.time() - start < spec.timeout) {
    if (simulation.time() >= next - 1e-9) {
      next += 1.0 / spec.rate;
      const Eigen::Isometry3d& X = localizer.X_WR();
      const planner::TrackerCommand c = tracker->Compute(
          {X.translation().head<2>(), core::YawOf(X), simulation.time() - start}, nullptr);
      if (c.arrived) {
        summary = {"arrived", "the tracker arrived at the path's end"};
        break;
      }
      simulation.vehicle().SetCommand({c.v, c.w});
      errors.Add(simulation.time() - start, vehicle.state(), c, path);
      rows.push_back({simulation.time(), vehicle.state(), {}, localizer.X_WR()});
    }
    simulation.Step();
    localizer.Step(simulation.time(), simulation.world().step());
    if (lidar && lidar->Update(vehicle.state().X_WR * X_RL, simulation.time())) {
      localizer.OnRevolution(lidar->revolution(), simulation.time());
    }
    if (recorder) recorder->Update(simulation);
    slip_sum += vehicle.state().slip;
    ++steps;
    if (!vehicle.state().upright) {
      summary = {"flipped", "chassis turned over"};
      break;
    }
    if (stop.stop_requested()) {
      summary = {"interrupted", "stopped by a signal"};
      break;
    }
  }
  if (rows.empty() || rows.back().t != simulation.time()) {
    rows.push_back({simulation.time(), vehicle.state(), {}, localizer.X_WR()});
  }
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.time_s = simulation.time() - start;
  summary.cross_track_rms_m = errors.Rms(errors.sum_ct2);
  summary.cross_track_max_m = errors.max_ct;
  summary.heading_error_rms_rad = errors.Rms(errors.sum_he2);
  summary.speed_error_rms_m_s = errors.Rms(errors.sum_se2);
  summary.mean_slip_m_s = steps > 0 ? slip_sum / static_cast<double>(steps) : 0.0;
  summary.energy_j = vehicle.state().energy;
  summary.distance_m = vehicle.state().distance;
  run.localization =
      LocalizationJson(spec.localization.mode, CompareRows(rows), localizer.registrations());
  return run;
}

}  // namespace

TrackingSummary RunTracking(const TrackingSpec& spec, std::stop_token stop) {
  return Drive(spec, Check(spec), nullptr, stop).summary;
}

TrackingSummary RunTrackingToFolder(const TrackingSpec& spec, const std::string& out, bool force,
                                    std::stop_token stop) {
  CheckedTracking checked = Check(spec);  // bad input is reported before a folder is made
  core::StagedDir dir(out, force);
  std::unique_ptr<TrialRecorder> recorder = StartRecorder(spec.recorder, out, dir);
  const TrackingRun run = Drive(spec, std::move(checked), recorder.get(), stop);
  const TrackingSummary& summary = run.summary;
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [key, value] : run.values) params[key] = value;
  nlohmann::json json = {
      {"kind", "autoscan tracking"},
      {"autoscan_version", core::VersionString()},
      {"world", run.world_file},
      {"path", spec.path_file},
      {"path_length_m", PathLength(spec.path)},
      {"status", summary.status},
      {"reason", summary.reason},
      {"time_to_finish_s", summary.time_s},
      {"distance_m", summary.distance_m},
      {"cross_track_rms_m", summary.cross_track_rms_m},
      {"cross_track_max_m", summary.cross_track_max_m},
      {"heading_error_rms_rad", summary.heading_error_rms_rad},
      {"speed_error_rms_m_s", summary.speed_error_rms_m_s},
      {"mean_slip_m_s", summary.mean_slip_m_s},
      {"energy_j", summary.energy_j},
      {"tracker_hz", spec.rate},
      {"physics_hz", 1.0 / run.physics_step},
      {"tracker", spec.tracker},
      {"localization", run.localization},
      {"params", params},
      // Wall-clock figures: everything outside "compute" is a function of the inputs.
      {"compute", {{"wall_time_s", run.wall_s}}},
  };
  if (recorder) {
    recorder->Close();
    json["video"] = {{"file", spec.recorder.video},
                     {"frames", recorder->frames()},
                     {"fps", spec.recorder.fps},
                     {"camera", spec.recorder.camera},
                     {"snapshots", recorder->snapshots()}};
  }
  core::WriteFileAtomically(dir.File("tracking.csv"), run.errors.csv);
  core::WriteFileAtomically(dir.File("trajectory.tum"), TrajectoryTum(run.rows));
  core::WriteFileAtomically(dir.File("trajectory_estimated.tum"), TrajectoryTum(run.rows, true));
  core::WriteFileAtomically(dir.File("summary.json"), json.dump(2) + "\n");
  dir.Commit();
  return summary;
}

}  // namespace autoscan::trial

#pragma once
/// The closed-loop scanning trial: a TrialSpec in, a typed TrialResult out. Physics, the LiDAR,
/// a scanning planner and a path tracker on one simulated clock under a budget, with the
/// supervisor's rules (supervisor.h) between them and the paper's metrics against the world's
/// ground truth at the end. RunTrial() prints nothing and installs no signal handler: progress
/// goes through a callback, stopping through a std::stop_token. Writing the trial folder is a
/// separate step (trial_folder.h). docs/trial.md describes every rule and output.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "autoscan/core/pose.h"
#include "autoscan/trial/budget.h"
#include "autoscan/trial/localization.h"
#include "autoscan/trial/metrics.h"
#include "autoscan/trial/recording.h"
#include "autoscan/trial/scanning_planner.h"
#include "autoscan/trial/supervisor.h"
#include "autoscan/trial/timeline.h"

namespace autoscan::trial {

/// Everything a trial is a function of. Two runs of one spec give the same result, bit for bit,
/// whatever `threads` (which only sets how fast).
struct TrialSpec {
  std::string world;                     // world file (worlds/README.md)
  std::string robot;                     // URDF file; empty: the world's robot
  std::string sensor;                    // sensor preset or spec file; empty: the world's sensor
  std::string planner = "paper";         // a registered planner (scanning_planner.h)
  std::string tracker = "pure-pursuit";  // a registered tracker (path_tracker.h)
  /// Overrides of the parameters by key: the planner's and tracker's (under their prefixes),
  /// the loop's ("trial.*"), "energy.*", "sensor.*" and "metrics.*". Every key and its default:
  /// ParamDocsFor.
  ParamOverrides params;
  std::uint64_t seed = 0;  // 0: the world's spawn and sensor seed; N: a drawn spawn, seed + N
  Budget budget;
  RecorderOptions recorder;  // video and snapshots (none by default)
  int threads = 0;           // ray-casting and planner threads, 0: every core
};

/// The loop's own params: the supervisor's ("trial.*"), the loop's rates, the idle power
/// ("energy.*"), the LiDAR's range ("sensor.*") and the metrics' ("metrics.*"). Key, unit, range,
/// meaning and source of each: LoopParamTable() (keys with their prefixes).
struct LoopParams {
  double tracker_hz = 50.0;
  SupervisorParams supervisor;
  double log_hz = 10.0;
  double idle_power_w = 60.0;
  double coverage_cell = 0.5;
  double coverage_range = 30.0;
  double sensor_max_range = 0.0;    // [m] the LiDAR's farthest return; 0: the sensor file's
  double progress_every = 10.0;     // [s] between progress.csv's rows
  int progress_points = 20000;      // a progress row's accuracy on at most this many map points
  LocalizationParams localization;  // "localization.*"

  /// Throws core::InputError naming the key, the value and the rule.
  void Validate() const;
};
const core::ParamTable<LoopParams>& LoopParamTable();

enum class TrialStatus {
  kCompleted,
  kBudget,
  kFlipped,
  kFell,
  kPlannerError,
  kInterrupted,
  kLost  // LiDAR odometry refused localization.lost-after registrations in a row
};
/// "completed", "budget", "flipped", "fell", "planner error", "interrupted", "lost".
const char* TrialStatusName(TrialStatus status);
/// Ended as the paper's loop ends (no targets left, or the budget): completed or budget.
bool EndedNormally(TrialStatus status);

struct CollisionEvent {
  double t = 0.0;    // trial time [s]
  std::string body;  // the world body's name
};

struct FaultEvent {
  double t = 0.0;                       // trial time [s]
  std::string fault;                    // "no progress" or "no reachable site"
  std::optional<Eigen::Vector3f> site;  // the target given up (a stall)
  std::string reason;                   // the planner's reason (no reachable site)
  std::string action;                   // what the supervisor did
};

/// One adopted plan or one cycle's sites, as plan.csv and sites.csv list them.
struct PlanRecord {
  double t = 0.0;  // trial time [s]
  std::vector<Eigen::Vector3f> path;
  bool refined = false;   // pulled toward under-scanned points by the planner's refinement
  bool smoothed = false;  // its corners rounded, not pulled
};
struct SitesRecord {
  double t = 0.0;  // trial time [s]
  std::vector<PlannerSite> sites;
  std::vector<Eigen::Vector3f> visited;
};

/// The trial so far, every metrics.progress-every simulated seconds and at its end
/// (progress.csv): what a report plots over time and over distance.
struct ProgressRow {
  double t = 0.0;  // trial time [s]
  double distance_m = 0.0;
  double coverage = 0.0, iou = 0.0;
  std::size_t map_points = 0;
  /// The map's accuracy, on every k-th of its points (at most metrics.progress-points): from a
  /// sample the Hausdorff distance is a lower bound (metrics.json's is on every point).
  Accuracy accuracy;
  double integrated_curvature_rad = 0.0;  // of the true path so far
};

/// Wall time figures: everything else in a result is a function of the spec alone.
struct ComputeFigures {
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;  // simulated over wall time
  /// Per planner stage: the cycles' median, p95, maximum and mean [ms], in the planner's order.
  struct Stage {
    std::string name;
    double median = 0, p95 = 0, max = 0, mean = 0;
    std::size_t cycles = 0;
  };
  std::vector<Stage> planner_ms;
  std::vector<std::pair<std::string, double>> stage_wall_s;    // physics, lidar, map, ...
  double registration_ms_median = 0, registration_ms_p95 = 0;  // LiDAR odometry's, per scan
  /// Plans a time limit stopped (PlanOutcome::time_capped): where it is not 0, the trial's
  /// results depend on the machine's speed.
  long time_capped_plans = 0;
};

struct TrialResult {
  TrialStatus status = TrialStatus::kCompleted;
  std::string reason;
  // What ran.
  std::string world_file, robot_file, sensor, planner, tracker;
  bool planner_knows_scene = false;    // the planner read the world itself (a coverage planner)
  std::vector<Eigen::Vector3f> route;  // route.csv: the planner's route planned in advance, if any
  /// (role, file) of every file the trial read: world, robot, sensor, meshes.
  std::vector<std::pair<std::string, std::string>> inputs;
  std::uint64_t seed = 0;
  core::Pose2 spawn;
  ParamValues params;  // every key with its value
  // The budget.
  std::string budget_kind, budget_unit;
  double budget_limit = 0.0, budget_used = 0.0;
  // How it went.
  double sim_time_s = 0.0, distance_m = 0.0;
  double motor_energy_j = 0.0, idle_energy_j = 0.0, total_energy_wh = 0.0;
  double coverage = 0.0, iou = 0.0, coverage_cell_m = 0.0;
  std::size_t drivable_cells = 0, scanned_cells = 0;
  std::vector<Eigen::Vector2d> unscanned_cells;  // drivable cells never scanned: their centres
  std::optional<double> time_to_90_s, distance_to_90_m;  // when coverage first reached 90 %
  Accuracy accuracy;
  LocalizationMode localization = LocalizationMode::kTruth;
  LocalizationError localization_error;  // the belief against the truth, at the timeline's rows
  RegistrationCounts registrations;      // LiDAR odometry's (mode lidar)
  double integrated_curvature_rad = 0.0;
  long collisions = 0;
  double contact_time_s = 0.0;
  std::vector<CollisionEvent> collision_events;
  long stalls = 0, blocks = 0;
  std::vector<FaultEvent> faults;
  long plan_cycles = 0, plans_adopted = 0;
  std::string last_plan_status = "none";
  std::map<std::string, long> planner_counters;
  long revolutions = 0;
  Eigen::Vector3d end_position = Eigen::Vector3d::Zero();
  double end_yaw = 0.0;
  bool end_upright = true;
  ComputeFigures compute;
  // The recording, when one was asked for.
  struct Video {
    std::string file;
    int frames = 0, snapshots = 0;
    std::size_t points_drawn = 0;
  };
  std::optional<Video> video;
  // The data behind the trial folder's files.
  std::vector<sim::WheelInfo> wheels;
  std::vector<TimelineRow> timeline;        // timeline.csv and trajectory.tum
  std::vector<std::string> timeline_extra;  // its extra columns' names
  std::vector<PlanRecord> plans;            // plan.csv
  std::vector<SitesRecord> site_sets;       // sites.csv
  std::vector<ProgressRow> progress;        // progress.csv
  sim::FieldCloud map;                      // map.pcd: the planner's map with "label" first
};

/// What a running trial reports every `every` simulated seconds.
struct TrialProgress {
  double t = 0.0;         // trial time [s]
  double coverage = 0.0;  // fraction
  double distance_m = 0.0;
  double budget_used = 0.0, budget_limit = 0.0;
  const char* budget_unit = "";
  double planner_median_ms = 0.0;
  double real_time_factor = 0.0;
  std::size_t map_points = 0;  // the map's size at progress.csv's last row (0 before the first)
};

struct TrialHooks {
  std::function<void(const TrialProgress&)> progress;  // may be empty
  double every = 10.0;                                 // simulated seconds between reports
  /// A stop request ends the trial "interrupted" at the next physics step; its result is whole.
  std::stop_token stop;
};

/// A line saying how many of the trial's plans a time limit stopped, so that its results depend on
/// the machine's speed, and what to raise; empty when none was.
std::string TimeCapWarning(const TrialResult& r);

/// Checks the spec without running it: the planner, tracker and params (every key known, every
/// value in range), the budget and the recorder's options. Throws core::InputError.
void ValidateSpec(const TrialSpec& spec);

/// Runs one trial. Throws core::InputError for bad input before the physics starts (the world,
/// the robot, the sensor, the params, a spawn the robot cannot take), render errors when a
/// recording cannot start; a planner that throws while planning ends the trial "planner error".
TrialResult RunTrial(const TrialSpec& spec, const TrialHooks& hooks = {});

/// Every parameter key of a trial with `planner` and `tracker`, with its doc and default: the
/// loop's, the supervisor's, the planner's and the tracker's.
std::vector<core::ParamDoc> ParamDocsFor(const std::string& planner, const std::string& tracker);
/// Every parameter key of any trial: the loop's and every registered planner's and tracker's
/// (what a `key=value` is parsed against, so that a choice takes its name whichever is chosen).
std::vector<core::ParamDoc> AllParamDocs();

}  // namespace autoscan::trial

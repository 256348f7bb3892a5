#include "autoscan/trial/trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

#include "autoscan/core/errors.h"
#include "autoscan/core/params.h"
#include "autoscan/core/statistics.h"
#include "autoscan/planner/point_index.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/path_tracker.h"
#include "localization_json.h"
#include "map_worker.h"
#include "recorder.h"
#include "resolved_params.h"
#include "spawn.h"
#include "stage_clock.h"

namespace autoscan::trial {
namespace {

// Obstacle points this close to the robot's centre line decide which way it backs out of a stall:
// half its width (0.67 m) and a margin [m].
constexpr double kBackoffHalfWidth = 0.55;
// ... looked for this far ahead and behind [m].
constexpr double kBackoffReach = 3.0;
// The tracker's forward check takes obstacle points this close to the robot [m] ...
constexpr double kObstacleRadius = 8.0;
// ... down to this far below its base [m].
constexpr float kObstacleBelow = 0.3f;
// A revolution's returns count toward the 90 % coverage time once coverage reaches this.
constexpr double kCoverageMark = 0.9;

// What the robot is doing, as logged in timeline.csv's `mode` column.
enum class Mode { kWaiting = 0, kTracking = 1, kRotating = 2, kBlocked = 3, kBackingOff = 4 };

// The timeline's columns after the vehicle's.
const std::vector<std::string> kExtraColumns = {
    "energy_total_j", "budget_used", "coverage", "iou",
    "collisions",     "target_x",    "target_y", "mode"};

// The world's region as the planner's polygon (a disc as a 72-gon inside it).
std::vector<Eigen::Vector2f> RegionPolygon(const sim::RegionSpec& region) {
  std::vector<Eigen::Vector2f> polygon;
  if (region.kind == sim::RegionSpec::Kind::kPolygon) {
    for (const Eigen::Vector2d& q : region.polygon) polygon.push_back(q.cast<float>());
    return polygon;
  }
  for (int i = 0; i < 72; ++i) {
    const double a = 2.0 * M_PI * i / 72.0;
    polygon.push_back(
        (region.center + region.radius * Eigen::Vector2d(std::cos(a), std::sin(a))).cast<float>());
  }
  return polygon;
}

// The plan being driven.
struct ActivePlan {
  std::unique_ptr<PathTracker> tracker;  // null: nothing is driven
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  bool retreat = false;     // backing off along the driven path, not toward a target
  double adopted_time = 0;  // sim time its target was first adopted [s]
  ProgressWatch progress;
  BlockWatch block;
  DrivenPlan AsDriven() const { return {tracker != nullptr, retreat, target, adopted_time}; }
};

// The world, robot and sensor a spec names, with the seed's spawn applied.
struct TrialInputs {
  sim::WorldSpec world;
  sim::LidarSpec sensor;
  sim::RobotModel robot;
};

// The sensor's max_range replaced by `sensor.max-range` where that is set.
void ApplyMaxRange(double max_range, sim::LidarSpec& sensor) {
  if (max_range <= 0.0) return;
  if (max_range <= sensor.min_range) {
    throw core::InputError("--param sensor.max-range=" + core::FormatNumber(max_range) +
                           ": not beyond the sensor's min_range (" +
                           core::FormatNumber(sensor.min_range) + " m in " + sensor.source +
                           "); give a larger range, or 0 for the file's");
  }
  sensor.max_range = max_range;
}

TrialInputs LoadInputs(const TrialSpec& spec, const LoopParams& p) {
  TrialInputs in;
  in.world = sim::LoadWorldSpec(spec.world);
  if (!spec.robot.empty()) in.world.robot.urdf = spec.robot;
  CheckSpawnInRegion(in.world);
  in.sensor = sim::SensorFor(in.world, spec.sensor);
  ApplyMaxRange(p.sensor_max_range, in.sensor);
  in.robot = sim::LoadRobotFor(in.world);
  if (spec.seed > 0) {
    sim::World probe(in.world);
    in.world.robot.spawn = DrawSpawn(probe, in.robot, in.world.robot.drive, spec.seed);
    in.sensor.seed += spec.seed;
  }
  return in;
}

// Every file the trial reads, each once.
std::vector<std::pair<std::string, std::string>> InputFiles(const TrialInputs& in) {
  std::vector<std::pair<std::string, std::string>> files = {
      {"world", in.world.file}, {"robot", in.world.robot.urdf}, {"sensor", in.sensor.source}};
  if (in.world.terrain.kind == sim::TerrainSpec::Kind::kMesh) {
    files.emplace_back("terrain mesh", in.world.terrain.mesh_path);
  }
  if (in.world.terrain.kind == sim::TerrainSpec::Kind::kHeightmap) {
    files.emplace_back("terrain heightmap", in.world.terrain.heightmap.file);
  }
  for (const sim::ObjectSpec& o : in.world.objects) {
    if (o.type != sim::ObjectSpec::Type::kMesh) continue;
    const bool listed = std::any_of(files.begin(), files.end(),
                                    [&](const auto& f) { return f.second == o.mesh_path; });
    if (!listed) files.emplace_back("object mesh", o.mesh_path);
  }
  return files;
}

class Trial {
 public:
  Trial(const TrialSpec& spec, const TrialHooks& hooks)
      : spec_(spec),
        hooks_(hooks),
        params_(ResolveParams(spec.planner, spec.tracker, spec.params)),
        p_(params_.loop),
        budget_(spec.budget, p_.idle_power_w) {}

  TrialResult Run();

 private:
  void Setup();
  void StartRecorder();
  void Step();
  void OnRevolution();
  void AwaitMap() { clock_.Add(StageClock::kMap, map_worker_.Drain()); }
  void Plan(bool forced);
  void Adopt(const PlanOutcome& outcome);
  void OnNoReachableTarget(const std::string& why);
  void BackOffAlongDrivenPath(const std::string& why);
  void Track();
  void TrackPlan(sim::Twist& command);
  void OnStall(const planner::TrackerPose& pose, sim::Twist& command);
  void StopTracking();
  void CheckFaults();
  void CountCollisions(const sim::VehicleState& s);
  void Log();
  void Progress();
  void RecordProgress();
  const sim::SurfaceDistance& TrueSurfaces();
  TrialResult Finish();
  void FillMetrics(TrialResult& r) const;
  void FillMap(TrialResult& r);
  void End(TrialStatus status, const std::string& reason) {
    if (ended_) return;
    ended_ = true;
    status_ = status;
    reason_ = reason;
  }
  double Now() const { return simulation_->time() - start_; }
  double WallSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }
  // Where the robot believes it is: what the planner, the tracker, the map and the supervisor's
  // rules go by (the physics and the metrics go by the truth).
  const Eigen::Isometry3d& Believed() const { return localizer_->X_WR(); }
  Eigen::Vector3f RobotPosition() const { return Believed().translation().cast<float>(); }
  planner::TrackerPose RobotPose() const {
    const Eigen::Isometry3d& X = Believed();
    return {X.translation().head<2>(), core::YawOf(X), Now()};
  }

  std::vector<std::string> OverlayLines() const;

  const TrialSpec& spec_;
  const TrialHooks& hooks_;
  const ResolvedParams params_;
  const LoopParams& p_;
  BudgetMeter budget_;
  TrialInputs inputs_;
  TrackerFactory make_tracker_;
  std::unique_ptr<TrialRecorder> recorder_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::unique_ptr<sim::Lidar> lidar_;
  Eigen::Isometry3d X_RL_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<ScanningPlanner> planner_;
  std::unique_ptr<Coverage> coverage_;
  ActivePlan plan_;
  std::unique_ptr<planner::PointIndex> obstacles_;
  std::chrono::steady_clock::time_point wall_start_;
  StageClock clock_;
  double start_ = 0, start_distance_ = 0, start_energy_ = 0;
  double next_track_ = 0, next_plan_ = 0, next_log_ = 0, next_progress_ = 0;
  double next_progress_row_ = 0;
  double backoff_until_ = -1;
  double backoff_direction_ = -1;  // +1 forward, -1 reverse
  bool replan_ = true;             // plan after the next revolution
  int unreachable_ = 0;
  long retreat_from_ = -1;  // index into driven_ where the last back-off ended, -1: none
  Mode mode_ = Mode::kWaiting;
  bool ended_ = false;
  TrialStatus status_ = TrialStatus::kCompleted;
  std::string reason_;
  std::vector<std::string> stage_names_;
  std::vector<std::vector<double>> stage_ms_;  // per stage, one value per cycle
  CollisionEpisodes episodes_;
  std::vector<Eigen::Vector2d> driven_;       // believed: the way back for a retreat
  std::vector<Eigen::Vector2d> true_driven_;  // the truth: the driven path's curvature
  std::unique_ptr<Localizer> localizer_;
  std::unique_ptr<sim::SurfaceDistance> true_surfaces_;  // built at the first accuracy taken
  // What the result reports, filled in as the trial runs and completed by Finish().
  TrialResult r_;
  // Each revolution's points go into the planner's map on a thread of their own, in order, while
  // the simulation drives on and casts the next revolutions. Whatever asks the planner anything
  // drains that queue first (AwaitMap): the planner sees the same map, built in the same order,
  // as when each scan is integrated in place. Last among the members: destroyed first, it runs
  // the merges still queued while the planner exists.
  MapWorker map_worker_;
};

void Trial::Setup() {
  CheckRecorderOptions(spec_.recorder);
  make_tracker_ = params_.tracker->make(spec_.params);
  inputs_ = LoadInputs(spec_, p_);
  StartRecorder();
  simulation_ = std::make_unique<sim::Simulation>(inputs_.world, inputs_.robot);
  simulation_->Settle();
  lidar_ = std::make_unique<sim::Lidar>(simulation_->world(), inputs_.sensor, spec_.threads);
  X_RL_ = sim::LidarMount(inputs_.sensor, simulation_->vehicle().model());
  PlannerSetup setup;
  setup.region = RegionPolygon(inputs_.world.region);
  setup.threads = lidar_->threads();
  setup.drive = inputs_.world.robot.drive;
  setup.seed = spec_.seed;
  if (params_.planner->needs_known_scene) setup.known_scene = &simulation_->world();
  planner_ = params_.planner->make(setup, spec_.params);
  coverage_ = std::make_unique<Coverage>(simulation_->world(), p_.coverage_cell, p_.coverage_range);
  localizer_ =
      std::make_unique<Localizer>(simulation_->vehicle(), p_.localization, spec_.seed, X_RL_);
  start_ = simulation_->time();
  start_distance_ = simulation_->vehicle().state().distance;
  start_energy_ = simulation_->vehicle().state().energy;
  next_track_ = next_log_ = start_;
  next_progress_ = hooks_.every;
  next_progress_row_ = p_.progress_every;
}

// Before the physics: without an EGL display nothing else is worth doing.
void Trial::StartRecorder() {
  if (!Records(spec_.recorder)) return;
  recorder_ = std::make_unique<TrialRecorder>(spec_.recorder);
  if (spec_.recorder.snapshot_every > 0) {
    if (spec_.recorder.snapshot_dir.empty()) {
      throw core::InputError("snapshots need a folder (RecorderOptions::snapshot_dir)");
    }
    std::filesystem::create_directories(spec_.recorder.snapshot_dir);
  }
}

std::vector<std::string> Trial::OverlayLines() const {
  char coverage[96], budget[96], plan[96];
  std::snprintf(coverage, sizeof coverage, "COVERAGE %.1f %% IOU %.2f", 100 * coverage_->Fraction(),
                coverage_->IoU());
  std::snprintf(budget, sizeof budget, "BUDGET %.1f / %.0f %s  COLLISIONS %ld", budget_.used(),
                budget_.limit(), budget_.unit(), r_.collisions);
  std::snprintf(plan, sizeof plan, "PLAN %s", r_.last_plan_status.c_str());
  return {coverage, budget, plan};
}

void Trial::OnRevolution() {
  const sim::LidarScan& truth = lidar_->revolution();
  ++r_.revolutions;
  if (localizer_->mode() == LocalizationMode::kLidar) {
    const StageClock::Scope timed(clock_, StageClock::kLocalization);
    localizer_->OnRevolution(truth, simulation_->time());
    if (localizer_->lost()) {
      End(TrialStatus::kLost, "LiDAR odometry refused " +
                                  std::to_string(p_.localization.lost_after) +
                                  " registrations in a row at t = " + std::to_string(Now()) + " s");
    }
  }
  // The returns where the robot believes they are: moved by the belief's error at the
  // revolution's end (its change within a revolution is far below the sensor's noise).
  const bool localized = localizer_->mode() != LocalizationMode::kTruth;
  const Eigen::Isometry3f error =
      localized ? (Believed() * simulation_->vehicle().state().X_WR.inverse()).cast<float>()
                : Eigen::Isometry3f::Identity();
  Revolution revolution;
  revolution.points_W.reserve(truth.points.size());
  for (const sim::LidarPoint& p : truth.points) {
    revolution.points_W.push_back(localized ? error * p.p_W : p.p_W);
  }
  revolution.X_WL = Believed() * X_RL_;
  revolution.t = simulation_->time();
  {
    const StageClock::Scope timed(clock_, StageClock::kCoverage);
    coverage_->Add(truth.points, localized ? &error : nullptr);
  }
  if (!r_.time_to_90_s && coverage_->Fraction() >= kCoverageMark) {
    r_.time_to_90_s = Now();
    r_.distance_to_90_m = simulation_->vehicle().state().distance - start_distance_;
  }
  if (recorder_) {
    const StageClock::Scope timed(clock_, StageClock::kRecorder);
    recorder_->AddPoints(simulation_->world(), revolution.points_W);
  }
  map_worker_.Push([this, r = std::move(revolution)] { planner_->Integrate(r); });
  if (replan_ || simulation_->time() >= next_plan_) {
    AwaitMap();  // outside the planner's stage: the map's own time counts as the map's
    const StageClock::Scope timed(clock_, StageClock::kPlanner);
    Plan(replan_);
  }
}

void Trial::Plan(bool forced) {
  AwaitMap();
  replan_ = false;
  next_plan_ = simulation_->time() + p_.supervisor.plan_period;
  PlanRequest request;
  request.X_WR = Believed();
  request.t = simulation_->time();
  request.budget_left_m = budget_.RemainingMetres();
  PlanOutcome r;
  try {
    r = planner_->Plan(request);
  } catch (const std::exception& e) {
    End(TrialStatus::kPlannerError, e.what());
    return;
  }
  ++r_.plan_cycles;
  r_.compute.time_capped_plans += r.time_capped ? 1 : 0;
  if (stage_names_.empty()) {
    for (const StageTime& s : r.stage_ms) stage_names_.push_back(s.name);
    stage_ms_.resize(stage_names_.size());
  }
  for (std::size_t k = 0; k < r.stage_ms.size() && k < stage_ms_.size(); ++k) {
    stage_ms_[k].push_back(r.stage_ms[k].ms);
  }
  r_.last_plan_status = r.status_name;
  r_.site_sets.push_back({Now(), r.sites, planner_->Visited()});
  switch (r.status) {
    case PlanOutcome::Status::kDone:
      End(TrialStatus::kCompleted, r.reason);
      return;
    case PlanOutcome::Status::kOverBudget:
      End(TrialStatus::kBudget, r.reason);
      return;
    case PlanOutcome::Status::kNoReachable:
      OnNoReachableTarget(r.reason);
      return;
    case PlanOutcome::Status::kPath:
      break;
  }
  retreat_from_ = -1;
  if (AdoptPlan(r, plan_.AsDriven(), forced, simulation_->time(), RobotPosition(),
                planner_->same_target_radius(), p_.supervisor)) {
    Adopt(r);
  }
}

void Trial::Adopt(const PlanOutcome& r) {
  const PlannerSite& target = r.sites[static_cast<std::size_t>(r.target)];
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::Vector3f& q : r.path) path.push_back(q.head<2>().cast<double>());
  if (path.size() < 2) path.push_back(path.back() + Eigen::Vector2d(0.01, 0));
  const bool same_target =
      plan_.tracker && SameTarget(target.p, plan_.target, planner_->same_target_radius());
  plan_.tracker = make_tracker_(std::move(path));
  if (!same_target) {
    plan_.progress.Restart(simulation_->time());
    plan_.adopted_time = simulation_->time();
  }
  plan_.target = target.p;
  plan_.retreat = false;
  plan_.block.Clear();
  ++r_.plans_adopted;
  r_.plans.push_back({Now(), r.path, r.refined, r.smoothed});
  // Obstacle points for the tracker's forward check: off the ground, up to the robot's height.
  obstacles_ = std::make_unique<planner::PointIndex>(planner_->ObstaclesNear(
      RobotPosition(), kObstacleRadius, kObstacleBelow, p_.supervisor.obstacle_height));
  if (recorder_) {
    std::vector<std::pair<Eigen::Vector3f, std::string>> sites;
    for (const PlannerSite& x : r.sites) sites.emplace_back(x.p, x.kind);
    for (const Eigen::Vector3f& v : planner_->Visited()) sites.emplace_back(v, "visited");
    recorder_->SetPlan(r.path, std::move(sites));
    recorder_->SetLayers(r.layers);
  }
}

// While driving, keep driving. Stopped, back off along the way the robot came (always drivable,
// and new scans from there may connect the ground again), further each time.
void Trial::OnNoReachableTarget(const std::string& why) {
  switch (trial::OnNoReachableTarget(plan_.tracker != nullptr, unreachable_,
                                     p_.supervisor.max_unreachable)) {
    case UnreachableAction::kKeepDriving:
      return;
    case UnreachableAction::kEnd:
      // The robot still drives (it backed off each time), but the targets left stay out of
      // reach of the scanned ground: nothing is left that it can visit.
      End(TrialStatus::kCompleted, "no reachable site left: " + why + " (" +
                                       std::to_string(unreachable_) +
                                       " plans since the last site reached)");
      return;
    case UnreachableAction::kBackOff:
      BackOffAlongDrivenPath(why);
      return;
  }
}

void Trial::BackOffAlongDrivenPath(const std::string& why) {
  Retreat back = RetreatPath(driven_, retreat_from_, RobotPosition().head<2>().cast<double>(),
                             p_.supervisor.retreat_distance);
  retreat_from_ = back.next_from;
  if (back.path.size() < 2) {
    replan_ = true;  // nowhere to go back to: plan again after the next revolution
    return;
  }
  const Eigen::Vector2d end = back.path.back();
  plan_.tracker = make_tracker_(std::move(back.path));
  plan_.target = Eigen::Vector3f(static_cast<float>(end.x()), static_cast<float>(end.y()),
                                 RobotPosition().z());
  plan_.retreat = true;
  plan_.progress.Restart(simulation_->time());
  plan_.adopted_time = simulation_->time();
  r_.faults.push_back({Now(), "no reachable site", std::nullopt, why,
                       "backed off along the driven path, replanning"});
}

void Trial::Track() {
  next_track_ += 1.0 / p_.tracker_hz;
  sim::Twist command;
  if (simulation_->time() < backoff_until_) {
    mode_ = Mode::kBackingOff;
    command = {backoff_direction_ * p_.supervisor.backoff_speed, 0.0};
  } else if (plan_.tracker) {
    TrackPlan(command);
  } else {
    mode_ = Mode::kWaiting;
  }
  simulation_->vehicle().SetCommand(command);
}

void Trial::TrackPlan(sim::Twist& command) {
  const double t = simulation_->time();
  const planner::TrackerPose pose = RobotPose();
  const planner::TrackerCommand c = plan_.tracker->Compute(pose, obstacles_.get());
  command = {c.v, c.w};
  mode_ = c.blocked ? Mode::kBlocked : c.rotating ? Mode::kRotating : Mode::kTracking;
  if (TargetReached(RobotPosition(), plan_.target, planner_->reach_radius())) {
    if (!plan_.retreat) {
      AwaitMap();
      planner_->TargetReached(plan_.target);
      unreachable_ = 0;
    }
    StopTracking();
    command = {};
    return;
  }
  plan_.progress.Update(c.remaining, t, p_.supervisor.stall_progress);
  if (c.arrived) {  // the path's end, short of the target: the next plan decides
    if (!plan_.retreat) unreachable_ = 0;
    StopTracking();
    command = {};
  } else {
    const BlockWatch::Tick block = plan_.block.Update(c.blocked, t, p_.supervisor.blocked_seconds);
    if (block.started) ++r_.blocks;
    if (block.replan) replan_ = true;
  }
  if (plan_.tracker && plan_.progress.Stalled(t, p_.supervisor.stall_seconds)) {
    OnStall(pose, command);
  }
}

void Trial::StopTracking() {
  plan_.tracker.reset();
  replan_ = true;
  mode_ = Mode::kWaiting;
}

// No progress: back off (away from what it is stuck on), give the target up and replan.
void Trial::OnStall(const planner::TrackerPose& pose, sim::Twist& command) {
  ++r_.stalls;
  r_.faults.push_back(
      {Now(), "no progress", plan_.target, "", "backed off, blacklisted the site, replanned"});
  AwaitMap();
  if (!plan_.retreat) planner_->TargetAbandoned(plan_.target);
  plan_.tracker.reset();
  backoff_until_ = simulation_->time() + p_.supervisor.backoff_seconds;
  backoff_direction_ =
      planner::EscapeDirection(pose, obstacles_.get(), kBackoffHalfWidth, kBackoffReach);
  replan_ = true;
  command = {backoff_direction_ * p_.supervisor.backoff_speed, 0.0};
  mode_ = Mode::kBackingOff;
}

void Trial::CheckFaults() {
  const sim::VehicleState& s = simulation_->vehicle().state();
  CountCollisions(s);
  if (!s.upright) {
    End(TrialStatus::kFlipped, "the chassis turned over at t = " + std::to_string(Now()) + " s");
  }
  const Eigen::Vector3d p = s.X_WR.translation();
  const std::optional<double> ground = simulation_->world().TerrainHeight(p.x(), p.y());
  if (!ground || p.z() < *ground - 1.0) {
    End(TrialStatus::kFell, "the robot left the terrain at t = " + std::to_string(Now()) + " s");
  }
  budget_.Update(Now(), s.distance - start_distance_, s.energy - start_energy_);
  if (budget_.exhausted()) {
    End(TrialStatus::kBudget, std::string("the ") + budget_.kind() + " budget is used up");
  }
  if (hooks_.stop.stop_requested()) {
    End(TrialStatus::kInterrupted, "stopped by a signal at t = " + std::to_string(Now()));
  }
}

// Contact with any body whose class is not ground is a collision, one per contact episode.
void Trial::CountCollisions(const sim::VehicleState& s) {
  if (!s.touching.empty()) r_.contact_time_s += simulation_->world().step();
  for (const int body : episodes_.Update(s.touching, simulation_->time())) {
    ++r_.collisions;
    r_.collision_events.push_back(
        {Now(), simulation_->world().bodies()[static_cast<std::size_t>(body)].name});
  }
}

void Trial::Log() {
  next_log_ += 1.0 / p_.log_hz;
  // The last row is taken at the end whatever the log rate: not twice at one time.
  if (!r_.timeline.empty() && r_.timeline.back().t == Now()) return;
  const sim::VehicleState& s = simulation_->vehicle().state();
  r_.timeline.push_back({Now(),
                         s,
                         {budget_.energy_j(), budget_.used(), coverage_->Fraction(),
                          coverage_->IoU(), static_cast<double>(r_.collisions), plan_.target.x(),
                          plan_.target.y(), static_cast<double>(static_cast<int>(mode_))},
                         Believed()});
}

void Trial::Progress() {
  next_progress_ += hooks_.every;
  if (!hooks_.progress) return;
  const double wall = WallSeconds();
  TrialProgress p;
  p.t = Now();
  p.coverage = coverage_->Fraction();
  p.distance_m = simulation_->vehicle().state().distance - start_distance_;
  p.budget_used = budget_.used();
  p.budget_limit = budget_.limit();
  p.budget_unit = budget_.unit();
  p.planner_median_ms = stage_ms_.empty() ? 0.0 : core::SpreadOf(stage_ms_.back()).median;
  p.real_time_factor = wall > 0 ? Now() / wall : 0.0;
  p.map_points = r_.progress.empty() ? 0 : r_.progress.back().map_points;
  hooks_.progress(p);
}

void Trial::Step() {
  sim::Simulation& simulation = *simulation_;
  {
    const StageClock::Scope timed(clock_, StageClock::kPhysics);
    if (simulation.time() >= next_track_ - 1e-9) Track();
    simulation.Step();
    localizer_->Step(simulation.time(), simulation.world().step());
  }
  driven_.push_back(Believed().translation().head<2>());
  true_driven_.push_back(simulation.vehicle().state().X_WR.translation().head<2>());
  bool revolution = false;
  {
    const StageClock::Scope timed(clock_, StageClock::kLidar);
    revolution = lidar_->Update(simulation.vehicle().state().X_WR * X_RL_, simulation.time());
  }
  if (revolution) OnRevolution();
  CheckFaults();
  if (recorder_) {
    const StageClock::Scope timed(clock_, StageClock::kRecorder);
    recorder_->Update(simulation, OverlayLines());
  }
  if (simulation.time() >= next_log_ - 1e-9) Log();
  // The row first: a progress report at the same time gives its map size.
  if (Now() >= next_progress_row_ - 1e-9) RecordProgress();
  if (Now() >= next_progress_) Progress();
}

const sim::SurfaceDistance& Trial::TrueSurfaces() {
  if (!true_surfaces_)
    true_surfaces_ = std::make_unique<sim::SurfaceDistance>(simulation_->world());
  return *true_surfaces_;
}

// A row of progress.csv: the map's accuracy on a sample of its points (the map as the revolutions
// so far made it: the queue drained first).
void Trial::RecordProgress() {
  next_progress_row_ += p_.progress_every;
  AwaitMap();
  const auto [sample, points] = planner_->MapSample(static_cast<std::size_t>(p_.progress_points));
  ProgressRow row;
  row.t = Now();
  row.distance_m = simulation_->vehicle().state().distance - start_distance_;
  row.coverage = coverage_->Fraction();
  row.iou = coverage_->IoU();
  row.map_points = points;
  row.accuracy = ScanAccuracy(sample, TrueSurfaces(), 2.0, nullptr, lidar_->threads());
  row.integrated_curvature_rad = IntegratedCurvature(true_driven_);
  r_.progress.push_back(row);
}

TrialResult Trial::Run() {
  Setup();
  wall_start_ = std::chrono::steady_clock::now();
  const sim::Simulation& simulation = *simulation_;
  lidar_->Update(simulation.vehicle().state().X_WR * X_RL_, simulation.time());
  Log();
  driven_.push_back(Believed().translation().head<2>());
  true_driven_.push_back(simulation.vehicle().state().X_WR.translation().head<2>());
  while (!ended_) Step();
  Log();
  return Finish();
}

TrialResult Trial::Finish() {
  AwaitMap();
  TrialResult& r = r_;
  r.compute.wall_time_s = WallSeconds();
  r.status = status_;
  r.reason = reason_;
  r.world_file = inputs_.world.file;
  r.robot_file = simulation_->vehicle().model().source_file;
  r.sensor = lidar_->spec().name;
  r.planner = spec_.planner;
  r.planner_knows_scene = params_.planner->needs_known_scene;
  r.tracker = spec_.tracker;
  r.seed = spec_.seed;
  r.spawn = inputs_.world.robot.spawn;
  r.params = params_.values;
  r.inputs = InputFiles(inputs_);
  FillMetrics(r);
  FillMap(r);
  // The last row, at the trial's end (unless one was just taken): its accuracy on the same kind
  // of sample as the rows before, so that a curve over time has no step at its end.
  if (r.progress.empty() || r.progress.back().t < Now() - 1e-9) RecordProgress();
  r.wheels = simulation_->vehicle().wheels();
  r.timeline_extra = kExtraColumns;
  if (recorder_) {
    recorder_->Close();
    r.video = TrialResult::Video{spec_.recorder.video, recorder_->frames(), recorder_->snapshots(),
                                 recorder_->display_cloud().size()};
  }
  return std::move(r_);
}

void Trial::FillMetrics(TrialResult& r) const {
  const sim::VehicleState& end = simulation_->vehicle().state();
  r.budget_kind = budget_.kind();
  r.budget_unit = budget_.unit();
  r.budget_limit = budget_.limit();
  r.budget_used = budget_.used();
  r.sim_time_s = Now();
  r.distance_m = end.distance - start_distance_;
  r.motor_energy_j = end.energy - start_energy_;
  r.idle_energy_j = p_.idle_power_w * r.sim_time_s;
  r.total_energy_wh = budget_.energy_j() / 3600.0;
  r.coverage = coverage_->Fraction();
  r.iou = coverage_->IoU();
  r.coverage_cell_m = coverage_->cell();
  r.drivable_cells = coverage_->truth_cells();
  r.scanned_cells = coverage_->scanned_cells();
  r.unscanned_cells = coverage_->Unscanned();
  r.integrated_curvature_rad = IntegratedCurvature(true_driven_);
  r.localization = p_.localization.mode;
  r.localization_error = CompareRows(r.timeline);
  r.registrations = localizer_->registrations();
  const core::Spread registration = core::SpreadOf(r.registrations.ms);
  r.compute.registration_ms_median = registration.median;
  r.compute.registration_ms_p95 = registration.p95;
  r.planner_counters = planner_->Counters();
  r.route = planner_->KnownRoute();
  r.end_position = end.X_WR.translation();
  r.end_yaw = core::YawOf(end.X_WR);
  r.end_upright = end.upright;
  r.compute.real_time_factor =
      r.compute.wall_time_s > 0 ? r.sim_time_s / r.compute.wall_time_s : 0.0;
  for (std::size_t k = 0; k < stage_names_.size(); ++k) {
    const core::Spread m = core::SpreadOf(stage_ms_[k]);
    r.compute.planner_ms.push_back(
        {stage_names_[k], m.median, m.p95, m.max, m.mean, stage_ms_[k].size()});
  }
  r.compute.stage_wall_s = clock_.Seconds();
}

// The planner's map with the class of the nearest true surface of each point ("label", ground
// truth) in front of the planner's own fields, and the scan's accuracy against those surfaces.
void Trial::FillMap(TrialResult& r) {
  sim::FieldCloud planner_map = planner_->Map();
  std::vector<int> bodies;
  r.accuracy = ScanAccuracy(planner_map.points, TrueSurfaces(), 2.0, &bodies, lidar_->threads());
  std::vector<float> label(bodies.size(), NAN);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i] >= 0) {
      label[i] = static_cast<float>(static_cast<int>(
          simulation_->world().bodies()[static_cast<std::size_t>(bodies[i])].semantic));
    }
  }
  r.map.points = std::move(planner_map.points);
  r.map.Set("label", std::move(label));
  for (sim::CloudField& f : planner_map.fields) r.map.Set(f.name, f.type, std::move(f.values));
}

}  // namespace

const char* TrialStatusName(TrialStatus status) {
  switch (status) {
    case TrialStatus::kCompleted:
      return "completed";
    case TrialStatus::kBudget:
      return "budget";
    case TrialStatus::kFlipped:
      return "flipped";
    case TrialStatus::kFell:
      return "fell";
    case TrialStatus::kPlannerError:
      return "planner error";
    case TrialStatus::kInterrupted:
      return "interrupted";
    case TrialStatus::kLost:
      return "lost";
  }
  return "?";
}

bool EndedNormally(TrialStatus status) {
  return status == TrialStatus::kCompleted || status == TrialStatus::kBudget;
}

void ValidateSpec(const TrialSpec& spec) {
  (void)ResolveParams(spec.planner, spec.tracker, spec.params);
  const BudgetMeter check(spec.budget, 0.0);  // throws for a bad value
  (void)check;
  CheckRecorderOptions(spec.recorder);
}

TrialResult RunTrial(const TrialSpec& spec, const TrialHooks& hooks) {
  Trial trial(spec, hooks);
  return trial.Run();
}

std::vector<core::ParamDoc> ParamDocsFor(const std::string& planner, const std::string& tracker) {
  std::vector<core::ParamDoc> docs = LoopParamTable().Docs();
  for (core::ParamDoc& d : FindPlanner(planner).docs()) docs.push_back(std::move(d));
  for (core::ParamDoc& d : FindTracker(tracker).docs()) docs.push_back(std::move(d));
  return docs;
}

std::vector<core::ParamDoc> AllParamDocs() {
  std::vector<core::ParamDoc> docs = LoopParamTable().Docs();
  for (const PlannerEntry* p : Planners()) {
    for (core::ParamDoc& d : p->docs()) docs.push_back(std::move(d));
  }
  for (const TrackerEntry* t : Trackers()) {
    for (core::ParamDoc& d : t->docs()) docs.push_back(std::move(d));
  }
  return docs;
}

}  // namespace autoscan::trial

#include "trial.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/pose.h"
#include "autoscan/core/statistics.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "commands.h"
#include "map_worker.h"
#include "stage_clock.h"
#include "trial_budget.h"
#include "trial_log.h"
#include "trial_metrics.h"
#include "trial_outputs.h"
#include "trial_setup.h"

namespace autoscan::app {
namespace {

// Obstacle points this close to the robot's centre line decide which way it backs out of a stall:
// half its width (0.67 m) and a margin [m].
constexpr double kBackoffHalfWidth = 0.55;

std::atomic<bool> g_run_interrupted{false};
extern "C" void OnRunInterrupt(int) { g_run_interrupted = true; }

double Yaw(const Eigen::Isometry3d& X) { return core::RpyFromRotation(X.linear()).z(); }

double Horizontal(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return static_cast<double>((a - b).head<2>().norm());
}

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

// What the robot is doing, as logged in timeline.csv's `mode` column.
enum class Mode { kWaiting = 0, kTracking = 1, kRotating = 2, kBlocked = 3, kBackingOff = 4 };

// The plan being driven.
struct ActivePlan {
  std::unique_ptr<planner::PurePursuit> tracker;
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  double length = 0;          // [m]
  double best_distance = 0;   // least path left to the target so far [m]
  double last_progress = 0;   // sim time of the last stall_progress gain [s]
  double blocked_since = -1;  // sim time the forward check first stopped it, -1: not blocked
  bool retreat = false;       // backing off along the driven path, not toward a site
  double adopted_time = 0;    // sim time its target was first adopted [s]
};

class Trial {
 public:
  explicit Trial(const TrialOptions& o)
      : o_(o), p_(o.params), budget_(o.budget, o.params.idle_power_w) {}

  nlohmann::json Run();

 private:
  void Setup();
  void OnRevolution();
  void AwaitMap();
  void Plan(bool forced);
  void Track();
  void Retreat(const std::string& why);
  void CheckFaults();
  void Log();
  void Progress();
  nlohmann::json Finish();
  void End(const std::string& status, const std::string& reason) {
    if (status_.empty()) {
      status_ = status;
      reason_ = reason;
    }
  }
  double Now() const { return simulation_->time() - start_; }
  Eigen::Vector3f RobotPosition() const {
    return simulation_->vehicle().state().X_WR.translation().cast<float>();
  }
  std::vector<std::string> OverlayLines() const;

  const TrialOptions& o_;
  const TrialParams& p_;
  BudgetMeter budget_;
  sim::WorldSpec spec_;
  std::unique_ptr<TrialRecorder> recorder_;
  std::unique_ptr<core::StagedDir> out_;
  std::unique_ptr<sim::Simulation> simulation_;
  std::unique_ptr<sim::Lidar> lidar_;
  Eigen::Isometry3d X_RL_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<planner::ScanPlanner> planner_;
  std::unique_ptr<Coverage> coverage_;
  TrialOutputs outputs_;
  ActivePlan plan_;
  std::unique_ptr<planner::PointIndex> obstacles_;
  std::chrono::steady_clock::time_point wall_start_;
  StageClock clock_;
  double start_ = 0, start_distance_ = 0, start_energy_ = 0;
  double next_track_ = 0, next_plan_ = 0, next_log_ = 0, next_progress_ = 10;
  double backoff_until_ = -1;
  double backoff_direction_ = -1;  // +1 forward, -1 reverse
  bool replan_ = true;             // plan after the next revolution
  int unreachable_ = 0;
  long retreat_from_ = -1;  // index into driven_ where the last retreat ended, -1: none
  Mode mode_ = Mode::kWaiting;
  std::string status_, reason_;
  std::vector<std::vector<double>> stage_ms_ = std::vector<std::vector<double>>(10);
  long plans_ = 0, adopted_ = 0, revolutions_ = 0, collisions_ = 0, stalls_ = 0, blocks_ = 0;
  double contact_time_ = 0;
  std::map<int, double> last_touch_;  // body -> sim time it was last touched
  nlohmann::json collision_events_ = nlohmann::json::array();
  nlohmann::json faults_ = nlohmann::json::array();
  double time_to_90_ = -1, distance_to_90_ = -1;
  std::vector<TimelineRow> rows_;
  std::vector<Eigen::Vector2d> driven_;
  std::string last_plan_status_ = "none";
  // Each revolution's points go into the planner's map on a thread of their own, in order, while
  // the simulation drives on and casts the next revolutions. Whatever asks the planner anything
  // drains that queue first (AwaitMap): the planner sees the same map, built in the same order,
  // as when each scan is integrated in place. Last among the members: destroyed first, it runs
  // the merges still queued while the planner exists.
  MapWorker map_worker_;
};

void Trial::Setup() {
  if (o_.planner != "paper") {
    const std::string guess = core::DidYouMean(o_.planner, {"paper"});
    throw core::InputError("--planner " + o_.planner + ": unknown planner" +
                           (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                           "; the planners are: paper");
  }
  ValidateParams(p_);
  if (!(o_.recorder.snapshot_every >= 0)) {
    throw core::InputError("--snapshot-every must be >= 0 seconds");
  }
  spec_ = sim::LoadWorldSpec(o_.world);
  CheckSpawnInRegion(spec_);
  sim::LidarSpec lidar_spec = SensorFor(spec_, "");
  const sim::RobotModel robot = sim::LoadRobotFor(spec_);
  if (o_.seed > 0) {
    const sim::World probe(spec_);
    spec_.robot.spawn = DrawSpawn(probe, o_.seed);
    lidar_spec.seed += o_.seed;
  }
  CheckTrialFolder(o_.out, o_.force);
  out_ = std::make_unique<core::StagedDir>(o_.out, true);
  // The recorder before the physics: without an EGL display nothing else is worth doing. A video
  // inside the trial folder is written into the staged folder and moves with it.
  if (!o_.recorder.video.empty() || o_.recorder.snapshot_every > 0) {
    RecorderOptions r = o_.recorder;
    if (!r.video.empty()) {
      const std::filesystem::path inside =
          std::filesystem::absolute(r.video).lexically_normal().lexically_relative(
              std::filesystem::absolute(o_.out).lexically_normal());
      if (!inside.empty() && *inside.begin() != "..") r.video = out_->File(inside.string());
    }
    recorder_ = std::make_unique<TrialRecorder>(r);
  }
  if (recorder_ && o_.recorder.snapshot_every > 0) {
    std::filesystem::create_directories(out_->File("snapshots"));
    recorder_->SetSnapshotDir(out_->File("snapshots"));
  }
  simulation_ = std::make_unique<sim::Simulation>(spec_, robot);
  simulation_->Settle();
  lidar_ = std::make_unique<sim::Lidar>(simulation_->world(), lidar_spec, o_.threads);
  X_RL_ = sim::LidarMount(lidar_spec, simulation_->vehicle().model());
  planner::PlannerParams planner_params = p_.planner;
  planner_params.region = RegionPolygon(spec_.region);
  planner_params.threads = lidar_->threads();
  planner_ = std::make_unique<planner::ScanPlanner>(planner_params);
  coverage_ = std::make_unique<Coverage>(simulation_->world(), p_.coverage_cell, p_.coverage_range);
  start_ = simulation_->time();
  start_distance_ = simulation_->vehicle().state().distance;
  start_energy_ = simulation_->vehicle().state().energy;
  next_track_ = next_log_ = start_;
}

std::vector<std::string> Trial::OverlayLines() const {
  char coverage[96], budget[96], plan[96];
  std::snprintf(coverage, sizeof coverage, "COVERAGE %.1f %% IOU %.2f", 100 * coverage_->Fraction(),
                coverage_->IoU());
  std::snprintf(budget, sizeof budget, "BUDGET %.1f / %.0f %s  COLLISIONS %ld", budget_.used(),
                budget_.limit(), budget_.unit(), collisions_);
  std::snprintf(plan, sizeof plan, "PLAN %s", last_plan_status_.c_str());
  return {coverage, budget, plan};
}

void Trial::OnRevolution() {
  const sim::LidarScan& scan = lidar_->revolution();
  ++revolutions_;
  std::vector<Eigen::Vector3f> points;
  points.reserve(scan.points.size());
  for (const sim::LidarPoint& p : scan.points) points.push_back(p.p_W);
  const Eigen::Isometry3d X_WL = simulation_->vehicle().state().X_WR * X_RL_;
  {
    const StageClock::Scope timed(clock_, StageClock::kCoverage);
    coverage_->Add(scan.points);
  }
  if (time_to_90_ < 0 && coverage_->Fraction() >= 0.9) {
    time_to_90_ = Now();
    distance_to_90_ = simulation_->vehicle().state().distance - start_distance_;
  }
  if (recorder_) {
    const StageClock::Scope timed(clock_, StageClock::kRecorder);
    recorder_->AddPoints(simulation_->world(), points);
  }
  map_worker_.Push([this, points = std::move(points),
                    sensor = Eigen::Vector3f(X_WL.translation().cast<float>()),
                    t = simulation_->time()] { planner_->Integrate(points, sensor, t); });
  if (replan_ || simulation_->time() >= next_plan_) {
    AwaitMap();  // outside the planner's stage: the map's own time counts as the map's
    const StageClock::Scope timed(clock_, StageClock::kPlanner);
    Plan(replan_);
  }
}

void Trial::AwaitMap() { clock_.Add(StageClock::kMap, map_worker_.Drain()); }

void Trial::Plan(bool forced) {
  AwaitMap();
  replan_ = false;
  next_plan_ = simulation_->time() + p_.plan_period;
  const Eigen::Vector3f robot = RobotPosition();
  planner::PlanResult r;
  try {
    r = planner_->Plan(robot, simulation_->time(), budget_.RemainingMetres());
  } catch (const std::exception& e) {
    End("planner error", e.what());
    return;
  }
  ++plans_;
  const std::array<double, 10> values = r.ms.Values();
  for (std::size_t k = 0; k < values.size(); ++k) stage_ms_[k].push_back(values[k]);
  last_plan_status_ = planner::PlanStatusName(r.status);
  outputs_.AddSites(Now(), r.sites, planner_->visited());
  switch (r.status) {
    case planner::PlanStatus::kDoneNoSites:
      End("completed", r.reason);
      return;
    case planner::PlanStatus::kDoneBudget:
      End("budget", r.reason);
      return;
    case planner::PlanStatus::kNoReachableSite:
      // While driving, keep driving. Stopped, back off along the way the robot came (always
      // drivable, and new scans from there may connect the ground again), further each time.
      if (!plan_.tracker) {
        if (++unreachable_ >= p_.max_unreachable) {
          // The robot still drives (it backed off each time), but the sites left stay out of
          // reach of the scanned ground: nothing is left that it can visit.
          End("completed", "no reachable site left: " + r.reason + " (" +
                               std::to_string(unreachable_) +
                               " plans since the last site reached)");
        } else {
          Retreat(r.reason);
        }
      }
      return;
    case planner::PlanStatus::kPath:
      break;
  }
  retreat_from_ = -1;
  const planner::Site& target = r.sites[static_cast<std::size_t>(r.target)];
  const double floor = p_.planner.tau_floor;
  // A periodic plan replaces the current one when it leads to the same site (a path over fresher
  // ground), or, once the current target has been driven to for trial.commit-seconds, when the
  // target is gone from the active set or the plan costs clearly less than the straight line to
  // the current target (a lower bound of its path). Without that commitment two sites of nearly
  // equal cost take turns and the robot dithers between them; BE sites also come and go from one
  // cycle to the next as the field changes, and dropping a target as soon as it vanished had the
  // robot turn back and forth on one spot for minutes. Sites move a little between cycles: within
  // half the NMS radius of the current target a site counts as the same one.
  const double same = 0.5 * p_.planner.sites.nms_radius;
  bool adopt =
      forced || !plan_.tracker || plan_.retreat || Horizontal(target.p, plan_.target) < same;
  if (!adopt && simulation_->time() - plan_.adopted_time >= p_.commit_seconds) {
    const auto current = std::find_if(r.sites.begin(), r.sites.end(), [&](const planner::Site& x) {
      return Horizontal(x.p, plan_.target) < same;
    });
    adopt = current == r.sites.end() || r.length / std::max<double>(floor, target.tau) <
                                            p_.better_plan *
                                                Horizontal(RobotPosition(), plan_.target) /
                                                std::max<double>(floor, current->tau);
  }
  if (!adopt) return;
  std::vector<Eigen::Vector2d> path;
  for (const Eigen::Vector3f& q : r.path) path.push_back(q.head<2>().cast<double>());
  if (path.size() < 2) path.push_back(path.back() + Eigen::Vector2d(0.01, 0));
  const bool same_target = plan_.tracker && Horizontal(target.p, plan_.target) < same;
  plan_.tracker = std::make_unique<planner::PurePursuit>(path, p_.tracker);
  if (!same_target) {
    plan_.best_distance = std::numeric_limits<double>::infinity();
    plan_.last_progress = simulation_->time();
    plan_.adopted_time = simulation_->time();
  }
  plan_.target = target.p;
  plan_.retreat = false;
  plan_.length = r.length;
  plan_.blocked_since = -1;
  ++adopted_;
  outputs_.AddPlan(Now(), r.path);
  // Obstacle points for the tracker's forward check: off the ground, up to the robot's height.
  std::vector<Eigen::Vector3f> obstacles;
  for (const planner::MapPoint& m : planner_->map().points()) {
    if (m.ground || Horizontal(m.p, robot) > 8.0) continue;
    const float dz = m.p.z() - robot.z();
    if (dz < -0.3f || dz > static_cast<float>(p_.obstacle_height)) continue;
    obstacles.emplace_back(m.p.x(), m.p.y(), 0.0f);
  }
  obstacles_ = std::make_unique<planner::PointIndex>(std::move(obstacles));
  if (recorder_) {
    std::vector<std::pair<Eigen::Vector3f, std::string>> sites;
    for (const planner::Site& x : r.sites) sites.emplace_back(x.p, planner::SiteKindName(x.kind));
    for (const Eigen::Vector3f& v : planner_->visited()) sites.emplace_back(v, "visited");
    recorder_->SetPlan(r.path, std::move(sites));
  }
}

void Trial::Retreat(const std::string& why) {
  long i = retreat_from_ >= 0 ? retreat_from_ : static_cast<long>(driven_.size()) - 1;
  std::vector<Eigen::Vector2d> path = {RobotPosition().head<2>().cast<double>()};
  double run = 0;
  for (; i > 0 && run < p_.retreat_distance; --i) {
    run += (driven_[static_cast<std::size_t>(i)] - driven_[static_cast<std::size_t>(i - 1)]).norm();
    if ((driven_[static_cast<std::size_t>(i - 1)] - path.back()).norm() >= 0.25) {
      path.push_back(driven_[static_cast<std::size_t>(i - 1)]);
    }
  }
  retreat_from_ = i;
  if (path.size() < 2) {
    replan_ = true;  // nowhere to go back to: plan again after the next revolution
    return;
  }
  plan_.tracker = std::make_unique<planner::PurePursuit>(path, p_.tracker);
  plan_.target = Eigen::Vector3f(static_cast<float>(path.back().x()),
                                 static_cast<float>(path.back().y()), RobotPosition().z());
  plan_.retreat = true;
  plan_.best_distance = std::numeric_limits<double>::infinity();
  plan_.last_progress = plan_.adopted_time = simulation_->time();
  faults_.push_back({{"t", Now()},
                     {"fault", "no reachable site"},
                     {"reason", why},
                     {"action", "backed off along the driven path, replanning"}});
}

void Trial::Track() {
  next_track_ += 1.0 / p_.tracker_hz;
  sim::Twist command;
  const double t = simulation_->time();
  if (t < backoff_until_) {
    mode_ = Mode::kBackingOff;
    command = {backoff_direction_ * p_.backoff_speed, 0.0};
  } else if (plan_.tracker) {
    const Eigen::Isometry3d& X = simulation_->vehicle().state().X_WR;
    const planner::TrackerCommand c =
        plan_.tracker->Compute({X.translation().head<2>(), Yaw(X)}, obstacles_.get());
    command = {c.v, c.w};
    mode_ = c.blocked ? Mode::kBlocked : c.rotating ? Mode::kRotating : Mode::kTracking;
    const double distance = Horizontal(RobotPosition(), plan_.target);
    if (distance < p_.planner.reach_radius) {  // the target is reached wherever its site went
      if (!plan_.retreat) {
        AwaitMap();
        planner_->MarkVisited(plan_.target);
        unreachable_ = 0;
      }
      plan_.tracker.reset();
      replan_ = true;
      mode_ = Mode::kWaiting;
      simulation_->vehicle().SetCommand({});
      return;
    }
    // Progress is path left to drive: a path around a building first leads away from its site.
    if (c.remaining < plan_.best_distance - p_.stall_progress) {
      plan_.best_distance = c.remaining;
      plan_.last_progress = t;
    }
    if (c.arrived) {  // the site is reached: the next plan retires it
      if (!plan_.retreat) unreachable_ = 0;
      plan_.tracker.reset();
      replan_ = true;
      mode_ = Mode::kWaiting;
      command = {};
    } else if (c.blocked) {
      if (plan_.blocked_since < 0) {
        plan_.blocked_since = t;
        ++blocks_;
      }
      if (t - plan_.blocked_since >= p_.blocked_seconds) replan_ = true;
    } else {
      plan_.blocked_since = -1;
    }
    if (plan_.tracker && t - plan_.last_progress > p_.stall_seconds) {
      ++stalls_;
      faults_.push_back({{"t", Now()},
                         {"fault", "no progress"},
                         {"site", {plan_.target.x(), plan_.target.y(), plan_.target.z()}},
                         {"action", "backed off, blacklisted the site, replanned"}});
      AwaitMap();
      if (!plan_.retreat) planner_->Blacklist(plan_.target);
      plan_.tracker.reset();
      backoff_until_ = t + p_.backoff_seconds;
      // Away from the obstacle it is stuck on: forward when that lies behind.
      backoff_direction_ = planner::EscapeDirection({X.translation().head<2>(), Yaw(X)},
                                                    obstacles_.get(), kBackoffHalfWidth, 3.0);
      replan_ = true;
      command = {backoff_direction_ * p_.backoff_speed, 0.0};
      mode_ = Mode::kBackingOff;
    }
  } else {
    mode_ = Mode::kWaiting;
  }
  simulation_->vehicle().SetCommand(command);
}

void Trial::CheckFaults() {
  const sim::VehicleState& s = simulation_->vehicle().state();
  const double dt = simulation_->world().step();
  if (!s.touching.empty()) contact_time_ += dt;
  // One collision per contact episode: contacts flicker on and off between steps while the robot
  // grinds along a body, so a body touched again within a second continues the same episode.
  for (const int body : s.touching) {
    const auto last = last_touch_.find(body);
    const bool continues = last != last_touch_.end() && simulation_->time() - last->second < 1.0;
    last_touch_[body] = simulation_->time();
    if (continues) continue;
    ++collisions_;
    const std::string& name = simulation_->world().bodies()[static_cast<std::size_t>(body)].name;
    collision_events_.push_back({{"t", Now()}, {"body", name}});
  }
  if (!s.upright) End("flipped", "the chassis turned over at t = " + std::to_string(Now()) + " s");
  const Eigen::Vector3d p = s.X_WR.translation();
  const std::optional<double> ground = simulation_->world().TerrainHeight(p.x(), p.y());
  if (!ground || p.z() < *ground - 1.0) {
    End("fell", "the robot left the terrain at t = " + std::to_string(Now()) + " s");
  }
  budget_.Update(Now(), s.distance - start_distance_, s.energy - start_energy_);
  if (budget_.exhausted()) {
    End("budget", std::string("the ") + budget_.kind() + " budget is used up");
  }
  if (g_run_interrupted) End("interrupted", "stopped by a signal at t = " + std::to_string(Now()));
}

void Trial::Log() {
  next_log_ += 1.0 / p_.log_hz;
  const sim::VehicleState& s = simulation_->vehicle().state();
  rows_.push_back({simulation_->time() - start_,
                   s,
                   {budget_.energy_j(), budget_.used(), coverage_->Fraction(), coverage_->IoU(),
                    static_cast<double>(collisions_), plan_.target.x(), plan_.target.y(),
                    static_cast<double>(static_cast<int>(mode_))}});
}

void Trial::Progress() {
  next_progress_ += 10.0;
  if (o_.quiet) return;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  std::fprintf(stderr,
               "autoscan run: t %5.0f s  coverage %5.1f %%  distance %6.1f m  budget %.1f/%.0f %s  "
               "planner %.0f ms  %.1fx real time\n",
               Now(), 100 * coverage_->Fraction(),
               simulation_->vehicle().state().distance - start_distance_, budget_.used(),
               budget_.limit(), budget_.unit(),
               stage_ms_[9].empty() ? 0.0 : core::SpreadOf(stage_ms_[9]).median,
               wall > 0 ? Now() / wall : 0.0);
}

nlohmann::json Trial::Run() {
  Setup();
  wall_start_ = std::chrono::steady_clock::now();
  sim::Simulation& simulation = *simulation_;
  lidar_->Update(simulation.vehicle().state().X_WR * X_RL_, simulation.time());
  Log();
  driven_.push_back(simulation.vehicle().state().X_WR.translation().head<2>());
  while (status_.empty()) {
    {
      const StageClock::Scope timed(clock_, StageClock::kPhysics);
      if (simulation.time() >= next_track_ - 1e-9) Track();
      simulation.Step();
    }
    driven_.push_back(simulation.vehicle().state().X_WR.translation().head<2>());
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
    if (Now() >= next_progress_) Progress();
  }
  Log();
  return Finish();
}

nlohmann::json Trial::Finish() {
  AwaitMap();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  const sim::VehicleState& end = simulation_->vehicle().state();
  const std::vector<float> confidence = planner_->Confidence();
  std::vector<Eigen::Vector3f> map_points;
  map_points.reserve(planner_->map().size());
  for (const planner::MapPoint& m : planner_->map().points()) map_points.push_back(m.p);
  const sim::SurfaceDistance truth(simulation_->world());
  std::vector<int> bodies;
  const Accuracy accuracy = ScanAccuracy(map_points, truth, 2.0, &bodies, lidar_->threads());
  std::vector<int> labels(bodies.size(), -1);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i] >= 0) {
      labels[i] = static_cast<int>(
          simulation_->world().bodies()[static_cast<std::size_t>(bodies[i])].semantic);
    }
  }
  nlohmann::json planner_ms;
  for (std::size_t k = 0; k < stage_ms_.size(); ++k) {
    const core::Spread m = core::SpreadOf(stage_ms_[k]);
    planner_ms[planner::StageTimes::kNames[k]] = {
        {"median", m.median}, {"p95", m.p95}, {"max", m.max}};
  }
  const double sim_time = Now();
  nlohmann::json metrics = {
      {"kind", "autoscan trial"},
      {"autoscan_version", VersionString()},
      {"world", spec_.file},
      {"robot", simulation_->vehicle().model().source_file},
      {"sensor", lidar_->spec().name},
      {"planner", o_.planner},
      {"seed", o_.seed},
      {"spawn",
       {{"x", spec_.robot.spawn.x}, {"y", spec_.robot.spawn.y}, {"yaw", spec_.robot.spawn.yaw}}},
      {"status", status_},
      {"reason", reason_},
      {"budget",
       {{"kind", budget_.kind()},
        {"unit", budget_.unit()},
        {"limit", budget_.limit()},
        {"used", budget_.used()}}},
      {"sim_time_s", sim_time},
      {"distance_m", end.distance - start_distance_},
      {"energy",
       {{"motor_j", end.energy - start_energy_},
        {"idle_j", p_.idle_power_w * sim_time},
        {"total_wh", budget_.energy_j() / 3600.0}}},
      {"coverage",
       {{"fraction", coverage_->Fraction()},
        {"iou", coverage_->IoU()},
        {"cell_m", coverage_->cell()},
        {"drivable_cells", coverage_->truth_cells()},
        {"scanned_cells", coverage_->scanned_cells()},
        {"time_to_90_s", time_to_90_ < 0 ? nlohmann::json() : nlohmann::json(time_to_90_)},
        {"distance_to_90_m",
         distance_to_90_ < 0 ? nlohmann::json() : nlohmann::json(distance_to_90_)}}},
      {"accuracy",
       {{"points", accuracy.points},
        {"hausdorff_m", accuracy.hausdorff},
        {"rmse_m", accuracy.rmse},
        {"p95_m", accuracy.p95},
        {"mean_m", accuracy.mean}}},
      {"integrated_curvature_rad", IntegratedCurvature(driven_)},
      {"collisions",
       {{"count", collisions_}, {"contact_time_s", contact_time_}, {"events", collision_events_}}},
      {"faults", {{"stalls", stalls_}, {"blocked", blocks_}, {"events", faults_}}},
      {"plans", {{"cycles", plans_}, {"adopted", adopted_}, {"last_status", last_plan_status_}}},
      {"sites",
       {{"visited", planner_->visited().size()}, {"blacklisted", planner_->blacklisted().size()}}},
      {"revolutions", revolutions_},
      {"map_points", map_points.size()},
      {"end_state",
       {{"x", end.X_WR.translation().x()},
        {"y", end.X_WR.translation().y()},
        {"z", end.X_WR.translation().z()},
        {"yaw", Yaw(end.X_WR)},
        {"upright", end.upright}}},
      {"params", ParamsJson(p_)},
      // Wall-clock figures: everything outside "compute" is a function of the inputs and seed.
      {"compute",
       {{"wall_time_s", wall},
        {"real_time_factor", wall > 0 ? sim_time / wall : 0.0},
        {"planner_ms", planner_ms},
        {"stage_wall_s", clock_.Json()}}},
  };
  TrialOutputs::WriteMap(out_->File("map.pcd"), planner_->map(), confidence, labels);
  core::WriteFileAtomically(out_->File("timeline.csv"),
                            TimelineCsv(rows_, simulation_->vehicle().wheels(),
                                        {"energy_total_j", "budget_used", "coverage", "iou",
                                         "collisions", "target_x", "target_y", "mode"}));
  core::WriteFileAtomically(out_->File("trajectory.tum"), TrajectoryTum(rows_));
  outputs_.WritePlans(out_->File("plan.csv"), out_->File("sites.csv"));
  if (recorder_) {
    recorder_->Close();
    metrics["video"] = {{"file", o_.recorder.video},
                        {"frames", recorder_->frames()},
                        {"snapshots", recorder_->snapshots()},
                        {"points_drawn", recorder_->display_cloud().size()}};
  }
  core::WriteFileAtomically(out_->File("metrics.json"), metrics.dump(2) + "\n");
  out_->Commit();
  return metrics;
}

}  // namespace

bool TrialEndedNormally(const std::string& status) {
  return status == "completed" || status == "budget";
}

nlohmann::json RunTrial(const TrialOptions& options) {
  g_run_interrupted = false;
  std::signal(SIGINT, OnRunInterrupt);
  std::signal(SIGTERM, OnRunInterrupt);
  Trial trial(options);
  nlohmann::json metrics;
  try {
    metrics = trial.Run();
  } catch (...) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    throw;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return metrics;
}

int RunRunCommand(const TrialOptions& options) {
  const nlohmann::json m = RunTrial(options);
  if (!options.quiet) {
    std::fprintf(stderr,
                 "autoscan run: %s (%s) after %.0f s: coverage %.1f %% (IoU %.3f), %.1f m, "
                 "%.2f Wh, %ld collisions, %.1fx real time -> %s\n",
                 m["status"].get<std::string>().c_str(), m["reason"].get<std::string>().c_str(),
                 m["sim_time_s"].get<double>(), 100 * m["coverage"]["fraction"].get<double>(),
                 m["coverage"]["iou"].get<double>(), m["distance_m"].get<double>(),
                 m["energy"]["total_wh"].get<double>(), m["collisions"]["count"].get<long>(),
                 m["compute"]["real_time_factor"].get<double>(), options.out.c_str());
  }
  return TrialEndedNormally(m["status"].get<std::string>()) ? 0 : 3;
}

}  // namespace autoscan::app

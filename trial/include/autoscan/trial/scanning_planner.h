#pragma once
/// The interface every scanning planner implements, and the registry that names them. A planner
/// sees what a real robot's planner would: each LiDAR revolution with its sensor pose and time,
/// the robot's state, the budget left and the region to scan. It returns a path to drive (or
/// that it is done, and why), the sites and layers it wants drawn, and its stage times. The trial
/// loop (trial.h) drives every planner the same way; the paper's planner is the first one
/// ("paper"), and baselines plug in beside it through RegisterPlanner().

#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/sim/field_cloud.h"
#include "autoscan/sim/vehicle_params.h"

namespace autoscan::sim {
class World;
}  // namespace autoscan::sim

namespace autoscan::trial {

/// Parameter overrides by full key ("planner.sigma"), applied in order (a later one wins).
using ParamOverrides = std::vector<std::pair<std::string, double>>;
/// Every key of a component with its value after the overrides, in table order.
using ParamValues = std::vector<std::pair<std::string, double>>;

/// One finished LiDAR revolution.
struct Revolution {
  std::vector<Eigen::Vector3f> points_W;                   // the returns in the world frame [m]
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();  // sensor pose at its end (estimated)
  double t = 0.0;                                          // its end [s], simulation clock
};

/// What the planner is asked at a planning cycle.
struct PlanRequest {
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // robot pose (estimated)
  double t = 0.0;                                          // [s], simulation clock
  double budget_left_m = 0.0;                              // the remaining budget as metres of path
};

/// A site of the planner's, for sites.csv, the video and the supervisor's comparisons.
struct PlannerSite {
  Eigen::Vector3f p = Eigen::Vector3f::Zero();  // [m], world frame
  float value = 0.0f;   // the planner's worth of it in [0, 1] (the paper's tau)
  double weight = 1.0;  // a plan's cost is its length / weight (the paper: max(tau floor, tau))
  std::string kind;     // short class name ("OA", "BE", "FR"); "visited" is the trial's
  // [m] the path graph's length from the robot to it this cycle: +inf where no path over the
  // scanned ground reaches it, NaN where the planner measured none
  double path_m = std::numeric_limits<double>::quiet_NaN();
};

/// A named set of points the planner wants drawn (its frontier, say), with a colour.
struct DisplayLayer {
  std::string name;
  std::vector<Eigen::Vector3f> points_W;
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones();
};

/// Wall time of one stage of a planning cycle.
struct StageTime {
  std::string name;
  double ms = 0.0;
};

/// The planner's answer.
struct PlanOutcome {
  enum class Status {
    kPath,         // drive `path` to `target`
    kDone,         // nothing left to scan: the trial ends "completed"
    kOverBudget,   // the next path costs more than the budget left: the trial ends "budget"
    kNoReachable,  // targets remain but none can be reached now: the supervisor backs off
  };
  Status status = Status::kDone;
  std::string status_name;  // the planner's word for it, logged in metrics.json ("path", ...)
  std::string reason;       // one line: why
  std::vector<Eigen::Vector3f> path;  // robot to target, world frame [m]; kPath only
  double length = 0.0;                // of `path` [m]
  bool refined = false;               // `path` pulled toward under-scanned points
  bool smoothed = false;              // `path` the shortest's corners rounded, not pulled
  bool time_capped = false;  // a search of this cycle stopped at a time limit: what it planned
                             // depends on the machine's speed (counted in metrics' compute)
  int target = -1;           // index into `sites` of the target; kPath only
  std::vector<PlannerSite> sites;    // the active set after this cycle
  std::vector<DisplayLayer> layers;  // extra layers to draw
  std::vector<StageTime> stage_ms;   // per stage, "total" last
};

/// The interface. Integrate() may run on another thread than the other calls (the trial merges
/// scans while the simulation drives on), never at the same time as any of them.
class ScanningPlanner {
 public:
  virtual ~ScanningPlanner() = default;
  /// Adds one revolution to the planner's map.
  virtual void Integrate(const Revolution& revolution) = 0;
  /// One planning cycle. Throws for a failure of its own (the trial ends "planner error").
  virtual PlanOutcome Plan(const PlanRequest& request) = 0;
  /// The robot came within reach_radius() of this target.
  virtual void TargetReached(const Eigen::Vector3f& target) = 0;
  /// The robot could not reach this target (it stalled): do not propose it again.
  virtual void TargetAbandoned(const Eigen::Vector3f& target) = 0;
  /// A target this close to the robot counts as reached [m].
  virtual double reach_radius() const = 0;
  /// Targets of two cycles this close together are the same target [m].
  virtual double same_target_radius() const = 0;
  /// Targets reached so far (drawn and listed in sites.csv as "visited").
  virtual std::vector<Eigen::Vector3f> Visited() const = 0;
  /// The map's obstacle points within `radius` of `robot` (horizontally) and between `below`
  /// under and `above` over it, flattened to z = 0: what the tracker's forward check avoids.
  virtual std::vector<Eigen::Vector3f> ObstaclesNear(const Eigen::Vector3f& robot, double radius,
                                                     float below, double above) const = 0;
  /// The map as map.pcd stores it: every point with the planner's per-point values.
  virtual sim::FieldCloud Map() const = 0;
  /// Every k-th of Map()'s points, k the least that leaves at most `at_most` (the accuracy over
  /// time is taken on them), and how many points the map has. By default from Map().
  virtual std::pair<std::vector<Eigen::Vector3f>, std::size_t> MapSample(std::size_t at_most) const;
  /// Counters for metrics.json under "sites" (e.g. visited, blacklisted).
  virtual std::map<std::string, long> Counters() const = 0;
  /// The route planned in advance, for a planner that drives one (a coverage route; the trial
  /// folder's route.csv); empty for a planner that chooses as it goes.
  virtual std::vector<Eigen::Vector3f> KnownRoute() const { return {}; }
};

/// position(item) of every k-th item, k the least that leaves at most `at_most`.
template <class T, class Position>
std::vector<Eigen::Vector3f> EveryKth(const std::vector<T>& items, std::size_t at_most,
                                      const Position& position) {
  const std::size_t n = items.size();
  const std::size_t stride = at_most == 0 || n <= at_most ? 1 : (n + at_most - 1) / at_most;
  std::vector<Eigen::Vector3f> sample;
  for (std::size_t i = 0; i < n; i += stride) sample.push_back(position(items[i]));
  return sample;
}

/// What a planner is built with besides its params.
struct PlannerSetup {
  std::vector<Eigen::Vector2f> region;  // the scan region's corners, world frame [m]
  int threads = 1;                      // threads it may use (its results must not depend on it)
  std::uint64_t seed = 0;               // the trial's seed, for planners that draw
  sim::VehicleParams drive;             // the robot's drive: its speeds and what it can drive over
  /// The world itself, only for planners registered with needs_known_scene (coverage planners
  /// that by design need the scene known); null for every other.
  const sim::World* known_scene = nullptr;
};

/// A registered planner: its name, what it is, its parameters (keys under `prefix`) and how to
/// build one.
struct PlannerEntry {
  std::string name;         // for --planner and metrics.json
  std::string description;  // one line for --help
  std::string prefix;       // of its parameter keys, e.g. "planner."
  bool needs_known_scene = false;
  /// Its parameters' docs (keys with the prefix) and defaults.
  std::function<std::vector<core::ParamDoc>()> docs;
  /// The value of every key after `overrides` (keys with the prefix; those of other prefixes are
  /// ignored). Throws core::InputError for an unknown key under the prefix or a bad value.
  std::function<ParamValues(const ParamOverrides& overrides)> resolve;
  /// Builds one. Throws core::InputError for bad params.
  std::function<std::unique_ptr<ScanningPlanner>(const PlannerSetup&, const ParamOverrides&)> make;
};

/// Adds a planner to the registry (a later entry of the same name replaces the earlier one).
void RegisterPlanner(PlannerEntry entry);
/// Every registered planner, by name.
std::vector<const PlannerEntry*> Planners();
/// The planner called `name`; throws core::InputError with a did-you-mean and the list.
const PlannerEntry& FindPlanner(const std::string& name);

}  // namespace autoscan::trial

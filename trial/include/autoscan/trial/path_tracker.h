#pragma once
/// The interface every path tracker implements, and the registry that names them. A tracker
/// follows one path: at each tick it sees the robot's planar pose and the obstacle points near
/// it, and returns a body twist with what it knows of its progress. The regulated pure pursuit
/// is the first one ("pure-pursuit"); others plug in beside it through RegisterTracker().

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "autoscan/planner/tracker.h"
#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

/// Follows one path, keeping its progress along it between ticks.
class PathTracker {
 public:
  virtual ~PathTracker() = default;
  /// The command for the current pose. `obstacles` (may be null) are the points the robot could
  /// hit, flattened to z = 0 (ScanningPlanner::ObstaclesNear).
  virtual planner::TrackerCommand Compute(const planner::TrackerPose& pose,
                                          const planner::PointIndex* obstacles) = 0;
  /// The path it follows, world frame [m].
  virtual const std::vector<Eigen::Vector2d>& path() const = 0;
};

/// Makes a tracker for a path (at least two points): the params are bound already.
using TrackerFactory =
    std::function<std::unique_ptr<PathTracker>(std::vector<Eigen::Vector2d> path)>;

/// A registered tracker: its name, what it is, its parameters (keys under `prefix`) and how to
/// make a factory of it.
struct TrackerEntry {
  std::string name;         // for --tracker and metrics.json
  std::string description;  // one line for --help
  std::string prefix;       // of its parameter keys, e.g. "tracker."
  std::function<std::vector<core::ParamDoc>()> docs;
  /// As PlannerEntry::resolve.
  std::function<ParamValues(const ParamOverrides& overrides)> resolve;
  /// A factory with the params bound. Throws core::InputError for bad params.
  std::function<TrackerFactory(const ParamOverrides& overrides)> make;
};

void RegisterTracker(TrackerEntry entry);
std::vector<const TrackerEntry*> Trackers();
/// The tracker called `name`; throws core::InputError with a did-you-mean and the list.
const TrackerEntry& FindTracker(const std::string& name);

}  // namespace autoscan::trial

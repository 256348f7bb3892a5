#pragma once
// Everything a trial can be tuned by: the planner's and the tracker's params and the loop's own,
// set from `--param key=value` (the keys, units and defaults: `autoscan run --help`).

#include <nlohmann/json.hpp>
#include <string>

#include "autoscan/planner/scan_planner.h"
#include "autoscan/planner/tracker.h"

namespace autoscan::app {

struct TrialParams {
  planner::PlannerParams planner;
  planner::TrackerParams tracker;
  double tracker_hz = 50.0;      // tracker ticks per simulated second
  double plan_period = 2.0;      // [s] between periodic replans (also on reach, block, stall)
  double better_plan = 0.8;      // a periodic plan replaces the current one when its cost is
                                 // below this fraction of the current one's (after commit)
  double commit_seconds = 8.0;   // a new target is kept at least this long, even if it vanishes [s]
  double stall_seconds = 10.0;   // no progress toward the target for this long is a stall [s]
  double stall_progress = 0.5;   // ... where progress is getting this much closer [m]
  double backoff_seconds = 2.0;  // after a stall: reverse for this long [s] ...
  double backoff_speed = 0.3;    // ... at this speed [m/s]
  double blocked_seconds = 1.0;  // stopped by the forward check this long: replan [s]
  int max_unreachable = 10;  // plans with no reachable site while stopped, since a site was last
                             // reached (paths in between that never reach one do not count): end
  double retreat_distance = 5.0;  // each of those backs off this far along the driven path [m]
  double obstacle_height = 1.0;   // forward check: obstacle points up to this above the base [m]
  double idle_power_w = 60.0;     // constant draw on top of the wheel motors [W]
  double coverage_cell = 0.5;     // coverage grid cell [m]
  double coverage_range = 30.0;   // ground returns count for coverage up to this range [m]
  double log_hz = 10.0;           // timeline rows per simulated second
};

/// Applies one "key=value". Throws core::InputError for an unknown key (with the closest key),
/// a value that is not a finite number, or one outside the key's range.
void SetParam(TrialParams& params, const std::string& assignment);

/// Checks the combination (throws core::InputError): the planner's and tracker's own checks.
void ValidateParams(const TrialParams& params);

/// Every key with its value, for metrics.json.
nlohmann::json ParamsJson(const TrialParams& params);

/// Every key, its unit, default and meaning, one per line, for --help.
std::string ParamHelp();

}  // namespace autoscan::app

#include "trial_params.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <variant>
#include <vector>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/params.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/sim/errors.h"
#include "command_script.h"

namespace autoscan::app {
namespace {

struct Param {
  const char* key;
  std::variant<double*, float*, int*, bool*> value;
  double min;  // exclusive unless min_inclusive
  bool min_inclusive;
  const char* meaning;
};

constexpr double kInf = 1e300;

// The table, bound to one TrialParams. The order is the order of --help and metrics.json.
std::vector<Param> Table(TrialParams& p) {
  planner::PlannerParams& pl = p.planner;
  planner::TrackerParams& t = p.tracker;
  return {
      {"planner.map-voxel", &pl.map.voxel, 0, false, "scan map voxel [m]"},
      {"planner.planning-voxel", &pl.planning_voxel, 0, false,
       "field and path ground thinning [m]"},
      {"planner.obstacle-voxel", &pl.obstacle_voxel, 0, false, "obstacle thinning [m]"},
      {"planner.graph-voxel", &pl.graph_voxel, 0, false, "path graph over the whole map [m]"},
      {"planner.quality-voxel", &pl.quality_voxel, 0, false, "box-counting query spacing [m]"},
      {"planner.blind-radius", &pl.blind_radius, 0, true, "LiDAR blind disc taken as drivable [m]"},
      {"planner.sigma", &pl.guidance.sigma, 0, false, "Eq. 2 scale and planning radius [m]"},
      {"planner.omega", &pl.guidance.omega, 0, true, "Eq. 4 weight of phi_d (<= 1)"},
      {"planner.lambda", &pl.guidance.lambda, 0, true, "Eq. 6 weight of phi (<= 1)"},
      {"planner.smoothing-sigma", &pl.guidance.smoothing_sigma, 0, false, "rho~ kernel [m]"},
      {"planner.ghpr-alpha", &pl.guidance.visibility.alpha, 1, false, "Eq. 5 kernel scale"},
      {"planner.ghpr-voxel", &pl.guidance.visibility.voxel, 0, true, "GHPR thinning [m]"},
      {"planner.nms-radius", &pl.sites.nms_radius, 0, false, "r_n, Eq. 7 [m]"},
      {"planner.site-graph-k", &pl.sites.graph_k, 0, false, "kNN site graph"},
      {"planner.min-tau", &pl.sites.min_tau, 0, true, "sites below are dropped"},
      {"planner.open-area-phi-m", &pl.sites.open_area_phi_m, 0, true, "OA when phi_m is above"},
      {"planner.history-k", &pl.history_k, 0, false, "past viewpoints for rho (k)"},
      {"planner.history-spacing", &pl.history_spacing, 0, false, "time between them [s]"},
      {"planner.reach-radius", &pl.reach_radius, 0, false, "a site this close is visited [m]"},
      {"planner.tau-floor", &pl.tau_floor, 0, false, "TSP leg cost d / max(floor, tau)"},
      {"planner.frontier-cell", &pl.frontier.cell, 0, false, "scanned-ground grid [m]"},
      {"planner.reward-radius", &pl.frontier.reward_radius, 0, false,
       "frontier cells this close reward a site [m]"},
      {"planner.min-frontier", &pl.frontier.min_cells, 0, true,
       "sites with fewer frontier cells retire (0: off)"},
      {"planner.dismiss-radius", &pl.frontier.dismiss_radius, 0, true,
       "frontier this close to a reached site is dropped [m]"},
      {"planner.frontier-clearance", &pl.frontier.min_clearance, 0, true,
       "frontier this close to an obstacle is dropped [m]"},
      {"planner.refine", &pl.refine_path, 0, true, "B-spline refinement on (1) or off (0)"},
      {"planner.refine-pull", &pl.refine.pull, 0, true, "d_c [m]"},
      {"planner.refine-removal-radius", &pl.refine.removal_radius, 0, true, "r_c [m]"},
      {"planner.clearance", &pl.geodesic.clearance, 0, false, "path clearance from obstacles [m]"},
      {"planner.max-step", &pl.geodesic.max_step, 0, false, "largest height step on a path [m]"},
      {"planner.ground-cell", &pl.ground.cell, 0, false, "ground split grid [m]"},
      {"planner.ground-max-slope", &pl.ground.max_slope_deg, 0, false, "steepest ground [deg]"},
      {"planner.ground-tolerance", &pl.ground.tolerance, 0, false, "height above envelope [m]"},
      {"planner.ground-wide-window", &pl.ground.wide_window, 0, true,
       "coarse envelope reach against wide roofs [m]"},
      {"tracker.speed", &t.speed, 0, false, "forward speed [m/s]"},
      {"tracker.lookahead-time", &t.lookahead_time, 0, false, "lookahead = speed x this [s]"},
      {"tracker.min-lookahead", &t.min_lookahead, 0, false, "[m]"},
      {"tracker.max-lookahead", &t.max_lookahead, 0, false, "[m]"},
      {"tracker.slow-radius", &t.slow_radius, 0, true, "slower on curves tighter than this [m]"},
      {"tracker.min-speed", &t.min_speed, 0, false, "floor of the regulations [m/s]"},
      {"tracker.approach", &t.approach_distance, 0, true, "slow-down before the goal [m]"},
      {"tracker.goal-tolerance", &t.goal_tolerance, 0, false, "arrived within this [m]"},
      {"tracker.rotate-angle", &t.rotate_angle, 0, false, "turn in place beyond this [rad]"},
      {"tracker.rotate-speed", &t.rotate_speed, 0, false, "[rad/s]"},
      {"tracker.rotate-clearance", &t.rotate_clearance, 0, true,
       "turning in place this near an obstacle, move away [m]"},
      {"tracker.escape-speed", &t.escape_speed, 0, true, "speed of that move [m/s]"},
      {"tracker.max-yaw-rate", &t.max_yaw_rate, 0, false, "[rad/s]"},
      {"tracker.collision-time", &t.collision_time, 0, true, "forward check horizon [s]"},
      {"tracker.collision-radius", &t.collision_radius, 0, true, "forward check radius [m]"},
      {"trial.tracker-hz", &p.tracker_hz, 0, false, "tracker rate [Hz]"},
      {"trial.plan-period", &p.plan_period, 0, false, "periodic replan [s]"},
      {"trial.better-plan", &p.better_plan, 0, false, "cost fraction a new plan must beat"},
      {"trial.commit-seconds", &p.commit_seconds, 0, true, "keep a new target this long [s]"},
      {"trial.stall-seconds", &p.stall_seconds, 0, false, "no progress this long is a stall [s]"},
      {"trial.stall-progress", &p.stall_progress, 0, false, "progress that counts [m]"},
      {"trial.backoff-seconds", &p.backoff_seconds, 0, true, "reverse after a stall [s]"},
      {"trial.backoff-speed", &p.backoff_speed, 0, true, "[m/s]"},
      {"trial.blocked-seconds", &p.blocked_seconds, 0, false, "blocked this long: replan [s]"},
      {"trial.max-unreachable", &p.max_unreachable, 0, false,
       "no-path plans since a site was last reached: end completed"},
      {"trial.retreat-distance", &p.retreat_distance, 0, false,
       "back-off when no site is "
       "reachable [m]"},
      {"trial.obstacle-height", &p.obstacle_height, 0, false, "forward check height [m]"},
      {"trial.log-hz", &p.log_hz, 0, false, "timeline rows per second"},
      {"energy.idle-power", &p.idle_power_w, 0, true, "constant draw besides the motors [W]"},
      {"metrics.coverage-cell", &p.coverage_cell, 0, false, "coverage grid cell [m]"},
      {"metrics.coverage-range", &p.coverage_range, 0, false, "ground returns counted up to [m]"},
  };
}

double Get(const Param& p) {
  return std::visit([](auto* v) { return static_cast<double>(*v); }, p.value);
}

std::string Format(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

}  // namespace

void SetParam(TrialParams& params, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos) {
    throw core::InputError("--param '" + assignment +
                           "': expected key=value, e.g. tracker.speed=0.8");
  }
  const std::string key = assignment.substr(0, eq);
  const std::vector<Param> table = Table(params);
  std::vector<std::string> keys;
  for (const Param& p : table) {
    keys.emplace_back(p.key);
    if (key != p.key) continue;
    const double v = core::ParseFiniteNumber(assignment.substr(eq + 1), "--param " + key);
    const bool above = p.min_inclusive ? v >= p.min : v > p.min;
    if (!above || v > kInf) {
      throw core::InputError("--param " + key + "=" + Format(v) + ": must be " +
                             (p.min_inclusive ? ">= " : "> ") + Format(p.min));
    }
    std::visit(
        [&](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, int> || std::is_same_v<T, bool>) {
            if (v != std::floor(v) || (std::is_same_v<T, bool> && v > 1)) {
              throw core::InputError("--param " + key + "=" + Format(v) + ": must be " +
                                     (std::is_same_v<T, bool> ? "0 or 1" : "a whole number"));
            }
          }
          *target = static_cast<T>(v);
        },
        p.value);
    return;
  }
  const std::string guess = core::DidYouMean(key, keys);
  throw core::InputError("--param: unknown key '" + key + "'" +
                         (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                         "; `autoscan run --help` lists the keys");
}

void ValidateParams(const TrialParams& params) {
  try {
    planner::ScanPlanner check(params.planner);
    planner::PurePursuit tracker({{0, 0}, {1, 0}}, params.tracker);
  } catch (const planner::PlannerInputError& e) {
    throw core::InputError(std::string("--param: ") + e.what());
  }
  const auto at_most_one = [](double v, const char* key) {
    if (v > 1.0) throw core::InputError(std::string("--param ") + key + ": must be <= 1");
  };
  at_most_one(params.planner.guidance.omega, "planner.omega");
  at_most_one(params.planner.guidance.lambda, "planner.lambda");
  at_most_one(params.planner.sites.min_tau, "planner.min-tau");
  at_most_one(params.better_plan, "trial.better-plan");
  if (params.tracker.min_lookahead > params.tracker.max_lookahead) {
    throw core::InputError("--param tracker.min-lookahead must not exceed tracker.max-lookahead");
  }
}

nlohmann::json ParamsJson(const TrialParams& params) {
  TrialParams copy = params;
  nlohmann::json out = nlohmann::json::object();
  for (const Param& p : Table(copy)) out[p.key] = Get(p);
  return out;
}

std::string ParamHelp() {
  TrialParams defaults;
  std::string out;
  for (const Param& p : Table(defaults)) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-30s %-8s %s\n", p.key, Format(Get(p)).c_str(), p.meaning);
    out += line;
  }
  return out;
}

}  // namespace autoscan::app

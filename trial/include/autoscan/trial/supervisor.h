#pragma once
/// The supervisor's rules: when a new plan replaces the one being driven, when the robot has
/// stalled or is blocked, where it backs off to when no target can be reached, when it has
/// reached its target, and how contacts count as collisions. Plain functions and small state
/// holders, so that each rule is tested on its own (as nav2 tests its regulation functions);
/// the trial loop (trial.h) applies them in order every tick.

#include <Eigen/Core>
#include <limits>
#include <map>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

/// The supervisor's params ("trial.*" keys). Key, unit, range, meaning and source of each:
/// SupervisorParamTable().
struct SupervisorParams {
  double plan_period = 2.0;
  double better_plan = 0.8;
  double commit_seconds = 8.0;
  double stall_seconds = 10.0;
  double stall_progress = 0.5;
  double backoff_seconds = 2.0;
  double backoff_speed = 0.3;
  double blocked_seconds = 1.0;
  int max_unreachable = 10;
  double retreat_distance = 5.0;
  double obstacle_height = 1.0;

  /// Throws core::InputError naming the key, the value and the rule.
  void Validate() const;
};
const core::ParamTable<SupervisorParams>& SupervisorParamTable();

/// Horizontal distance of two points [m] (float, as the map's points are, then widened).
double Horizontal(const Eigen::Vector3f& a, const Eigen::Vector3f& b);

/// Two targets this close together are the same one.
bool SameTarget(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double radius);

/// The target reached: the robot within `reach_radius` of it, wherever its site has moved since.
bool TargetReached(const Eigen::Vector3f& robot, const Eigen::Vector3f& target,
                   double reach_radius);

/// The plan being driven, as the adoption rule sees it.
struct DrivenPlan {
  bool active = false;   // a plan is being driven
  bool retreat = false;  // it is a back-off, not a path to a target
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  double adopted_time = 0.0;  // when its target was first adopted [s]
};

/// Whether a new plan (`outcome`, status kPath) replaces the one being driven. It does when the
/// cycle was forced (a target reached, a block or a stall), nothing or a back-off is being
/// driven, or it leads to the same target (a path over fresher ground). Once the current target
/// has been kept for commit_seconds, it also does when that target is gone from the active set,
/// or when the new plan's cost (length / weight) is below better_plan of the straight line to
/// the current target over that target's weight. Without this commitment two sites of nearly
/// equal cost take turns and the robot dithers between them.
bool AdoptPlan(const PlanOutcome& outcome, const DrivenPlan& current, bool forced, double now,
               const Eigen::Vector3f& robot, double same_radius, const SupervisorParams& params);

/// Progress along a path is path left to drive (a path around a building first leads away from
/// its target): the least seen so far, and when it last shrank by `min_gain`.
class ProgressWatch {
 public:
  /// A new target: no progress seen yet, the clock starts at t.
  void Restart(double t);
  /// Takes the path left at time t.
  void Update(double remaining, double t, double min_gain);
  /// No progress for longer than `seconds`.
  bool Stalled(double t, double seconds) const { return t - since_ > seconds; }

 private:
  double best_ = std::numeric_limits<double>::infinity();
  double since_ = 0.0;
};

/// How long the tracker's forward check has stopped the robot.
class BlockWatch {
 public:
  struct Tick {
    bool started = false;  // a new block began at this tick
    bool replan = false;   // blocked for blocked_seconds or more
  };
  Tick Update(bool blocked, double t, double blocked_seconds);
  void Clear() { since_ = -1.0; }

 private:
  double since_ = -1.0;  // when the current block began, -1: not blocked
};

/// A back-off along the way the robot came (always drivable). `driven` is the driven path, one
/// point per physics step; the walk starts at index `from` (or the end for -1) and goes back
/// `distance` metres, keeping points `spacing` apart.
struct Retreat {
  std::vector<Eigen::Vector2d> path;  // from the robot backwards; fewer than 2: nowhere to go
  long next_from = 0;                 // where the next back-off starts
};
Retreat RetreatPath(const std::vector<Eigen::Vector2d>& driven, long from,
                    const Eigen::Vector2d& robot, double distance, double spacing = 0.25);

/// What to do when no target is reachable: keep driving what is driven, back off, or end the
/// trial (the count of such plans while stopped has reached max_unreachable).
enum class UnreachableAction { kKeepDriving, kBackOff, kEnd };
UnreachableAction OnNoReachableTarget(bool driving, int& unreachable_count, int max_unreachable);

/// Contact episodes: contacts flicker on and off between steps while the robot grinds along a
/// body, so a body touched again within `gap` seconds continues the same episode.
class CollisionEpisodes {
 public:
  explicit CollisionEpisodes(double gap = 1.0) : gap_(gap) {}
  /// The bodies touched at time t; returns those whose contact starts a new episode.
  std::vector<int> Update(const std::vector<int>& touching, double t);

 private:
  double gap_;
  std::map<int, double> last_touch_;  // body -> when it was last touched [s]
};

}  // namespace autoscan::trial

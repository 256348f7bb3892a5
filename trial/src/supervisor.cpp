#include "autoscan/trial/supervisor.h"

#include <algorithm>

namespace autoscan::trial {

using core::Range;

const core::ParamTable<SupervisorParams>& SupervisorParamTable() {
  using P = SupervisorParams;
  static const auto table =
      core::ParamTable<P>()
          .Add("plan-period", &P::plan_period, "s", Range::Positive(),
               "periodic replan (also at once on a reach, a block or a stall)",
               "ours: a LiDAR revolution is 0.1 s, a plan 50-100 ms; docs/trial.md#planning")
          .Add("better-plan", &P::better_plan, "", Range::OpenClosed(0, 1),
               "after the commitment, a plan replaces the current one below this cost fraction",
               "ours: docs/trial.md#planning")
          .Add("commit-seconds", &P::commit_seconds, "s", Range::NonNegative(),
               "a new target is kept at least this long, even if it vanishes",
               "ours: the paper's observability step (8 s); docs/trial.md#planning")
          .Add("stall-seconds", &P::stall_seconds, "s", Range::Positive(),
               "no progress this long is a stall", "ours: docs/trial.md#faults")
          .Add("stall-progress", &P::stall_progress, "m", Range::Positive(),
               "progress is the path left shrinking by this much", "ours: docs/trial.md#faults")
          .Add("backoff-seconds", &P::backoff_seconds, "s", Range::NonNegative(),
               "after a stall, back off for this long", "ours: docs/trial.md#faults")
          .Add("backoff-speed", &P::backoff_speed, "m/s", Range::NonNegative(), "... at this speed",
               "ours: docs/trial.md#faults")
          .Add("blocked-seconds", &P::blocked_seconds, "s", Range::Positive(),
               "stopped by the forward check this long: replan", "ours: docs/trial.md#faults")
          .Add("max-unreachable", &P::max_unreachable, "", Range::AtLeast(1),
               "plans with no reachable target while stopped, since one was last reached: end "
               "completed",
               "ours: docs/trial.md#the-end")
          .Add("retreat-distance", &P::retreat_distance, "m", Range::Positive(),
               "each of those backs off this far along the driven path",
               "ours: docs/trial.md#the-end")
          .Add("obstacle-height", &P::obstacle_height, "m", Range::Positive(),
               "the forward check takes obstacle points up to this above the robot's base",
               "ours: the Husky with its LiDAR mast stands about 0.9 m");
  return table;
}

void SupervisorParams::Validate() const { SupervisorParamTable().Validate(*this, "trial."); }

double Horizontal(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return static_cast<double>((a - b).head<2>().norm());
}

bool SameTarget(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double radius) {
  return Horizontal(a, b) < radius;
}

bool TargetReached(const Eigen::Vector3f& robot, const Eigen::Vector3f& target,
                   double reach_radius) {
  return Horizontal(robot, target) < reach_radius;
}

bool AdoptPlan(const PlanOutcome& outcome, const DrivenPlan& current, bool forced, double now,
               const Eigen::Vector3f& robot, double same_radius, const SupervisorParams& params) {
  const PlannerSite& target = outcome.sites[static_cast<std::size_t>(outcome.target)];
  if (forced || !current.active || current.retreat ||
      SameTarget(target.p, current.target, same_radius)) {
    return true;
  }
  if (now - current.adopted_time < params.commit_seconds) return false;
  const auto kept = std::find_if(
      outcome.sites.begin(), outcome.sites.end(),
      [&](const PlannerSite& s) { return SameTarget(s.p, current.target, same_radius); });
  if (kept == outcome.sites.end()) return true;
  // The straight line to the current target is a lower bound of its path's length.
  return outcome.length / target.weight <
         params.better_plan * Horizontal(robot, current.target) / kept->weight;
}

void ProgressWatch::Restart(double t) {
  best_ = std::numeric_limits<double>::infinity();
  since_ = t;
}

void ProgressWatch::Update(double remaining, double t, double min_gain) {
  if (remaining < best_ - min_gain) {
    best_ = remaining;
    since_ = t;
  }
}

BlockWatch::Tick BlockWatch::Update(bool blocked, double t, double blocked_seconds) {
  Tick tick;
  if (!blocked) {
    since_ = -1.0;
    return tick;
  }
  if (since_ < 0) {
    since_ = t;
    tick.started = true;
  }
  tick.replan = t - since_ >= blocked_seconds;
  return tick;
}

Retreat RetreatPath(const std::vector<Eigen::Vector2d>& driven, long from,
                    const Eigen::Vector2d& robot, double distance, double spacing) {
  Retreat r;
  long i = from >= 0 ? from : static_cast<long>(driven.size()) - 1;
  r.path = {robot};
  double run = 0;
  for (; i > 0 && run < distance; --i) {
    const auto k = static_cast<std::size_t>(i);
    run += (driven[k] - driven[k - 1]).norm();
    if ((driven[k - 1] - r.path.back()).norm() >= spacing) r.path.push_back(driven[k - 1]);
  }
  r.next_from = i;
  return r;
}

UnreachableAction OnNoReachableTarget(bool driving, int& unreachable_count, int max_unreachable) {
  if (driving) return UnreachableAction::kKeepDriving;
  return ++unreachable_count >= max_unreachable ? UnreachableAction::kEnd
                                                : UnreachableAction::kBackOff;
}

std::vector<int> CollisionEpisodes::Update(const std::vector<int>& touching, double t) {
  std::vector<int> started;
  for (const int body : touching) {
    const auto last = last_touch_.find(body);
    const bool continues = last != last_touch_.end() && t - last->second < gap_;
    last_touch_[body] = t;
    if (!continues) started.push_back(body);
  }
  return started;
}

}  // namespace autoscan::trial

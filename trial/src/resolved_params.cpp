#include "resolved_params.h"

#include "param_overrides.h"

namespace autoscan::trial {
namespace {

using core::Range;

// A key that no part of this trial has: another planner's or tracker's, or a typo.
[[noreturn]] void RefuseKey(const std::string& key, const ResolvedParams& r) {
  for (const PlannerEntry* p : Planners()) {
    if (p != r.planner && HasPrefix(key, p->prefix)) {
      throw core::InputError("--param " + key + ": a parameter of planner '" + p->name +
                             "'; this trial runs planner '" + r.planner->name +
                             "' (choose it with --planner " + p->name + ")");
    }
  }
  for (const TrackerEntry* t : Trackers()) {
    if (t != r.tracker && HasPrefix(key, t->prefix)) {
      throw core::InputError("--param " + key + ": a parameter of tracker '" + t->name +
                             "'; this trial runs tracker '" + r.tracker->name +
                             "' (choose it with --tracker " + t->name + ")");
    }
  }
  std::vector<std::string> keys;
  for (const auto& [k, v] : r.values) keys.push_back(k);
  throw core::InputError("--param " + key + ": unknown key" + core::DidYouMeanSuffix(key, keys) +
                         "; `autoscan params` lists the keys");
}

}  // namespace

const core::ParamTable<LoopParams>& LoopParamTable() {
  using P = LoopParams;
  static const auto table =
      core::ParamTable<P>()
          .Add("trial.tracker-hz", &P::tracker_hz, "Hz", Range::Positive(), "tracker rate",
               "ours: nav2's controller default (20 Hz) and above; docs/trial.md#the-loop")
          .Nest(&P::supervisor, SupervisorParamTable(), "trial.")
          .Add("trial.log-hz", &P::log_hz, "Hz", Range::Positive(), "timeline rows per second",
               "ours: docs/trial.md#the-trial-folder")
          .Add("energy.idle-power", &P::idle_power_w, "W", Range::NonNegative(),
               "constant draw besides the wheel motors",
               "Clearpath: about 8 h standby on the Husky's 24 V 20 Ah pack (480 Wh / 8 h)")
          .Add("metrics.coverage-cell", &P::coverage_cell, "m", Range::Positive(),
               "coverage grid cell", "ours: docs/trial.md#metrics")
          .Add("metrics.coverage-range", &P::coverage_range, "m", Range::Positive(),
               "ground returns count for coverage up to this range",
               "ours: about 2.5 sigma; docs/trial.md#metrics");
  return table;
}

void LoopParams::Validate() const { LoopParamTable().Validate(*this); }

ResolvedParams ResolveParams(const std::string& planner, const std::string& tracker,
                             const ParamOverrides& overrides) {
  ResolvedParams r;
  r.planner = &FindPlanner(planner);
  r.tracker = &FindTracker(tracker);
  r.loop = ApplyOverrides(LoopParamTable(), "", overrides);
  r.values = LoopParamTable().Values(r.loop);
  for (auto& v : r.planner->resolve(overrides)) r.values.push_back(std::move(v));
  for (auto& v : r.tracker->resolve(overrides)) r.values.push_back(std::move(v));
  for (const auto& [key, value] : overrides) {
    const bool known = LoopParamTable().Has(key) || HasPrefix(key, r.planner->prefix) ||
                       HasPrefix(key, r.tracker->prefix);
    if (!known) RefuseKey(key, r);
  }
  return r;
}

}  // namespace autoscan::trial

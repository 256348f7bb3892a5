#include "resolved_params.h"

#include <algorithm>

#include "param_overrides.h"

namespace autoscan::trial {
namespace {

using core::Range;

// A key that no part of this trial has: another planner's or tracker's, or a typo.
// Whether `entry` has the key `key`.
template <class Entry>
bool Knows(const Entry& entry, const std::string& key) {
  const std::vector<core::ParamDoc> docs = entry.docs();
  return std::any_of(docs.begin(), docs.end(),
                     [&](const core::ParamDoc& d) { return d.key == key; });
}

// A planner other than `own` that has `key`: one whose keys it is (planners may share a prefix,
// as the paper's and the baselines that run its cycle do), else one of its prefix.
const PlannerEntry* OtherPlannerOf(const std::string& key, const PlannerEntry* own) {
  for (const PlannerEntry* p : Planners()) {
    if (p != own && Knows(*p, key)) return p;
  }
  for (const PlannerEntry* p : Planners()) {
    if (p != own && p->prefix != own->prefix && HasPrefix(key, p->prefix)) return p;
  }
  return nullptr;
}

[[noreturn]] void RefuseKey(const std::string& key, const ResolvedParams& r) {
  if (const PlannerEntry* p = OtherPlannerOf(key, r.planner)) {
    throw core::InputError("--param " + key + ": a parameter of planner '" + p->name +
                           "'; this trial runs planner '" + r.planner->name +
                           "' (choose it with --planner " + p->name + ")");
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
               "ours: about 2.5 sigma; docs/trial.md#metrics")
          .Add("sensor.max-range", &P::sensor_max_range, "m", Range::NonNegative(),
               "the LiDAR's farthest return, in place of the sensor file's max_range (0: the "
               "file's)",
               "ours: for the paper's viewing-distance study (Fig. ablation a); "
               "docs/trial.md#metrics")
          .Add("metrics.progress-every", &P::progress_every, "s", Range::Positive(),
               "simulated seconds between progress.csv's rows (coverage, accuracy, curvature so "
               "far)",
               "ours: docs/trial.md#the-trial-folder")
          .Add("metrics.progress-points", &P::progress_points, "", Range::AtLeast(1),
               "a progress row's accuracy is taken on every k-th map point, at most this many",
               "ours: about 17 ms a row; docs/trial.md#the-trial-folder")
          .Nest(&P::localization, LocalizationParamTable(), "localization.");
  return table;
}

void LoopParams::Validate() const { LoopParamTable().Validate(*this); }

ResolvedParams ResolveParams(const std::string& planner, const std::string& tracker,
                             const ParamOverrides& overrides) {
  ResolvedParams r;
  r.planner = &FindPlanner(planner);
  r.tracker = &FindTracker(tracker);
  // Another planner's key under this one's prefix is named as such, before this planner's own
  // table calls it unknown.
  for (const auto& [key, value] : overrides) {
    if (HasPrefix(key, r.planner->prefix) && !Knows(*r.planner, key) &&
        OtherPlannerOf(key, r.planner) != nullptr) {
      RefuseKey(key, r);
    }
  }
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

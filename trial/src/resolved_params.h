#pragma once
// A trial's parameters after its overrides: the loop's typed, the planner's and tracker's by
// their registry entries, and every key's value for metrics.json and spec.json.

#include <string>

#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/scanning_planner.h"
#include "autoscan/trial/trial.h"

namespace autoscan::trial {

struct ResolvedParams {
  LoopParams loop;
  const PlannerEntry* planner = nullptr;
  const TrackerEntry* tracker = nullptr;
  ParamValues values;  // the loop's keys, then the planner's, then the tracker's
};

/// Finds the planner and tracker and applies the overrides. Throws core::InputError for an
/// unknown planner or tracker, a key no part of this trial has (with the closest key, or the
/// planner or tracker whose key it is), or a value out of range.
ResolvedParams ResolveParams(const std::string& planner, const std::string& tracker,
                             const ParamOverrides& overrides);

}  // namespace autoscan::trial

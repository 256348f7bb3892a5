#pragma once
// A planner-library path tracker (planner::PurePursuit, planner::Stanley: a class made from a
// path and its params, with Compute(pose, obstacles) and path()) behind the tracker interface,
// its params under one prefix through their table.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autoscan/trial/path_tracker.h"
#include "param_overrides.h"

namespace autoscan::trial {

template <class Law>
class LawTracker final : public PathTracker {
 public:
  template <class Params>
  LawTracker(std::vector<Eigen::Vector2d> path, const Params& params)
      : law_(std::move(path), params) {}
  planner::TrackerCommand Compute(const planner::TrackerPose& pose,
                                  const planner::PointIndex* obstacles) override {
    return law_.Compute(pose, obstacles);
  }
  const std::vector<Eigen::Vector2d>& path() const override { return law_.path(); }

 private:
  Law law_;
};

/// The registry entry of tracker `Law` with the params of `table()` under `prefix`.
template <class Law, class Params>
TrackerEntry LawTrackerEntry(std::string name, std::string description, std::string prefix,
                             const core::ParamTable<Params>& (*table)()) {
  TrackerEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.prefix = prefix;
  const auto params_from = [table, prefix](const ParamOverrides& o) {
    return ApplyOverrides(table(), prefix, o);
  };
  e.docs = [table, prefix] { return table().Docs(prefix); };
  e.resolve = [table, prefix, params_from](const ParamOverrides& o) {
    return table().Values(params_from(o), prefix);
  };
  e.make = [params_from](const ParamOverrides& o) -> TrackerFactory {
    const Params params = params_from(o);
    return [params](std::vector<Eigen::Vector2d> path) {
      return std::make_unique<LawTracker<Law>>(std::move(path), params);
    };
  };
  return e;
}

}  // namespace autoscan::trial

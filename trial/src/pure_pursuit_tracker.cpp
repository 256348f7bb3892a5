// The regulated pure pursuit (planner::PurePursuit) behind the tracker interface: keys
// "tracker.*", registered as "pure-pursuit".

#include "autoscan/planner/tracker.h"
#include "builtins.h"
#include "param_overrides.h"

namespace autoscan::trial {
namespace {

constexpr char kPrefix[] = "tracker.";

class PurePursuitTracker final : public PathTracker {
 public:
  PurePursuitTracker(std::vector<Eigen::Vector2d> path, const planner::TrackerParams& params)
      : pursuit_(std::move(path), params) {}
  planner::TrackerCommand Compute(const planner::TrackerPose& pose,
                                  const planner::PointIndex* obstacles) override {
    return pursuit_.Compute(pose, obstacles);
  }
  const std::vector<Eigen::Vector2d>& path() const override { return pursuit_.path(); }

 private:
  planner::PurePursuit pursuit_;
};

planner::TrackerParams ParamsFrom(const ParamOverrides& overrides) {
  return ApplyOverrides(planner::TrackerParamTable(), kPrefix, overrides);
}

}  // namespace

TrackerEntry PurePursuitTrackerEntry() {
  TrackerEntry e;
  e.name = "pure-pursuit";
  e.description =
      "regulated pure pursuit (Coulter 1992; nav2's regulations): speed-scaled lookahead, "
      "curvature and approach slow-down, rotation in place, forward collision check";
  e.prefix = kPrefix;
  e.docs = [] { return planner::TrackerParamTable().Docs(kPrefix); };
  e.resolve = [](const ParamOverrides& o) {
    return planner::TrackerParamTable().Values(ParamsFrom(o), kPrefix);
  };
  e.make = [](const ParamOverrides& o) -> TrackerFactory {
    const planner::TrackerParams params = ParamsFrom(o);
    return [params](std::vector<Eigen::Vector2d> path) {
      return std::make_unique<PurePursuitTracker>(std::move(path), params);
    };
  };
  return e;
}

}  // namespace autoscan::trial

// The planner and tracker registries: a planner of one's own runs through the same trial loop
// without touching it; names and parameter keys are checked with a suggestion.

#include <gtest/gtest.h>

#include "autoscan/core/errors.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/scanning_planner.h"
#include "autoscan/trial/trial.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

using test::ErrorOf;

// Drives to one point `ahead` metres in front of where the robot stood at the first plan, then
// says it is done: the smallest planner there is. Its parameters are "goal.ahead" and
// "goal.capped" (1: every plan says a time limit stopped it).
struct GoalParams {
  double ahead = 4.0;
  int capped = 0;
};

const core::ParamTable<GoalParams>& GoalTable() {
  static const auto table = core::ParamTable<GoalParams>()
                                .Add("ahead", &GoalParams::ahead, "m", core::Range::Positive(),
                                     "how far ahead", "the test")
                                .Add("capped", &GoalParams::capped, "", core::Range::Closed(0, 1),
                                     "plans stopped by a time limit", "the test");
  return table;
}

GoalParams GoalParamsFrom(const ParamOverrides& overrides) {
  GoalParams p;
  for (const auto& [key, value] : overrides) {
    if (key.rfind("goal.", 0) == 0 && !GoalTable().Set(p, key.substr(5), value, "goal.")) {
      throw core::InputError("--param " + key + ": unknown key");
    }
  }
  return p;
}

class GoalPlanner final : public ScanningPlanner {
 public:
  explicit GoalPlanner(const GoalParams& p) : params_(p) {}
  void Integrate(const Revolution& r) override { revolutions_ += !r.points_W.empty(); }
  PlanOutcome Plan(const PlanRequest& request) override {
    PlanOutcome out;
    out.stage_ms = {{"total", 0.0}};
    out.time_capped = params_.capped == 1;
    if (reached_) {
      out.status = PlanOutcome::Status::kDone;
      out.status_name = "done";
      out.reason = "the goal was reached";
      return out;
    }
    const Eigen::Vector3f robot = request.X_WR.translation().cast<float>();
    if (!goal_) {
      goal_ = (request.X_WR * Eigen::Vector3d(params_.ahead, 0, 0)).cast<float>();
    }
    out.status = PlanOutcome::Status::kPath;
    out.status_name = "path";
    out.path = {robot, *goal_};
    out.length = (*goal_ - robot).norm();
    out.sites = {{*goal_, 1.0f, 1.0, "GOAL"}};
    out.target = 0;
    return out;
  }
  void TargetReached(const Eigen::Vector3f&) override { reached_ = true; }
  void TargetAbandoned(const Eigen::Vector3f&) override {}
  double reach_radius() const override { return 0.5; }
  double same_target_radius() const override { return 0.1; }
  std::vector<Eigen::Vector3f> Visited() const override {
    return reached_ ? std::vector<Eigen::Vector3f>{*goal_} : std::vector<Eigen::Vector3f>{};
  }
  std::vector<Eigen::Vector3f> ObstaclesNear(const Eigen::Vector3f&, double, float,
                                             double) const override {
    return {};
  }
  sim::FieldCloud Map() const override { return {}; }
  std::map<std::string, long> Counters() const override {
    return {{"revolutions_seen", revolutions_}};
  }

 private:
  GoalParams params_;
  std::optional<Eigen::Vector3f> goal_;
  bool reached_ = false;
  long revolutions_ = 0;
};

void RegisterGoalPlanner() {
  PlannerEntry e;
  e.name = "goal";
  e.description = "drives to one point ahead (a test planner)";
  e.prefix = "goal.";
  e.docs = [] { return GoalTable().Docs("goal."); };
  e.resolve = [](const ParamOverrides& o) {
    return GoalTable().Values(GoalParamsFrom(o), "goal.");
  };
  e.make = [](const PlannerSetup&, const ParamOverrides& o) {
    return std::make_unique<GoalPlanner>(GoalParamsFrom(o));
  };
  RegisterPlanner(std::move(e));
}

TrialSpec YardTrial(const std::string& planner) {
  TrialSpec spec;
  spec.world = test::SourcePath("tests/data/trial_yard.yaml");
  spec.planner = planner;
  spec.budget = {BudgetKind::kTime, 40.0};
  spec.threads = 1;
  return spec;
}

TEST(PlannerRegistry, APlannerOfOnesOwnRunsThroughTheSameLoop) {
  RegisterGoalPlanner();
  TrialSpec spec = YardTrial("goal");
  spec.params = {{"goal.ahead", 3.0}};
  const TrialResult r = RunTrial(spec);
  EXPECT_EQ(r.status, TrialStatus::kCompleted) << r.reason;
  EXPECT_EQ(r.reason, "the goal was reached");
  EXPECT_EQ(r.planner, "goal");
  EXPECT_NEAR(r.distance_m, 3.0 - 0.5, 0.4);  // to within the reach radius of the goal
  EXPECT_GT(r.planner_counters.at("revolutions_seen"), 10);
  EXPECT_EQ(r.collisions, 0);
  bool recorded = false;
  for (const auto& [key, value] : r.params)
    recorded = recorded || (key == "goal.ahead" && value == 3.0);
  EXPECT_TRUE(recorded);
  // Its keys are its own: the paper's are refused with the planner they belong to.
  spec.params = {{"planner.sigma", 10.0}};
  const std::string e = ErrorOf<core::InputError>([&] { ValidateSpec(spec); });
  EXPECT_NE(e.find("a parameter of planner 'paper'; this trial runs planner 'goal'"),
            std::string::npos)
      << e;
}

TEST(PlannerRegistry, PlansATimeLimitStoppedAreCountedAndWarnedOf) {
  RegisterGoalPlanner();
  TrialSpec spec = YardTrial("goal");
  spec.params = {{"goal.ahead", 3.0}};
  const TrialResult steady = RunTrial(spec);
  EXPECT_GT(steady.plan_cycles, 1);
  EXPECT_EQ(steady.compute.time_capped_plans, 0);
  EXPECT_EQ(TimeCapWarning(steady), "");
  spec.params = {{"goal.ahead", 3.0}, {"goal.capped", 1.0}};
  const TrialResult capped = RunTrial(spec);
  EXPECT_EQ(capped.compute.time_capped_plans, capped.plan_cycles);
  const std::string n = std::to_string(capped.plan_cycles);
  EXPECT_EQ(TimeCapWarning(capped).rfind(n + " of " + n + " plans stopped at a time limit", 0), 0u)
      << TimeCapWarning(capped);
}

TEST(PlannerRegistry, NamesTheKnownPlannersAndSuggestsTheClosest) {
  const std::string e = ErrorOf<core::InputError>([] { FindPlanner("papr"); });
  EXPECT_NE(e.find("--planner papr: unknown planner (did you mean 'paper'?)"), std::string::npos)
      << e;
  EXPECT_NE(e.find("the planners are: paper"), std::string::npos) << e;
  const std::string t = ErrorOf<core::InputError>([] { FindTracker("pure-persuit"); });
  EXPECT_NE(t.find("did you mean 'pure-pursuit'"), std::string::npos) << t;
  EXPECT_EQ(Planners().front()->name, "paper");
  EXPECT_EQ(Trackers().front()->name, "pure-pursuit");
}

TEST(TrialParams, KnownKeysAreSetAndOthersRefusedWithASuggestion) {
  TrialSpec spec = YardTrial("paper");
  spec.params = {{"tracker.speed", 0.7}, {"planner.history-k", 3}, {"trial.commit-seconds", 4}};
  EXPECT_NO_THROW(ValidateSpec(spec));
  const auto refused = [&](const std::string& key, double value) {
    spec.params = {{key, value}};
    return ErrorOf<core::InputError>([&] { ValidateSpec(spec); });
  };
  EXPECT_NE(refused("tracker.sped", 1).find("did you mean 'tracker.speed'"), std::string::npos);
  EXPECT_NE(refused("trial.comit-seconds", 1).find("did you mean 'trial.commit-seconds'"),
            std::string::npos);
  EXPECT_NE(refused("tracker.speed", -1).find("tracker.speed = -1: must be > 0"),
            std::string::npos);
  EXPECT_NE(refused("planner.history-k", 2.5).find("must be a whole number"), std::string::npos);
  EXPECT_NE(refused("planner.refine", 2).find("must be in [0, 1]"), std::string::npos);
  EXPECT_NE(refused("planner.lambda", 1.5).find("planner.lambda = 1.5: must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(refused("energy.idle-power", -5).find("must be >= 0"), std::string::npos);
  // Rules between keys.
  spec.params = {{"tracker.min-lookahead", 3.0}};
  const std::string rule = ErrorOf<core::InputError>([&] { ValidateSpec(spec); });
  EXPECT_NE(rule.find("tracker.min-lookahead = 3: must be <= tracker.max-lookahead (2.5)"),
            std::string::npos)
      << rule;
}

TEST(TrialParams, EveryKeyIsDocumentedOnceWithUnitRangeAndSource) {
  const std::vector<core::ParamDoc> docs = ParamDocsFor("paper", "pure-pursuit");
  std::set<std::string> keys;
  for (const core::ParamDoc& d : docs) {
    EXPECT_TRUE(keys.insert(d.key).second) << d.key << " twice";
    EXPECT_FALSE(d.meaning.empty()) << d.key;
    EXPECT_FALSE(d.source.empty()) << d.key;
    EXPECT_TRUE(d.range.Accepts(d.default_value)) << d.key << ": default outside its range";
  }
  // The keys of every earlier trial folder are still there.
  for (const char* key :
       {"planner.map-voxel", "planner.ghpr-alpha", "planner.site-graph-k", "planner.min-frontier",
        "planner.refine-removal-radius", "planner.ground-wide-window", "tracker.collision-radius",
        "trial.tracker-hz", "trial.retreat-distance", "energy.idle-power",
        "metrics.coverage-range"}) {
    EXPECT_EQ(keys.count(key), 1u) << key;
  }
}

}  // namespace
}  // namespace autoscan::trial

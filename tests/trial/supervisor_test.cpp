// The supervisor's rules, each on its own with hand-made inputs.

#include "autoscan/trial/supervisor.h"

#include <gtest/gtest.h>

#include "autoscan/core/errors.h"

namespace autoscan::trial {
namespace {

const SupervisorParams kParams;  // commit 8 s, better-plan 0.8
constexpr double kSame = 3.0;    // same-target radius [m]
const Eigen::Vector3f kRobot(0.0f, 0.0f, 0.0f);

// A kPath outcome to `target` with the given length, its target's weight and others' sites.
PlanOutcome PathTo(const Eigen::Vector3f& target, double length, double weight,
                   std::vector<PlannerSite> others = {}) {
  PlanOutcome o;
  o.status = PlanOutcome::Status::kPath;
  o.length = length;
  o.sites = std::move(others);
  o.sites.push_back({target, 0.8f, weight, "BE"});
  o.target = static_cast<int>(o.sites.size()) - 1;
  return o;
}

DrivenPlan Driving(const Eigen::Vector3f& target, double adopted_time) {
  return {true, false, target, adopted_time};
}

TEST(AdoptPlan, TakesAnyPlanWhenForcedIdleBackingOffOrForTheSameTarget) {
  const PlanOutcome far = PathTo({20, 0, 0}, 30.0, 1.0);
  const DrivenPlan current = Driving({-10, 0, 0}, 0.0);
  EXPECT_TRUE(AdoptPlan(far, current, true, 1.0, kRobot, kSame, kParams));  // forced
  EXPECT_TRUE(AdoptPlan(far, {}, false, 1.0, kRobot, kSame, kParams));      // nothing driven
  DrivenPlan retreat = current;
  retreat.retreat = true;
  EXPECT_TRUE(AdoptPlan(far, retreat, false, 1.0, kRobot, kSame, kParams));
  // The same target, moved by less than the radius: a fresher path to it.
  EXPECT_TRUE(
      AdoptPlan(PathTo({-8, 1, 0}, 12.0, 1.0), current, false, 1.0, kRobot, kSame, kParams));
}

TEST(AdoptPlan, KeepsANewTargetForTheCommitTime) {
  // Much cheaper, but the current target was adopted 2 s ago: kept.
  const PlanOutcome cheap = PathTo({3, 0, 0}, 3.0, 1.0);
  EXPECT_FALSE(AdoptPlan(cheap, Driving({-10, 0, 0}, 0.0), false, 2.0, kRobot, kSame, kParams));
}

TEST(AdoptPlan, AfterTheCommitTimeTakesAClearlyCheaperPlanOrOneWhenTheTargetIsGone) {
  const Eigen::Vector3f current_target(-10, 0, 0);
  const PlannerSite current_site{current_target, 0.8f, 1.0, "BE"};
  const DrivenPlan current = Driving(current_target, 0.0);
  const double t = kParams.commit_seconds + 1.0;
  // The straight line to the current target is 10 m: below 0.8 x 10 = 8 m a plan wins.
  EXPECT_TRUE(AdoptPlan(PathTo({5, 0, 0}, 7.9, 1.0, {current_site}), current, false, t, kRobot,
                        kSame, kParams));
  EXPECT_FALSE(AdoptPlan(PathTo({5, 0, 0}, 8.1, 1.0, {current_site}), current, false, t, kRobot,
                         kSame, kParams));
  // Weights divide the costs: the same 8.1 m to a target worth twice as much wins.
  EXPECT_TRUE(AdoptPlan(PathTo({5, 0, 0}, 8.1, 2.0, {current_site}), current, false, t, kRobot,
                        kSame, kParams));
  // The current target no longer among the sites: any plan wins.
  EXPECT_TRUE(AdoptPlan(PathTo({5, 0, 0}, 50.0, 1.0), current, false, t, kRobot, kSame, kParams));
}

TEST(ProgressWatch, AStallIsNoProgressOfTheGivenSizeForTheGivenTime) {
  ProgressWatch w;
  w.Restart(0.0);
  w.Update(20.0, 0.0, 0.5);
  w.Update(19.7, 5.0, 0.5);  // 0.3 m: not progress
  EXPECT_FALSE(w.Stalled(10.0, 10.0));
  EXPECT_TRUE(w.Stalled(10.1, 10.0));  // 10.1 s since the last progress at t = 0
  w.Update(19.4, 10.2, 0.5);           // 0.6 m less than the best: progress
  EXPECT_FALSE(w.Stalled(20.1, 10.0));
  EXPECT_TRUE(w.Stalled(20.3, 10.0));
  w.Restart(30.0);  // a new target: the clock starts again
  EXPECT_FALSE(w.Stalled(39.0, 10.0));
}

TEST(BlockWatch, CountsABlockOnceAndAsksForAPlanAfterTheBlockedTime) {
  BlockWatch w;
  EXPECT_FALSE(w.Update(false, 0.0, 1.0).started);
  const BlockWatch::Tick first = w.Update(true, 1.0, 1.0);
  EXPECT_TRUE(first.started);
  EXPECT_FALSE(first.replan);
  const BlockWatch::Tick later = w.Update(true, 1.5, 1.0);
  EXPECT_FALSE(later.started);
  EXPECT_FALSE(later.replan);
  EXPECT_TRUE(w.Update(true, 2.0, 1.0).replan);
  w.Update(false, 2.1, 1.0);  // free again
  EXPECT_TRUE(w.Update(true, 2.2, 1.0).started);
}

TEST(RetreatPath, GoesBackAlongTheDrivenPathByTheDistanceAndResumesWhereItStopped) {
  std::vector<Eigen::Vector2d> driven;
  for (int i = 0; i <= 100; ++i) driven.emplace_back(0.1 * i, 0.0);  // 10 m along x
  const Retreat first = RetreatPath(driven, -1, {10.0, 0.0}, 3.0);
  ASSERT_GE(first.path.size(), 2u);
  EXPECT_EQ(first.path.front(), Eigen::Vector2d(10.0, 0.0));
  EXPECT_NEAR(first.path.back().x(), 7.0, 0.11);  // 3 m back, to the driven step
  for (std::size_t i = 1; i < first.path.size(); ++i) {
    EXPECT_GE((first.path[i] - first.path[i - 1]).norm(), 0.25 - 1e-12);  // the spacing
  }
  // The next back-off goes on from there.
  const Retreat second = RetreatPath(driven, first.next_from, first.path.back(), 3.0);
  EXPECT_NEAR(second.path.back().x(), 4.0, 0.11);
  // At the start of the driven path: nowhere to go.
  EXPECT_LT(RetreatPath(driven, 0, {0.0, 0.0}, 3.0).path.size(), 2u);
}

TEST(OnNoReachableTarget, KeepsDrivingBacksOffThenEnds) {
  int count = 0;
  EXPECT_EQ(OnNoReachableTarget(true, count, 3), UnreachableAction::kKeepDriving);
  EXPECT_EQ(count, 0);  // while driving, nothing counts
  EXPECT_EQ(OnNoReachableTarget(false, count, 3), UnreachableAction::kBackOff);
  EXPECT_EQ(OnNoReachableTarget(false, count, 3), UnreachableAction::kBackOff);
  EXPECT_EQ(OnNoReachableTarget(false, count, 3), UnreachableAction::kEnd);
  EXPECT_EQ(count, 3);
}

TEST(TargetReached, WithinTheReachRadiusHorizontally) {
  EXPECT_TRUE(TargetReached({0, 0, 0}, {1.4f, 0, 5.0f}, 1.5));  // height does not count
  EXPECT_FALSE(TargetReached({0, 0, 0}, {1.6f, 0, 0}, 1.5));
  EXPECT_TRUE(SameTarget({0, 0, 0}, {2.9f, 0, 0}, 3.0));
  EXPECT_FALSE(SameTarget({0, 0, 0}, {3.1f, 0, 0}, 3.0));
}

TEST(CollisionEpisodes, ABodyTouchedAgainWithinTheGapContinuesItsEpisode) {
  CollisionEpisodes episodes(1.0);
  EXPECT_EQ(episodes.Update({4}, 0.0), std::vector<int>({4}));
  EXPECT_TRUE(episodes.Update({4}, 0.5).empty());                  // the same contact
  EXPECT_TRUE(episodes.Update({4}, 1.4).empty());                  // flickered back within 1 s
  EXPECT_EQ(episodes.Update({4, 7}, 1.6), std::vector<int>({7}));  // a second body
  EXPECT_EQ(episodes.Update({4}, 3.0), std::vector<int>({4}));     // 1.4 s later: a new one
}

TEST(SupervisorParams, TheTableChecksEveryField) {
  SupervisorParams p;
  EXPECT_NO_THROW(p.Validate());
  p.better_plan = 1.5;
  const std::string e = [&] {
    try {
      p.Validate();
    } catch (const core::InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  }();
  EXPECT_NE(e.find("trial.better-plan = 1.5: must be in (0, 1]"), std::string::npos) << e;
  EXPECT_TRUE(SupervisorParamTable().Has("max-unreachable"));
}

}  // namespace
}  // namespace autoscan::trial

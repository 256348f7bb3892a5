// Stanley's law for skid steer: the path's curvature, a kinematic unicycle that must settle on a
// circle and converge onto a line, the turn toward a path behind, the stop at the end, the
// forward check and bad input.

#include "autoscan/planner/stanley.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/point_index.h"
#include "unicycle.h"

namespace autoscan::planner {
namespace {

TEST(Stanley, PathCurvatureIsTheTurnOverTheLength) {
  const std::vector<Eigen::Vector2d> circle = test::Circle(5.0, 0.05);
  EXPECT_NEAR(PathCurvatureAt(circle, 10), 0.2, 1e-3);  // 1 / 5 m, to the left
  const std::vector<Eigen::Vector2d> right = {{0, 0}, {1, 0}, {2, -1}};
  EXPECT_NEAR(PathCurvatureAt(right, 0), -(std::numbers::pi / 4) / (0.5 * (1 + std::sqrt(2.0))),
              1e-12);
  EXPECT_EQ(PathCurvatureAt(right, 1), 0.0);  // the last segment
}

TEST(Stanley, UnicycleSettlesOnACircleAndConvergesOntoALine) {
  Stanley circle(test::Circle(5.0, 0.05));
  const auto [circle_max, circle_rms] = test::DriveUnicycle(circle, {{0, 0}, 0.0}, 25.0, 1.2);
  EXPECT_LT(circle_max, 0.01);  // the curvature fed forward keeps it on the circle
  EXPECT_LT(circle_rms, 0.005);
  Stanley line({{0, 0}, {40, 0}});
  const auto [line_max, line_rms] = test::DriveUnicycle(line, {{0, 1.0}, 0.0}, 40.0, 8.0);
  EXPECT_LT(line_max, 0.01);  // from 1 m off, the error falls about e-fold per 0.75 m
  // Without the cross-track term (a tiny gain) the robot keeps its offset: the term is what
  // brings it back.
  StanleyParams weak;
  weak.gain = 1e-6;
  Stanley drifting({{0, 0}, {40, 0}}, weak);
  EXPECT_GT(test::DriveUnicycle(drifting, {{0, 1.0}, 0.0}, 40.0, 8.0).first, 0.9);
}

TEST(Stanley, TurnsTowardAPathBehindAndStopsAtTheEnd) {
  Stanley behind({{0, 0}, {-5, 0}});
  const TrackerCommand turn = behind.Compute({{0, 0}, 0.0});
  EXPECT_TRUE(turn.rotating);
  EXPECT_EQ(turn.v, 0.0);
  EXPECT_NE(turn.w, 0.0);
  EXPECT_NEAR(turn.remaining, 5.0, 1e-9);
  Stanley end({{0, 0}, {5, 0}});
  EXPECT_TRUE(end.Compute({{4.9, 0.0}, 0.0}).arrived);
  const TrackerCommand approach = end.Compute({{4.0, 0.0}, 0.0});
  EXPECT_FALSE(approach.arrived);
  EXPECT_LT(approach.v, 1.0);  // slowing for the goal
  // Left of the path it turns right, toward it.
  Stanley line({{0, 0}, {10, 0}});
  EXPECT_LT(line.Compute({{1, 0.5}, 0.0}).w, 0.0);
  EXPECT_GT(line.Compute({{1, -0.5}, 0.0}).w, 0.0);
}

TEST(Stanley, ForwardCheckAndBadInput) {
  Stanley tracker({{0, 0}, {10, 0}});
  const PointIndex post(std::vector<Eigen::Vector3f>{{0.8f, 0.0f, 0.0f}});  // flattened
  const TrackerCommand c = tracker.Compute({{0, 0}, 0.0}, &post);
  EXPECT_TRUE(c.blocked);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_THROW(Stanley({{0, 0}}), PlannerInputError);
  StanleyParams bad;
  bad.gain = -1.0;
  EXPECT_THROW(Stanley({{0, 0}, {1, 0}}, bad), PlannerInputError);
  StanleyParams slow;
  slow.regulation.speed = 0.0;
  EXPECT_THROW(Stanley({{0, 0}, {1, 0}}, slow), PlannerInputError);
  // Its keys: its own three and the pure pursuit's regulations, not the lookahead.
  std::vector<std::string> keys;
  for (const core::ParamDoc& d : StanleyParamTable().Docs("stanley.")) keys.push_back(d.key);
  EXPECT_EQ(keys.front(), "stanley.gain");
  EXPECT_NE(std::find(keys.begin(), keys.end(), "stanley.speed"), keys.end());
  EXPECT_EQ(std::find(keys.begin(), keys.end(), "stanley.lookahead-time"), keys.end());
}

}  // namespace
}  // namespace autoscan::planner

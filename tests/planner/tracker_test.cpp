// Pure pursuit: the plain functions, and a kinematic unicycle that must reach the analytic
// steady state (pure pursuit on a circle settles on the circle itself).

#include "autoscan/planner/tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/point_index.h"
#include "unicycle.h"

namespace autoscan::planner {
namespace {

using test::Circle;
using test::DriveUnicycle;

TEST(Tracker, PlainFunctions) {
  const TrackerParams p;
  EXPECT_DOUBLE_EQ(LookaheadDistance(1.0, p), 1.2);
  EXPECT_DOUBLE_EQ(LookaheadDistance(0.1, p), 0.6);   // clamped up
  EXPECT_DOUBLE_EQ(LookaheadDistance(10.0, p), 2.5);  // clamped down
  EXPECT_DOUBLE_EQ(PursuitCurvature({2, 0}), 0.0);
  EXPECT_DOUBLE_EQ(PursuitCurvature({1, 1}), 1.0);  // 2 y / l^2 = 2 / 2
  EXPECT_DOUBLE_EQ(PursuitCurvature({1, -1}), -1.0);
  EXPECT_DOUBLE_EQ(RegulatedSpeed(0.0, 100.0, p), 1.0);
  EXPECT_NEAR(RegulatedSpeed(1.0, 100.0, p), 1.0 / 1.5, 1e-12);  // a 1 m radius: slowed
  EXPECT_NEAR(RegulatedSpeed(0.0, 0.75, p), 0.5, 1e-12);         // half way into the approach
  EXPECT_NEAR(RegulatedSpeed(0.0, 0.01, p), 0.2, 1e-12);         // never below min_speed
  std::size_t segment = 99;
  const Eigen::Vector2d q = LookaheadPoint({{0, 0}, {10, 0}, {10, 10}}, {3, 1}, 2.0, 0, &segment);
  EXPECT_EQ(segment, 0u);
  EXPECT_TRUE(q.isApprox(Eigen::Vector2d(5, 0)));
  EXPECT_TRUE(LookaheadPoint({{0, 0}, {10, 0}, {10, 10}}, {9, 0}, 3.0, 0, &segment)
                  .isApprox(Eigen::Vector2d(10, 2)));  // around the corner
  EXPECT_TRUE(
      LookaheadPoint({{0, 0}, {1, 0}}, {0.5, 0}, 3.0, 0, &segment).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_NEAR(CrossTrackError({{0, 0}, {10, 0}}, {4, -0.3}), 0.3, 1e-12);
  // A lookahead of 0 is the projection itself, at a segment's end too (not 0 / 0).
  EXPECT_TRUE(LookaheadPoint({{0, 0}, {10, 0}, {10, 10}}, {11, -1}, 0.0, 0, &segment)
                  .isApprox(Eigen::Vector2d(10, 0)));
  EXPECT_TRUE(
      LookaheadPoint({{0, 0}, {10, 0}}, {3, 1}, 0.0, 0, &segment).isApprox(Eigen::Vector2d(3, 0)));
  // Past the end of a long first segment the projection moves on to the next one.
  LookaheadPoint({{0, 0}, {6, 0}, {10, 3}}, {7.0, 0.8}, 1.2, 0, &segment);
  EXPECT_EQ(segment, 1u);
}

TEST(Tracker, UnicycleSettlesOnACircleAndALine) {
  PurePursuit circle(Circle(5.0, 0.05));
  const auto [circle_max, circle_rms] = DriveUnicycle(circle, {{0, 0}, 0.0}, 25.0, 1.2);
  std::printf("unicycle on a 5 m circle: max %.4f m, RMS %.4f m\n", circle_max, circle_rms);
  EXPECT_LT(circle_max, 0.02);  // the analytic steady state is on the circle itself
  PurePursuit line({{0, 0}, {40, 0}});
  const auto [line_max, line_rms] = DriveUnicycle(line, {{0, 1.0}, 0.0}, 40.0, 8.0);
  std::printf("unicycle on a line from 1 m off: max %.4f m, RMS %.4f m after 8 m\n", line_max,
              line_rms);
  EXPECT_LT(line_max, 0.01);
}

TEST(Tracker, RotatesTowardAPathBehindAndStopsAtTheEnd) {
  PurePursuit behind({{0, 0}, {-5, 0}});
  const TrackerCommand turn = behind.Compute({{0, 0}, 0.0});
  EXPECT_TRUE(turn.rotating);
  EXPECT_EQ(turn.v, 0.0);
  EXPECT_NE(turn.w, 0.0);
  PurePursuit end({{0, 0}, {5, 0}});
  EXPECT_TRUE(end.Compute({{4.9, 0.0}, 0.0}).arrived);
  const TrackerCommand approach = end.Compute({{4.0, 0.0}, 0.0});
  EXPECT_FALSE(approach.arrived);
  EXPECT_LT(approach.v, 1.0);  // slowing for the goal
}

TEST(Tracker, ForwardCheckStopsBeforeAnObstacle) {
  PurePursuit tracker({{0, 0}, {10, 0}});
  const PointIndex post(std::vector<Eigen::Vector3f>{{0.8f, 0.0f, 0.0f}});  // flattened
  const TrackerCommand c = tracker.Compute({{0, 0}, 0.0}, &post);
  EXPECT_TRUE(c.blocked);
  EXPECT_EQ(c.v, 0.0);
  const PointIndex aside(std::vector<Eigen::Vector3f>{{0.8f, 3.0f, 0.0f}});
  EXPECT_FALSE(tracker.Compute({{0, 0}, 0.0}, &aside).blocked);
  EXPECT_THROW(PurePursuit({{0, 0}}), PlannerInputError);
  EXPECT_THROW(PurePursuit({{0, 0}, {1, 0}}, {.speed = -1.0}), PlannerInputError);
}

TEST(Tracker, ReportsThePathLengthLeft) {
  // An L: 6 m east, then 4 m north.
  PurePursuit tracker({{0, 0}, {6, 0}, {6, 4}});
  EXPECT_NEAR(tracker.Compute({{2, 0.1}, 0.0}).remaining, 8.0, 0.02);
  EXPECT_NEAR(tracker.Compute({{6, 1}, std::numbers::pi / 2}).remaining, 3.0, 0.02);
  // Turning in place toward a path behind still reports it.
  PurePursuit behind({{0, 0}, {-5, 0}});
  const TrackerCommand c = behind.Compute({{0, 0}, 0.0});
  EXPECT_TRUE(c.rotating);
  EXPECT_NEAR(c.remaining, 5.0, 1e-6);
}

TEST(Tracker, TurningInPlaceMovesAwayFromANearObstacle) {
  // The path starts behind the robot: it turns in place.
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {-5, 0}};
  const TrackerPose pose{{0, 0}, 0.0};
  PurePursuit free(path);
  EXPECT_EQ(free.Compute(pose).v, 0.0);
  const PointIndex ahead({{0.6f, 0.0f, 0.0f}});
  PurePursuit near(path);
  const TrackerCommand c = near.Compute(pose, &ahead);
  EXPECT_TRUE(c.rotating);
  EXPECT_DOUBLE_EQ(c.v, -TrackerParams{}.escape_speed);
  EXPECT_NE(c.w, 0.0);
  const PointIndex behind({{-0.5f, 0.2f, 0.0f}});
  EXPECT_DOUBLE_EQ(PurePursuit(path).Compute(pose, &behind).v, TrackerParams{}.escape_speed);
  // Boxed in on both sides: it only turns.
  const PointIndex both({{0.6f, 0.0f, 0.0f}, {-0.7f, 0.0f, 0.0f}});
  EXPECT_EQ(PurePursuit(path).Compute(pose, &both).v, 0.0);
  // Off: rotate_clearance 0.
  EXPECT_EQ(PurePursuit(path, {.rotate_clearance = 0.0}).Compute(pose, &ahead).v, 0.0);
}

// Turns in place toward a path behind while the ground carries the robot backwards at `walk`
// (skid steer on a side slope), at 50 Hz, starting at `speed` and braking at 3 m/s^2 toward
// what is asked (the Husky's limit); returns how far the turn ends from where the robot was when
// the hold began (rotate_hold_after into the turn) and, in `slowest`, the most negative speed
// asked.
double TurnOnASlope(const TrackerParams& params, double walk, double speed = 0.0,
                    double* slowest = nullptr) {
  PurePursuit tracker({{0, 0}, {-5, 0}}, params);
  TrackerPose pose{{0, 0}, 0.0, 0.0};
  const double dt = 0.02;
  std::optional<Eigen::Vector2d> held_at;
  double least = 0.0;
  for (int k = 0; k < 500; ++k) {
    const TrackerCommand c = tracker.Compute(pose);
    if (!c.rotating) break;
    if (!held_at && pose.t >= params.rotate_hold_after) held_at = pose.p;
    least = std::min(least, c.v);
    speed += std::clamp(c.v - speed, -3.0 * dt, 3.0 * dt);
    pose.p += (speed - walk) * dt * Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw));
    pose.yaw += c.w * dt;
    pose.t += dt;
  }
  if (slowest != nullptr) *slowest = least;
  return held_at ? (pose.p - *held_at).norm() : 0.0;
}

TEST(Tracker, TurningInPlaceHoldsWhereItStopped) {
  // Without the hold a 0.3 m/s walk takes the robot 0.45 m after the first half second; with
  // it, the robot stays near where it was then: walk / gain (the P controller's steady error) along
  // its heading, and what the turning heading has not yet brought in line with it across.
  const double walk = 0.3;
  const double unheld = TurnOnASlope({.rotate_hold_gain = 0.0}, walk);
  const double held = TurnOnASlope({}, walk);
  EXPECT_GT(unheld, 0.4);
  EXPECT_LT(held, 0.15);
  EXPECT_LT(held, unheld / 4.0);
  // Coasting into the turn at 0.8 m/s on level ground, it is not pulled back.
  double slowest = 0.0;
  EXPECT_LT(TurnOnASlope({}, 0.0, 0.8, &slowest), 0.02);
  EXPECT_GE(slowest, 0.0);
  // Standing on level ground the hold asks for nothing.
  PurePursuit level({{0, 0}, {-5, 0}});
  const double after = TrackerParams{}.rotate_hold_after;
  EXPECT_EQ(level.Compute({{0, 0}, 0.0, 0.0}).v, 0.0);
  // Still braking (before rotate_hold_after) it is not pulled back; then it is, from where it
  // had stopped, at most rotate_hold_speed.
  EXPECT_EQ(level.Compute({{0.3, 0}, 0.0, 0.5 * after}).v, 0.0);
  EXPECT_EQ(level.Compute({{0.3, 0}, 0.0, after}).v, 0.0);
  EXPECT_DOUBLE_EQ(level.Compute({{0.4, 0}, 0.0, after + 0.1}).v, -0.4);
  EXPECT_DOUBLE_EQ(level.Compute({{1.3, 0}, 0.0, after + 0.2}).v,
                   -TrackerParams{}.rotate_hold_speed);
}

TEST(Tracker, EscapeDirectionBacksAwayFromTheNearerObstacle) {
  const TrackerPose pose{{0, 0}, 0.0};
  EXPECT_EQ(EscapeDirection(pose, nullptr, 0.5, 3.0), -1);
  const PointIndex ahead({{1.0f, 0.1f, 0.0f}});
  EXPECT_EQ(EscapeDirection(pose, &ahead, 0.5, 3.0), -1);
  const PointIndex behind({{-0.8f, -0.2f, 0.0f}, {2.5f, 0.0f, 0.0f}});
  EXPECT_EQ(EscapeDirection(pose, &behind, 0.5, 3.0), 1);
  // Beside the robot, off its centre line, or out of reach: reverse as usual.
  const PointIndex aside({{-0.5f, 1.0f, 0.0f}, {-4.0f, 0.0f, 0.0f}});
  EXPECT_EQ(EscapeDirection(pose, &aside, 0.5, 3.0), -1);
  // Heading west, the same point behind the robot is ahead of it.
  EXPECT_EQ(EscapeDirection({{0, 0}, std::numbers::pi}, &behind, 0.5, 3.0), -1);
}

}  // namespace
}  // namespace autoscan::planner

// Pure pursuit driving the simulated Husky (Bullet skid steer) along a line and a 5 m circle.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "autoscan/planner/tracker.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/plan_files.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

struct TrackingErrors {
  double max = 0.0, rms = 0.0, travelled = 0.0;
};

// The tracker at 50 Hz over the 240 Hz physics, for `seconds` or until it arrives; errors are
// taken once the robot has covered one lookahead.
TrackingErrors Drive(sim::Simulation& sim, planner::PurePursuit& tracker, double seconds) {
  TrackingErrors e;
  const double start = sim.time();
  double next = start, sum2 = 0.0;
  int n = 0;
  sim::Twist command;
  Eigen::Vector3d last = sim.vehicle().state().X_WR.translation();
  while (sim.time() - start < seconds) {
    const Eigen::Isometry3d& X = sim.vehicle().state().X_WR;
    if (sim.time() >= next - 1e-9) {
      next += 1.0 / 50.0;
      const planner::TrackerCommand c = tracker.Compute(
          {X.translation().head<2>(), std::atan2(X.linear()(1, 0), X.linear()(0, 0))});
      if (c.arrived) break;
      command = {c.v, c.w};
      sim.vehicle().SetCommand(command);
    }
    sim.Step();
    const Eigen::Vector3d p = sim.vehicle().state().X_WR.translation();
    e.travelled += (p - last).head<2>().norm();
    last = p;
    if (e.travelled > planner::LookaheadDistance(1.0, {})) {
      const double err = planner::CrossTrackError(tracker.path(), p.head<2>());
      e.max = std::max(e.max, err);
      sum2 += err * err;
      ++n;
    }
  }
  e.rms = n > 0 ? std::sqrt(sum2 / n) : 0.0;
  return e;
}

TEST(Tracking, HuskyFollowsALineAndACircleAtOneMetrePerSecond) {
  sim::Simulation sim(sim::LoadWorldSpec(test::SourcePath("worlds/flat.yaml")));
  sim.Settle();
  const Eigen::Isometry3d X0 = sim.vehicle().state().X_WR;
  const Eigen::Vector2d p0 = X0.translation().head<2>();
  const Eigen::Vector2d forward(X0.linear()(0, 0), X0.linear()(1, 0));
  planner::PurePursuit line({p0, p0 + 25.0 * forward.normalized()});
  const TrackingErrors l = Drive(sim, line, 40.0);
  std::printf("husky on a line: max %.4f m, RMS %.4f m over %.1f m\n", l.max, l.rms, l.travelled);
  EXPECT_GT(l.travelled, 20.0);
  EXPECT_LT(l.max, 0.15);
  EXPECT_LT(l.rms, 0.05);

  // A 5 m circle to the left, starting where the robot now stands, tangent to its heading.
  const Eigen::Isometry3d X1 = sim.vehicle().state().X_WR;
  const double yaw = std::atan2(X1.linear()(1, 0), X1.linear()(0, 0));
  const Eigen::Vector2d centre =
      X1.translation().head<2>() + 5.0 * Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
  std::vector<Eigen::Vector2d> circle;
  for (int i = 0; i <= 630; ++i) {
    const double a = yaw - std::numbers::pi / 2 + 2 * std::numbers::pi * i / 630.0;
    circle.push_back(centre + 5.0 * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  planner::PurePursuit round(circle);
  const TrackingErrors c = Drive(sim, round, 45.0);
  std::printf("husky on a 5 m circle: max %.4f m, RMS %.4f m over %.1f m\n", c.max, c.rms,
              c.travelled);
  EXPECT_GT(c.travelled, 28.0);
  EXPECT_LT(c.max, 0.15);
}

}  // namespace
}  // namespace autoscan::trial

namespace autoscan::trial {
namespace {

// Every shipped course reads back and starts where the shipped worlds spawn the robot: at the
// origin, heading +x (worlds/paths/README.md).
TEST(Courses, EveryShippedCourseStartsAtTheOriginHeadingX) {
  int courses = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::SourcePath("worlds/paths"))) {
    if (entry.path().extension() != ".csv") continue;
    ++courses;
    const std::vector<Eigen::Vector3d> path = ReadPathCsv(entry.path().string());
    ASSERT_GE(path.size(), 2u) << entry.path();
    EXPECT_LT(path[0].head<2>().norm(), 1e-9) << entry.path();
    const Eigen::Vector2d first = (path[1] - path[0]).head<2>();
    EXPECT_GT(first.x(), 0.0) << entry.path();
    EXPECT_LT(std::abs(std::atan2(first.y(), first.x())), 0.3) << entry.path();  // about +x
    double length = 0.0;
    for (std::size_t k = 1; k < path.size(); ++k) {
      length += (path[k] - path[k - 1]).head<2>().norm();
    }
    EXPECT_GT(length, 10.0) << entry.path();
  }
  EXPECT_GE(courses, 9);
}

}  // namespace
}  // namespace autoscan::trial

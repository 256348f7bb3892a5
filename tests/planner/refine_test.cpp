// Path refinement: resampling, the cubic B-spline and the pull toward under-scanned points.

#include "autoscan/planner/refine.h"

#include <gtest/gtest.h>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

PointIndex GroundGrid() {
  std::vector<Eigen::Vector3f> g;
  for (float x = -2; x <= 12; x += 0.25f)
    for (float y = -6; y <= 6; y += 0.25f) g.emplace_back(x, y, 0.0f);
  return PointIndex(g);
}

TEST(Refine, ResampleKeepsSpacingAndEnds) {
  const auto s = Resample({{0, 0, 0}, {4, 0, 0}, {4, 6, 0}}, 0.25f);
  ASSERT_EQ(s.size(), 41u);
  EXPECT_EQ(s.front(), Eigen::Vector3f(0, 0, 0));
  EXPECT_EQ(s.back(), Eigen::Vector3f(4, 6, 0));
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LE((s[i] - s[i - 1]).norm(), 0.25f + 1e-5f);
  EXPECT_NEAR(PolylineLength({{0, 0, 0}, {4, 0, 0}, {4, 6, 0}}), 10.0, 1e-9);
}

TEST(Refine, BSplineStartsAndEndsOnItsEndsAndStaysInTheHull) {
  const std::vector<Eigen::Vector3f> control = {{0, 0, 0}, {2, 4, 0}, {6, 4, 0}, {8, 0, 0}};
  const auto curve = CubicBSpline(control, 0.1f);
  EXPECT_EQ(curve.front(), control.front());
  EXPECT_EQ(curve.back(), control.back());
  for (const auto& q : curve) {
    EXPECT_GE(q.y(), -1e-5f);
    EXPECT_LE(q.y(), 4.0f);
    EXPECT_LT(q.y(), 3.1f);  // a B-spline does not reach its inner control points
  }
  // Collinear control points give the straight line.
  for (const auto& q : CubicBSpline({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {3, 3, 0}, {5, 5, 0}}, 0.2f))
    EXPECT_NEAR(q.x(), q.y(), 1e-5f);
  EXPECT_THROW(CubicBSpline({{0, 0, 0}}, 0.1f), PlannerInputError);
}

TEST(Refine, PullsTowardUnderScannedPointsAndFallsBackWhenUnsafe) {
  const std::vector<Eigen::Vector3f> shortest = {{0, 0, 0}, {10, 0, 0}};
  const PointIndex ground = GroundGrid();
  const PointIndex no_obstacles(std::vector<Eigen::Vector3f>{});
  // An under-scanned spot 3 m to the side of the middle, a well-scanned one on the other side.
  const std::vector<Eigen::Vector3f> candidates = {{5, 3, 0}, {5, -3, 0}};
  const RefinedPath r = RefinePath(shortest, candidates, {1.4f, 2.3f}, no_obstacles, ground);
  ASSERT_TRUE(r.refined);
  EXPECT_EQ(r.points.front(), shortest.front());
  EXPECT_EQ(r.points.back(), shortest.back());
  float max_y = -1, min_y = 1;
  for (const auto& q : r.points) {
    max_y = std::max(max_y, q.y());
    min_y = std::min(min_y, q.y());
  }
  EXPECT_GT(max_y, 0.5f);    // toward the under-scanned spot
  EXPECT_GT(min_y, -1e-4f);  // not toward the well-scanned one
  EXPECT_GT(r.length, 10.0);
  // Nothing under-scanned: the shortest path as it was.
  const RefinedPath same = RefinePath(shortest, candidates, {2.0f, 2.5f}, no_obstacles, ground);
  EXPECT_FALSE(same.refined);
  EXPECT_EQ(same.points, shortest);
  // A post where the curve would pass: it falls back rather than break the 1 m clearance.
  const PointIndex post(std::vector<Eigen::Vector3f>{{5, 1.0f, 0.5f}});
  const RefinedPath safe = RefinePath(shortest, candidates, {1.4f, 2.3f}, post, ground);
  EXPECT_FALSE(safe.refined);
  EXPECT_EQ(safe.points, shortest);
}

}  // namespace
}  // namespace autoscan::planner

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
  // Nothing under-scanned: the B-spline over the path's own samples, a straight path on its line.
  const RefinedPath same = RefinePath(shortest, candidates, {2.0f, 2.5f}, no_obstacles, ground);
  EXPECT_FALSE(same.refined);
  EXPECT_TRUE(same.smoothed);
  for (const auto& q : same.points) EXPECT_NEAR(q.y(), 0.0f, 1e-5f);
  EXPECT_NEAR(same.length, 10.0, 1e-3);
  // A post where the pulled curve would pass: not pulled rather than break the 1 m clearance,
  // the straight path only smoothed; a post on the path itself leaves the path as it was.
  const PointIndex post(std::vector<Eigen::Vector3f>{{5, 1.0f, 0.5f}});
  const RefinedPath safe = RefinePath(shortest, candidates, {1.4f, 2.3f}, post, ground);
  EXPECT_FALSE(safe.refined);
  EXPECT_TRUE(safe.smoothed);
  for (const auto& q : safe.points) EXPECT_NEAR(q.y(), 0.0f, 1e-5f);
  const PointIndex on_path(std::vector<Eigen::Vector3f>{{5, 0.5f, 0.5f}});
  const RefinedPath kept = RefinePath(shortest, candidates, {1.4f, 2.3f}, on_path, ground);
  EXPECT_FALSE(kept.refined || kept.smoothed);
  EXPECT_EQ(kept.points, shortest);
}

// The largest heading change between consecutive segments of a polyline [rad].
float SharpestTurn(const std::vector<Eigen::Vector3f>& path) {
  float sharpest = 0.0f;
  for (std::size_t i = 2; i < path.size(); ++i) {
    const Eigen::Vector2f a = (path[i - 1] - path[i - 2]).head<2>().normalized();
    const Eigen::Vector2f b = (path[i] - path[i - 1]).head<2>().normalized();
    sharpest = std::max(sharpest, std::acos(std::clamp(a.dot(b), -1.0f, 1.0f)));
  }
  return sharpest;
}

TEST(Refine, TheSplineRoundsACornerWithNothingUnderScanned) {
  const std::vector<Eigen::Vector3f> corner = {{0, 0, 0}, {5, 0, 0}, {5, 5, 0}};
  const PointIndex no_obstacles(std::vector<Eigen::Vector3f>{});
  const RefinedPath r = RefinePath(corner, {}, {}, no_obstacles, GroundGrid());
  ASSERT_TRUE(r.smoothed);
  EXPECT_EQ(r.points.front(), corner.front());
  EXPECT_EQ(r.points.back(), corner.back());
  EXPECT_NEAR(SharpestTurn(corner), 1.5708f, 1e-4f);
  EXPECT_LT(SharpestTurn(r.points), 0.6f);  // the right angle spread over several samples
  EXPECT_LT(r.length, 10.0);                // and cut
}

// A staircase of grid steps becomes the straight line wherever the line is drivable, and goes
// round what is not.
TEST(Shortcut, PullsTheStringWhereTheLineIsDrivable) {
  std::vector<Eigen::Vector3f> stairs;
  for (int k = 0; k <= 10; ++k) {
    stairs.emplace_back(static_cast<float>(k), static_cast<float>(k), 0.0f);
    if (k < 10) stairs.emplace_back(static_cast<float>(k + 1), static_cast<float>(k), 0.0f);
  }
  const auto anywhere = [](const Eigen::Vector3f&) { return true; };
  EXPECT_EQ(Shortcut(stairs, 0.25f, anywhere),
            (std::vector<Eigen::Vector3f>{stairs.front(), stairs.back()}));
  // A post above the diagonal: the line may not pass within 0.3 m of it, the stairs keep 0.4 m.
  const Eigen::Vector2f post(4.6f, 5.0f);
  const auto around_post = [&](const Eigen::Vector3f& q) {
    return (q.head<2>() - post).norm() >= 0.3f;
  };
  const std::vector<Eigen::Vector3f> bent = Shortcut(stairs, 0.25f, around_post);
  ASSERT_GE(bent.size(), 3u);
  EXPECT_EQ(bent.front(), stairs.front());
  EXPECT_EQ(bent.back(), stairs.back());
  for (std::size_t i = 1; i < bent.size(); ++i) {
    for (float t = 0.0f; t <= 1.0f; t += 0.01f) {
      const Eigen::Vector3f q = bent[i - 1] + t * (bent[i] - bent[i - 1]);
      // Checked every 0.25 m: between two checks the line dips at most 3 cm into the disc.
      EXPECT_GE((q.head<2>() - post).norm(), 0.27f) << q.transpose();
    }
  }
  EXPECT_LT(PolylineLength(bent), PolylineLength(stairs));
  const std::vector<Eigen::Vector3f> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(Shortcut(two, 0.25f, anywhere), two);
  EXPECT_THROW(Shortcut(stairs, 0.0f, anywhere), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

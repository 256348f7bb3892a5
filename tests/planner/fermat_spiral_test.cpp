// The Fermat-spiral coverage route (docs/planner.md#fermat-spiral) on known rasters, and the
// legs a known route is driven in.

#include "autoscan/planner/fermat_spiral.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/route_legs.h"

namespace autoscan::planner {
namespace {

// An axis-aligned box [m], lo to hi.
struct Box {
  Eigen::Vector2d lo, hi;
  bool Holds(const Eigen::Vector2d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  // Distance from p outside the box to it (0 inside).
  double Distance(const Eigen::Vector2d& p) const {
    return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
  }
};

// A w x h m drivable rectangle of 0.25 m cells from the origin, but for `blocked` boxes.
DrivableRaster Rectangle(double w, double h, const std::vector<Box>& blocked = {}) {
  DrivableRaster area;
  area.cell = 0.25;
  area.origin = Eigen::Vector2d::Constant(0.125);
  area.nx = static_cast<int>(w / area.cell);
  area.ny = static_cast<int>(h / area.cell);
  area.drivable.assign(static_cast<std::size_t>(area.nx * area.ny), 1);
  for (int y = 0; y < area.ny; ++y) {
    for (int x = 0; x < area.nx; ++x) {
      const Eigen::Vector2d c = area.Centre(x, y);
      if (std::any_of(blocked.begin(), blocked.end(), [&](const Box& b) { return b.Holds(c); })) {
        area.drivable[static_cast<std::size_t>(y * area.nx + x)] = 0;
      }
    }
  }
  return area;
}

double NearestOnRoute(const std::vector<Eigen::Vector2d>& route, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q : route) best = std::min(best, (q - p).norm());
  return best;
}

// Every drivable cell lies within `reach` of a point of the route (its points 0.5 m apart).
void ExpectCovers(const DrivableRaster& area, const CoverageRoute& route, double reach) {
  long far = 0;
  for (int y = 0; y < area.ny; y += 2) {
    for (int x = 0; x < area.nx; x += 2) {
      if (area.At(x, y) && NearestOnRoute(route.points, area.Centre(x, y)) > reach) ++far;
    }
  }
  EXPECT_EQ(far, 0) << "cells farther than " << reach << " m from the route";
}

// Consecutive points at most 0.5 m apart: one connected route.
void ExpectConnected(const CoverageRoute& route) {
  ASSERT_GE(route.points.size(), 2u);
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    ASSERT_LE((route.points[i] - route.points[i - 1]).norm(), 0.5 + 1e-9) << i;
  }
}

TEST(FermatSpiral, OnAnEmptyRectangleThePassesAreWApartAndCoverIt) {
  const DrivableRaster area = Rectangle(60, 44);
  FermatSpiralParams p;  // w = 2 x 12 x 0.7 = 16.8 m
  const CoverageRoute route = FermatSpiralRoute(area, {30, 22}, p);
  ExpectConnected(route);
  EXPECT_NEAR(route.spacing, 16.8, 1e-5);
  // Contours at depths 1.5 and 18.3 m (the rectangle's inner 23.4 x 7.4 m).
  EXPECT_EQ(route.levels, 2);
  EXPECT_EQ(route.regions, 1);  // one chain of nested contours: one Fermat spiral
  // The route's length by depth from the rectangle's edge: passes lie at margin + k w, within
  // 0.3 m (a cell and the corners' rounding); the links between them are the rest.
  double on_pass = 0.0, total = 0.0;
  std::vector<double> by_level(2, 0.0);
  for (std::size_t i = 1; i < route.points.size(); ++i) {
    const Eigen::Vector2d m = 0.5 * (route.points[i] + route.points[i - 1]);
    const double depth = std::min({m.x(), 60 - m.x(), m.y(), 44 - m.y()});
    const double piece = (route.points[i] - route.points[i - 1]).norm();
    total += piece;
    for (int k = 0; k < 2; ++k) {
      if (std::abs(depth - (p.margin + k * route.spacing)) < 0.3) {
        on_pass += piece;
        by_level[k] += piece;
      }
    }
  }
  EXPECT_GT(on_pass / total, 0.75);
  EXPECT_GT(by_level[0], 150.0);  // the outer pass, 57 x 41 m round, less the corners' cuts
  EXPECT_GT(by_level[1], 30.0);   // the inner one, 23.4 x 7.4 m round
  // Every cell within the LiDAR's useful range of the route; nearly all within w / 2 (the rest
  // where the corners are rounded and at the gaps where the spiral steps between contours).
  ExpectCovers(area, route, p.range);
  long cells = 0, within_half = 0;
  for (int y = 0; y < area.ny; y += 2) {
    for (int x = 0; x < area.nx; x += 2) {
      ++cells;
      if (NearestOnRoute(route.points, area.Centre(x, y)) <= 0.5 * route.spacing) ++within_half;
    }
  }
  EXPECT_GT(static_cast<double>(within_half) / cells, 0.95);
  // The spiral's two ends lie side by side: it enters on the outer contour and ends on the next
  // one in, beside where it entered (w and the gap between contours apart).
  const auto depth = [](const Eigen::Vector2d& q) {
    return std::min({q.x(), 60 - q.x(), q.y(), 44 - q.y()});
  };
  const auto entry = std::find_if(route.points.begin(), route.points.end(), [&](const auto& q) {
    return std::abs(depth(q) - p.margin) < 0.3;
  });
  ASSERT_NE(entry, route.points.end());
  EXPECT_NEAR(depth(route.points.back()), p.margin + route.spacing, 0.3);
  EXPECT_LT((route.points.back() - *entry).norm(), route.spacing + 3.0);
}

TEST(FermatSpiral, AroundAnObstacleItIsOneRouteThatNeverEntersIt) {
  const Box block{{24, 16}, {36, 26}};     // 12 x 10 m, far larger than (w / 4)^2: spiralled round
  const Box tree{{10, 10}, {10.5, 10.5}};  // a trunk: driven round, not spiralled round
  const DrivableRaster area = Rectangle(60, 44, {block, tree});
  FermatSpiralParams p;
  const CoverageRoute route = FermatSpiralRoute(area, {5, 5}, p);
  ExpectConnected(route);
  EXPECT_EQ(route.left_out, 0);
  ExpectCovers(area, route, p.range);
  for (const Eigen::Vector2d& q : route.points) {
    // The robot's centre keeps the clearance (less a cell of the raster) from both.
    EXPECT_GT(block.Distance(q), p.clearance - area.cell) << q.transpose();
    EXPECT_GT(tree.Distance(q), p.clearance - area.cell) << q.transpose();
  }
  // The block is walked round at the margin: some of the route runs beside its faces.
  const long beside = std::count_if(route.points.begin(), route.points.end(), [&](const auto& q) {
    return std::abs(block.Distance(q) - p.margin) < 0.3;
  });
  EXPECT_GT(beside, 40);
  // The same area and start give the same route, point for point.
  const CoverageRoute again = FermatSpiralRoute(area, {5, 5}, p);
  EXPECT_EQ(again.points, route.points);
}

TEST(FermatSpiral, AreaTheRobotCannotReachIsLeftOutAndCounted) {
  // A wall across the whole rectangle: the robot starts west of it.
  const DrivableRaster area = Rectangle(40, 20, {{{19, -1}, {21, 21}}});
  FermatSpiralParams p;
  const CoverageRoute route = FermatSpiralRoute(area, {5, 10}, p);
  ExpectConnected(route);
  EXPECT_EQ(route.left_out, 1);
  for (const Eigen::Vector2d& q : route.points) EXPECT_LT(q.x(), 19.0) << q.transpose();
}

TEST(FermatSpiral, RefusesBadParamsAndAnAreaWithoutGround) {
  FermatSpiralParams p;
  p.overlap = 0.95f;
  EXPECT_THROW(FermatSpiralRoute(Rectangle(20, 20), {5, 5}, p), PlannerInputError);
  p = {};
  p.clearance = 2.0f;  // more than the margin
  EXPECT_THROW(FermatSpiralRoute(Rectangle(20, 20), {5, 5}, p), PlannerInputError);
  DrivableRaster none = Rectangle(20, 20);
  std::fill(none.drivable.begin(), none.drivable.end(), 0);
  EXPECT_THROW(FermatSpiralRoute(none, {5, 5}, {}), PlannerInputError);
}

std::vector<Eigen::Vector3f> StraightRoute(float length) {
  std::vector<Eigen::Vector3f> route;
  for (float x = 0.0f; x <= length + 1e-3f; x += 0.5f) route.emplace_back(x, 0.0f, 0.0f);
  return route;
}

TEST(RouteLegs, DrivesTheRouteLegByLegFromWhereTheRobotIs) {
  RouteLegs legs(StraightRoute(25.0f), 10.0);
  EXPECT_EQ(legs.legs(), 3u);  // ends at 10, 20 and 25 m
  std::optional<RouteLegs::Leg> leg = legs.Current({0.0f, 0.0f, 0.0f}, 1.5);
  ASSERT_TRUE(leg);
  EXPECT_FLOAT_EQ(leg->end.x(), 10.0f);
  EXPECT_NEAR(leg->length, 10.0, 1e-4);
  // Half way and 0.4 m off the route: the path starts at the robot, rejoins ahead of it.
  leg = legs.Current({5.2f, 0.4f, 0.0f}, 1.5);
  ASSERT_TRUE(leg);
  ASSERT_GE(leg->path.size(), 2u);
  EXPECT_FLOAT_EQ(leg->path[1].x(), 5.5f);
  // Within reach of the end: on to the next leg, from that end on.
  leg = legs.Current({9.0f, 0.0f, 0.0f}, 1.5);
  ASSERT_TRUE(leg);
  EXPECT_FLOAT_EQ(leg->end.x(), 20.0f);
  EXPECT_GT(leg->path[1].x(), 10.0f);
  EXPECT_EQ(legs.driven(), 1u);
  // Given up: the next leg, even from far behind (the robot's place never moves back).
  legs.Advance();
  leg = legs.Current({0.0f, 0.0f, 0.0f}, 1.5);
  ASSERT_TRUE(leg);
  EXPECT_FLOAT_EQ(leg->end.x(), 25.0f);
  EXPECT_GT(leg->path[1].x(), 20.0f);
  legs.Advance();
  EXPECT_FALSE(legs.Current({0.0f, 0.0f, 0.0f}, 1.5));
  EXPECT_THROW(RouteLegs({{0, 0, 0}}, 10.0), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

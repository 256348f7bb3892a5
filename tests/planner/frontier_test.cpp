#include "autoscan/planner/frontier.h"

#include <gtest/gtest.h>

#include <random>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

TEST(FrontierGrid, FrontierIsTheUnknownRimOfTheGround) {
  FrontierGrid grid(1.0f);
  // A 3 x 3 block of ground cells (0..2, 0..2) and one obstacle cell to its east at (3, 1).
  for (int x = 0; x < 3; ++x) {
    for (int y = 0; y < 3; ++y) grid.MarkGround({x + 0.5f, y + 0.5f, 0.0f});
  }
  grid.MarkObstacle({3.5f, 1.5f, 1.0f});
  EXPECT_TRUE(grid.IsGround({1.2f, 1.7f}));
  EXPECT_FALSE(grid.IsGround({3.5f, 1.5f}));
  EXPECT_TRUE(grid.IsKnown({3.5f, 1.5f}));
  const std::vector<FrontierCell> frontier = grid.Frontier();
  // 3 per side, less the obstacle cell on the east side.
  ASSERT_EQ(frontier.size(), 11u);
  for (const FrontierCell& f : frontier) {
    const Eigen::Vector2f& c = f.centre;
    EXPECT_FALSE(grid.IsKnown(c)) << c.transpose();
    const bool beside =
        grid.IsGround(c + Eigen::Vector2f(1, 0)) || grid.IsGround(c - Eigen::Vector2f(1, 0)) ||
        grid.IsGround(c + Eigen::Vector2f(0, 1)) || grid.IsGround(c - Eigen::Vector2f(0, 1));
    EXPECT_TRUE(beside) << c.transpose();
  }
  // Cells behind an obstacle cell, or only diagonal to ground, are not frontier.
  for (const FrontierCell& f : frontier) {
    const Eigen::Vector2f& c = f.centre;
    EXPECT_FALSE(c.isApprox(Eigen::Vector2f(4.5f, 1.5f)));
    EXPECT_FALSE(c.isApprox(Eigen::Vector2f(-0.5f, -0.5f)));
  }
}

// A 3 x 3 block of ground at height h and, east of it, a crown 3 m up over the cells (3.5, 0.5),
// (3.5, 1.5) and (3.5, 2.5), with a wall's foot under the first; far off, a crown with no ground
// near it.
void MarkCrownedBlock(FrontierGrid& grid, float h, float overhead, bool spread = false) {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
  for (int x = 0; x < 3; ++x) {
    for (int y = 0; y < 3; ++y) {
      points.emplace_back(x + 0.5f, y + 0.5f, h);
      ground.push_back(true);
    }
  }
  for (int y = 0; y < 3; ++y) {
    points.emplace_back(3.5f, y + 0.5f, h + 3.0f);
    ground.push_back(false);
  }
  points.emplace_back(3.5f, 0.5f, h + 0.3f);  // the wall's foot, under its crown
  ground.push_back(false);
  points.emplace_back(20.5f, 20.5f, h + 3.0f);
  ground.push_back(false);
  if (spread) {  // a batch spread far apart: marked point by point inside
    points.emplace_back(5000.5f, -7000.5f, h);
    ground.push_back(true);
  }
  grid.Mark(points, ground, overhead);
}

TEST(FrontierGrid, ACrownOverUnseenGroundLeavesItFrontier) {
  for (const float h : {0.0f, -7.0f, 40.0f}) {
    FrontierGrid grid(1.0f), spread(1.0f);
    MarkCrownedBlock(grid, h, 2.0f);
    MarkCrownedBlock(spread, h, 2.0f, true);
    for (float x = -1.5f; x <= 21.0f; x += 1.0f) {
      for (float y = -1.5f; y <= 21.0f; y += 1.0f) {
        EXPECT_EQ(grid.IsKnown({x, y}), spread.IsKnown({x, y})) << x << " " << y;
      }
    }
    EXPECT_EQ(spread.Frontier().size(), grid.Frontier().size() + 4);
    // Only the crown over (3.5, 1.5) and (3.5, 2.5): those cells stay unknown, frontier beside
    // the block; the wall's foot marks (3.5, 0.5), the lone crown its own cell.
    EXPECT_FALSE(grid.IsKnown({3.5f, 1.5f}));
    EXPECT_FALSE(grid.IsKnown({3.5f, 2.5f}));
    EXPECT_TRUE(grid.IsKnown({3.5f, 0.5f}));
    EXPECT_TRUE(grid.IsKnown({20.5f, 20.5f}));
    EXPECT_EQ(grid.Frontier().size(), 11u);
    // Every return marks its cell without the rule (0), and with one higher than the crown.
    for (const float overhead : {0.0f, 3.5f}) {
      FrontierGrid every(1.0f);
      MarkCrownedBlock(every, h, overhead);
      EXPECT_TRUE(every.IsKnown({3.5f, 1.5f})) << overhead;
      EXPECT_TRUE(every.IsKnown({3.5f, 2.5f})) << overhead;
      EXPECT_EQ(every.Frontier().size(), 9u) << overhead;
    }
  }
}

TEST(FrontierGrid, NegativeCoordinatesAndTheKeepFilter) {
  FrontierGrid grid(0.5f);
  grid.MarkGround({-10.1f, -3.2f, 0.0f});
  EXPECT_EQ(grid.Frontier().size(), 4u);
  const auto west = grid.Frontier([](const Eigen::Vector2f& c) { return c.x() < -10.25f; });
  ASSERT_EQ(west.size(), 1u);
  EXPECT_NEAR(west[0].centre.x(), -10.75f, 1e-5f);
  EXPECT_NEAR(west[0].centre.y(), -3.25f, 1e-5f);
  // It borders the ground cell, at the height seen there.
  EXPECT_TRUE(west[0].ground.isApprox(Eigen::Vector3f(-10.25f, -3.25f, 0.0f)));
  // Filling the four cells leaves the frontier one ring further out.
  for (const FrontierCell& f : grid.Frontier()) grid.MarkGround({f.centre.x(), f.centre.y(), 0.0f});
  EXPECT_EQ(grid.Frontier().size(), 8u);
}

TEST(FrontierGrid, CountWithinCountsByHorizontalDistance) {
  std::vector<FrontierCell> cells;
  for (const Eigen::Vector2f& c : {Eigen::Vector2f(0, 0), Eigen::Vector2f(3, 0),
                                   Eigen::Vector2f(0, 4), Eigen::Vector2f(10, 10)}) {
    FrontierCell f;
    f.centre = c;
    cells.push_back(f);
  }
  EXPECT_EQ(CountWithin(cells, {0, 0}, 4.0f), 3);
  EXPECT_EQ(CountWithin(cells, {0, 0}, 3.5f), 2);
  EXPECT_EQ(CountWithin(cells, {20, 20}, 1.0f), 0);
}

TEST(FrontierGrid, GroundHeightIsTheLowestSeen) {
  FrontierGrid grid(1.0f);
  grid.MarkObstacle({0.5f, 0.5f, 3.0f});
  grid.MarkGround({0.5f, 0.5f, 0.8f});
  grid.MarkGround({0.2f, 0.7f, 0.3f});
  grid.MarkGround({0.7f, 0.2f, 0.6f});
  for (const FrontierCell& f : grid.Frontier()) EXPECT_FLOAT_EQ(f.ground.z(), 0.3f);
}

// Random ground and obstacle points in batches, some compact and one spread far apart (marked
// point by point inside): the same cells, frontier and ground heights as marking them one by one.
TEST(FrontierGrid, BatchesMarkWhatOneByOneMarks) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f), z(-1.0f, 1.0f);
  FrontierGrid batched(0.5f), single(0.5f);
  for (int round = 0; round < 4; ++round) {
    std::vector<Eigen::Vector3f> points;
    std::vector<bool> ground;
    for (int i = 0; i < 3000; ++i) {
      points.emplace_back(u(rng) + round, u(rng), z(rng));
      ground.push_back(rng() % 3 != 0);
    }
    points.emplace_back(NAN, 0.0f, 0.0f);
    ground.push_back(true);
    if (round == 3) {
      points.emplace_back(5000.0f, -7000.0f, 2.0f);  // a batch spread far apart
      ground.push_back(true);
    }
    batched.Mark(points, ground);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (ground[i]) {
        single.MarkGround(points[i]);
      } else {
        single.MarkObstacle(points[i]);
      }
    }
    ASSERT_EQ(batched.known_cells(), single.known_cells()) << round;
    const std::vector<FrontierCell> a = batched.Frontier(), b = single.Frontier();
    ASSERT_EQ(a.size(), b.size()) << round;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].centre, b[k].centre);
      EXPECT_EQ(a[k].ground, b[k].ground);  // the lowest ground of the cell it borders
    }
    for (float x = -7.0f; x <= 10.0f; x += 0.5f) {
      for (float y = -7.0f; y <= 7.0f; y += 0.5f) {
        EXPECT_EQ(batched.IsGround({x, y}), single.IsGround({x, y}));
        EXPECT_EQ(batched.IsKnown({x, y}), single.IsKnown({x, y}));
      }
    }
  }
  EXPECT_GT(single.known_cells(), 500u);
  EXPECT_THROW(batched.Mark(std::vector<Eigen::Vector3f>{{0, 0, 0}}, {}), PlannerInputError);
}

TEST(FrontierGrid, RefusesABadCell) {
  EXPECT_THROW(FrontierGrid(0.0f), PlannerInputError);
  EXPECT_THROW(FrontierGrid(std::nanf("")), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

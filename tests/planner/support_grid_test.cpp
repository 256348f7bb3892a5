// The path graph's support grid against the set of seen cells it stands for, on its grid over
// the ground's bounds and in its hash (ground spread far apart, cells marked outside the grid).

#include "support_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

namespace autoscan::planner {
namespace {

constexpr float kRadius = 1.0f;  // cells of 0.5 m

using CellSet = std::set<std::pair<long, long>>;

std::pair<long, long> CellOf(const Eigen::Vector3f& p, float cell) {
  return {static_cast<long>(std::floor(p.x() / cell)), static_cast<long>(std::floor(p.y() / cell))};
}

// A 12 x 12 m patch of ground points 0.2 m apart around `centre`, with a 2 m square hole.
std::vector<Eigen::Vector3f> PatchWithHole(const Eigen::Vector2f& centre) {
  std::vector<Eigen::Vector3f> points;
  for (int i = -30; i < 30; ++i) {
    for (int j = -30; j < 30; ++j) {
      const Eigen::Vector2f d(0.2f * i + 0.1f, 0.2f * j + 0.1f);
      if (std::abs(d.x() - 2.0f) < 1.0f && std::abs(d.y() - 1.0f) < 1.0f) continue;
      points.emplace_back(centre.x() + d.x(), centre.y() + d.y(), 0.3f);
    }
  }
  return points;
}

std::vector<std::size_t> All(const std::vector<Eigen::Vector3f>& points) {
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

// Seen() against the set of the points' cells at random places over and around `centre`.
void ExpectSeenAsTheSet(const SupportGrid& grid, const CellSet& seen, const Eigen::Vector2f& centre,
                        unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-9.0f, 9.0f);
  int inside = 0;
  for (int k = 0; k < 4000; ++k) {
    const Eigen::Vector3f q(centre.x() + u(rng), centre.y() + u(rng), 5.0f * u(rng));
    const bool expected = seen.count(CellOf(q, grid.cell())) > 0;
    ASSERT_EQ(grid.Seen(q), expected) << q.transpose();
    inside += expected;
  }
  EXPECT_GT(inside, 1000);  // both answers occur
  EXPECT_LT(inside, 3000);
}

TEST(SupportGrid, SeenIsTheSetOfTheGroundsCells) {
  const Eigen::Vector2f centre(-3.3f, 7.1f);  // cells on both sides of x = 0
  const std::vector<Eigen::Vector3f> ground = PatchWithHole(centre);
  const SupportGrid grid(ground, All(ground), kRadius);
  EXPECT_FLOAT_EQ(grid.cell(), 0.5f);
  CellSet seen;
  for (const Eigen::Vector3f& p : ground) seen.insert(CellOf(p, grid.cell()));
  ExpectSeenAsTheSet(grid, seen, centre, 1);
}

// Ground 5 km away spreads the points too far for a grid over their bounds: the cells go to the
// hash, with the same answers; so do cells marked outside the grid, on either side of zero.
TEST(SupportGrid, TheHashAnswersAsTheGrid) {
  const Eigen::Vector2f centre(0.4f, -0.6f);
  std::vector<Eigen::Vector3f> ground = PatchWithHole(centre);
  const std::vector<Eigen::Vector3f> near = ground;
  const std::vector<Eigen::Vector3f> far = PatchWithHole({5000.0f, 5000.0f});
  ground.insert(ground.end(), far.begin(), far.end());
  SupportGrid spread(ground, All(ground), kRadius);
  SupportGrid gridded(near, All(near), kRadius);
  CellSet seen;
  for (const Eigen::Vector3f& p : ground) seen.insert(CellOf(p, spread.cell()));
  ExpectSeenAsTheSet(spread, seen, centre, 2);
  ExpectSeenAsTheSet(spread, seen, {5000.0f, 5000.0f}, 3);
  for (const Eigen::Vector3f& outside :
       {Eigen::Vector3f(-20.3f, -0.2f, 0.0f), Eigen::Vector3f(20.3f, 30.1f, 0.0f),
        Eigen::Vector3f(-0.2f, -40.2f, 0.0f)}) {
    for (SupportGrid* grid : {&spread, &gridded}) {
      EXPECT_FALSE(grid->Seen(outside));
      grid->Mark(outside);
      EXPECT_TRUE(grid->Seen(outside));
      EXPECT_FALSE(grid->Seen(outside + Eigen::Vector3f(0.5f, 0.0f, 0.0f)));
    }
  }
}

// A node is supported when the ground within the radius is seen all round: not within the
// radius of the hole or the patch's edge, and also beyond the radius (a cell's width) of both.
TEST(SupportGrid, AroundNeedsEveryCellWithinTheRadius) {
  const Eigen::Vector2f centre(10.0f, 10.0f);
  const std::vector<Eigen::Vector3f> ground = PatchWithHole(centre);
  const SupportGrid grid(ground, All(ground), kRadius);
  const auto at = [&](float dx, float dy) {
    return grid.Around(Eigen::Vector3f(centre.x() + dx, centre.y() + dy, 0.3f));
  };
  EXPECT_TRUE(at(-3.0f, -3.0f));
  EXPECT_FALSE(at(2.0f, 1.0f));   // in the hole
  EXPECT_FALSE(at(2.0f, 2.6f));   // 0.6 m from it
  EXPECT_TRUE(at(2.0f, 3.6f));    // 1.6 m from it
  EXPECT_FALSE(at(5.3f, -2.0f));  // 0.7 m from the patch's edge
  EXPECT_TRUE(at(4.3f, -4.3f));   // 1.7 m from both edges
  const SupportGrid none({}, {}, kRadius);
  EXPECT_FALSE(none.Seen(Eigen::Vector3f::Zero()));
  EXPECT_FALSE(none.Around(Eigen::Vector3f::Zero()));
}

}  // namespace
}  // namespace autoscan::planner

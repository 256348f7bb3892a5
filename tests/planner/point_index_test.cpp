// The kd-tree's answers against a brute-force search, and after the index has moved.

#include "autoscan/planner/point_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

std::vector<Eigen::Vector3f> RandomCloud(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  std::vector<Eigen::Vector3f> points(n);
  for (Eigen::Vector3f& p : points) p = {u(rng), u(rng), 0.2f * u(rng)};
  return points;
}

std::size_t BruteNearest(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& q) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    if ((points[i] - q).squaredNorm() < (points[best] - q).squaredNorm()) best = i;
  }
  return best;
}

// Checks every kind of query on `index` over `points` at a few random places.
void ExpectAnswersLikeBruteForce(const PointIndex& index,
                                 const std::vector<Eigen::Vector3f>& points) {
  ASSERT_EQ(index.size(), points.size());
  const std::vector<Eigen::Vector3f> queries = RandomCloud(50, 7);
  for (const Eigen::Vector3f& q : queries) {
    float d = -1.0f;
    const long nearest = index.Nearest(q, &d);
    ASSERT_GE(nearest, 0);
    EXPECT_EQ(static_cast<std::size_t>(nearest), BruteNearest(points, q));
    EXPECT_NEAR(d, (points[static_cast<std::size_t>(nearest)] - q).norm(), 1e-5f);

    const std::vector<std::size_t> knn = index.Knn(q, 5);
    ASSERT_EQ(knn.size(), 5u);
    EXPECT_EQ(knn.front(), static_cast<std::size_t>(nearest));
    for (std::size_t k = 1; k < knn.size(); ++k) {
      EXPECT_LE((points[knn[k - 1]] - q).norm(), (points[knn[k]] - q).norm());
    }

    const float radius = 1.0f;
    std::vector<std::size_t> within = index.Radius(q, radius);
    std::vector<std::size_t> expected;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if ((points[i] - q).norm() <= radius) expected.push_back(i);
    }
    std::sort(within.begin(), within.end());
    EXPECT_EQ(within, expected);
  }
}

TEST(PointIndex, AnswersLikeABruteForceSearch) {
  const std::vector<Eigen::Vector3f> points = RandomCloud(2000, 1);
  const PointIndex index(points);
  ExpectAnswersLikeBruteForce(index, points);
}

TEST(PointIndex, StillAnswersAfterItMovesAndItsSourceIsGone) {
  const std::vector<Eigen::Vector3f> points = RandomCloud(2000, 2);
  auto source = std::make_unique<PointIndex>(points);
  const PointIndex moved(std::move(*source));
  source.reset();
  ExpectAnswersLikeBruteForce(moved, points);

  PointIndex assigned(RandomCloud(10, 3));
  {
    PointIndex temporary(points);
    assigned = std::move(temporary);
  }
  ExpectAnswersLikeBruteForce(assigned, points);
}

// AnyNearer is Nearest's distance against the radius, also at a radius of exactly that
// distance; the Knn that reuses its storage gives the same answers as the one that allocates.
TEST(PointIndex, AnyNearerAndKnnIntoScratchAgreeWithTheirPlainQueries) {
  const std::vector<Eigen::Vector3f> points = RandomCloud(2000, 5);
  const PointIndex index(points);
  PointIndex::KnnScratch scratch;
  int nearer = 0;
  std::size_t k = 1;
  for (const Eigen::Vector3f& q : RandomCloud(200, 6)) {
    float d = 0.0f;
    index.Nearest(q, &d);
    for (const float radius : {0.05f, 0.1f, 0.2f, 0.4f}) {
      EXPECT_EQ(index.AnyNearer(q, radius), d < radius) << radius;
      nearer += d < radius;
    }
    EXPECT_FALSE(index.AnyNearer(q, d));
    EXPECT_TRUE(index.AnyNearer(q, std::nextafter(d, 1.0f)));
    k = k % 9 + 1;  // the scratch's size goes up and down between the queries
    EXPECT_EQ(index.Knn(q, k, scratch), index.Knn(q, k));
  }
  EXPECT_GT(nearer, 100);  // of 800: both answers occur
  EXPECT_LT(nearer, 700);
  EXPECT_FALSE(PointIndex({}).AnyNearer({0, 0, 0}, 1.0f));
  EXPECT_FALSE(index.AnyNearer(points[0], 0.0f));
}

// A search bounded from the start by a hint's distance finds Nearest's distance bit for bit,
// whatever the hint: the nearest itself, a neighbour's nearest, a point far off; out of range, no
// hint at all.
TEST(PointIndex, NearestFromAnyHintFindsTheSameDistance) {
  const std::vector<Eigen::Vector3f> points = RandomCloud(3000, 8);
  const PointIndex index(points);
  const std::vector<Eigen::Vector3f> queries = RandomCloud(300, 9);
  long previous = -1;
  int moved_on = 0;
  for (const Eigen::Vector3f& q : queries) {
    float d = 0.0f;
    const long nearest = index.Nearest(q, &d);
    for (const long hint : {nearest, previous, 0L, 1234L, -1L, 5000L}) {
      float from = -1.0f;
      const long found = index.NearestFrom(hint, q, &from);
      EXPECT_EQ(from, d) << hint;
      EXPECT_EQ((points[static_cast<std::size_t>(found)] - q).norm(),
                (points[static_cast<std::size_t>(nearest)] - q).norm());
    }
    moved_on += previous != nearest;
    previous = nearest;
  }
  EXPECT_GT(moved_on, 200);  // the hints are mostly not the answer
  EXPECT_EQ(PointIndex({}).NearestFrom(0, {0, 0, 0}), -1);
}

// Leaves of 1 to 96 points: the same nearest distances and clearance answers, bit for bit.
TEST(PointIndex, TheLeafSizeChangesNoDistance) {
  const std::vector<Eigen::Vector3f> points = RandomCloud(5000, 10);
  const PointIndex standard(points);
  for (const std::size_t leaf : {std::size_t{1}, std::size_t{48}, std::size_t{96}}) {
    const PointIndex index(points, leaf);
    int nearer = 0;
    for (const Eigen::Vector3f& q : RandomCloud(400, 11)) {
      float d = 0.0f, e = 0.0f;
      standard.Nearest(q, &d);
      index.Nearest(q, &e);
      EXPECT_EQ(e, d) << leaf;
      EXPECT_EQ(index.AnyNearer(q, 0.15f), standard.AnyNearer(q, 0.15f)) << leaf;
      nearer += standard.AnyNearer(q, 0.15f);
    }
    EXPECT_GT(nearer, 40);  // both answers occur
    EXPECT_LT(nearer, 360);
  }
}

TEST(PointIndex, AnEmptySetHasNoNearestPoint) {
  const PointIndex index({});
  EXPECT_EQ(index.Nearest({0, 0, 0}), -1);
  EXPECT_TRUE(index.Knn({0, 0, 0}, 3).empty());
  EXPECT_TRUE(index.Radius({0, 0, 0}, 1.0f).empty());
}

TEST(PointIndex, RejectsAPointThatIsNotFinite) {
  std::vector<Eigen::Vector3f> points = RandomCloud(10, 4);
  points[3].y() = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(PointIndex{points}, PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

// Box-counting dimension on shapes whose dimension is known.

#include "autoscan/planner/fractal.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <tuple>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// Dimension at points near the middle of a cloud (away from its borders).
std::vector<float> CentreDimensions(const std::vector<Eigen::Vector3f>& cloud,
                                    const Eigen::Vector3f& middle, const FractalParams& p = {}) {
  const PointIndex index(cloud);
  std::vector<std::size_t> queries;
  for (const std::size_t i : index.Radius(middle, 0.3f)) {
    queries.push_back(i);
    if (queries.size() == 20) break;
  }
  return BoxCountingDimension(index, queries, p);
}

std::vector<Eigen::Vector3f> Plane(float spacing, float size, const Eigen::Matrix3f& R, float noise,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, noise > 0 ? noise : 1.0f);
  std::vector<Eigen::Vector3f> points;
  for (float x = -size; x <= size; x += spacing) {
    for (float y = -size; y <= size; y += spacing) {
      points.push_back(R * Eigen::Vector3f(x, y, noise > 0 ? n(rng) : 0.0f));
    }
  }
  return points;
}

TEST(Fractal, LadderFitsTheNeighbourhood) {
  EXPECT_EQ(FractalLevels({}), 4);  // 0.1, 0.2, 0.4, 0.8 m in a 1.6 m cube
  EXPECT_EQ(FractalLevels({.radius = 2.0f, .finest_box = 0.1f}), 5);
  EXPECT_THROW(FractalLevels({.radius = 0.05f}), PlannerInputError);
  EXPECT_THROW(FractalLevels({.finest_box = 0.0f}), PlannerInputError);
  EXPECT_THROW(FractalLevels({.radius = NAN}), PlannerInputError);
}

TEST(Fractal, DensePlaneIsTwoEvenTiltedOrNoisy) {
  const Eigen::Matrix3f level = Eigen::Matrix3f::Identity();
  const Eigen::Matrix3f tilted =
      Eigen::AngleAxisf(0.5f, Eigen::Vector3f(1, 1, 0).normalized()).toRotationMatrix();
  for (const auto& [name, R, noise] :
       {std::tuple{"level", level, 0.0f}, std::tuple{"tilted", tilted, 0.0f},
        std::tuple{"noisy", level, 0.01f}}) {
    for (const float d : CentreDimensions(Plane(0.03f, 2.0f, R, noise, 1), {0, 0, 0})) {
      EXPECT_NEAR(d, 2.0f, 0.1f) << name;
    }
  }
}

// Several hundred centres over blocks of 64, one to five threads: the same dimensions, bit for
// bit, and each centre's own (a block boundary must not shift results between centres).
TEST(Fractal, ThreadsDoNotChangeTheDimensions) {
  const PointIndex index(Plane(0.05f, 2.0f, Eigen::Matrix3f::Identity(), 0.01f, 3));
  std::vector<Eigen::Vector3f> centres;
  for (int i = 0; i < 300; ++i) centres.emplace_back(-1.5f + 0.01f * i, 0.3f, 0.0f);
  centres.emplace_back(40.0f, 40.0f, 0.0f);  // far from every point: 0
  const std::vector<float> one = BoxCountingDimensionAt(index, centres, {}, 1);
  for (const int threads : {2, 3, 5}) {
    EXPECT_EQ(BoxCountingDimensionAt(index, centres, {}, threads), one) << threads;
  }
  const std::vector<float> single = BoxCountingDimensionAt(index, {centres[130]}, {}, 1);
  EXPECT_EQ(one[130], single[0]);
  EXPECT_NEAR(one[130], 2.0f, 0.1f);
  EXPECT_EQ(one.back(), 0.0f);
}

TEST(Fractal, LineIsOneAndFilledCubeIsThree) {
  std::vector<Eigen::Vector3f> line;
  for (float x = -2; x <= 2; x += 0.01f) line.emplace_back(x, 0.0f, 0.0f);
  for (const float d : CentreDimensions(line, {0, 0, 0})) EXPECT_NEAR(d, 1.0f, 0.1f);
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Eigen::Vector3f> cube;
  for (int i = 0; i < 60000; ++i) cube.emplace_back(u(rng), u(rng), u(rng));
  for (const float d : CentreDimensions(cube, {0, 0, 0})) EXPECT_NEAR(d, 3.0f, 0.15f);
}

TEST(Fractal, SparsePlaneIsClearlyBelowTwo) {
  for (const float d :
       CentreDimensions(Plane(0.3f, 2.0f, Eigen::Matrix3f::Identity(), 0, 1), {0, 0, 0})) {
    EXPECT_LT(d, 1.6f);
  }
}

TEST(Fractal, LonePointIsZero) {
  const PointIndex index({{0, 0, 0}, {5, 5, 5}});
  const std::vector<float> d = BoxCountingDimension(index);
  EXPECT_EQ(d, (std::vector<float>{0.0f, 0.0f}));
  EXPECT_THROW(PointIndex({{0, NAN, 0}}), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

// Box-counting dimension on shapes whose dimension is known.

#include "autoscan/planner/fractal.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <tuple>

#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/point_index.h"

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
  return BoxCountingDimension(cloud, queries, p);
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
  const std::vector<Eigen::Vector3f> plane =
      Plane(0.05f, 2.0f, Eigen::Matrix3f::Identity(), 0.01f, 3);
  std::vector<Eigen::Vector3f> centres;
  for (int i = 0; i < 300; ++i) centres.emplace_back(-1.5f + 0.01f * i, 0.3f, 0.0f);
  centres.emplace_back(40.0f, 40.0f, 0.0f);  // far from every point: 0
  const std::vector<float> one = BoxCountingDimensionAt(plane, centres, {});
  for (const int threads : {1, 2, 3, 5}) {
    core::ThreadPool pool(threads);
    EXPECT_EQ(BoxCountingDimensionAt(plane, centres, {}, &pool), one) << threads;
  }
  const std::vector<float> single = BoxCountingDimensionAt(plane, {centres[130]}, {});
  EXPECT_EQ(one[130], single[0]);
  EXPECT_NEAR(one[130], 2.0f, 0.1f);
  EXPECT_EQ(one.back(), 0.0f);
}

// A bumpy surface with scattered points above it: dimensions between 1 and 3 that change with
// every point a cube gains or loses.
std::vector<Eigen::Vector3f> BumpySurface(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 20000; ++i) {
    const float x = u(rng), y = u(rng);
    points.emplace_back(x, y, 0.3f * std::sin(2.0f * x) * std::cos(3.0f * y));
  }
  for (int i = 0; i < 3000; ++i) points.emplace_back(u(rng), u(rng), 0.5f + 0.3f * u(rng));
  return points;
}

// Each cube sees every point in it: the whole cloud gives what the cloud cut down (by brute
// force) to the points within the cube's circumscribed sphere gives, at centres on and between
// the bucket boundaries.
TEST(Fractal, EachCubeSeesEveryPointInIt) {
  const std::vector<Eigen::Vector3f> cloud = BumpySurface(5);
  const FractalParams p;
  const float half = 0.5f * p.finest_box * std::ldexp(1.0f, FractalLevels(p));
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-2.5f, 2.5f);
  std::vector<Eigen::Vector3f> centres;
  for (int i = 0; i < 40; ++i) centres.emplace_back(u(rng), u(rng), 0.2f * u(rng));
  for (int k = -3; k <= 3; ++k) centres.emplace_back(k * half, -k * half, 0.0f);
  const std::vector<float> whole = BoxCountingDimensionAt(cloud, centres, p);
  int between = 0;
  for (std::size_t c = 0; c < centres.size(); ++c) {
    std::vector<Eigen::Vector3f> near;
    for (const Eigen::Vector3f& q : cloud) {
      if ((q - centres[c]).norm() <= 1.01f * half * std::sqrt(3.0f)) near.push_back(q);
    }
    EXPECT_EQ(BoxCountingDimensionAt(near, {centres[c]}, p)[0], whole[c]) << c;
    between += whole[c] > 1.2f && whole[c] < 2.8f;
  }
  EXPECT_GT(between, 20);  // the dimensions are sensitive to what each cube holds
}

// Points far apart leave most of the bounds empty: only the occupied cells are kept, and the
// dimensions stay bit for bit those of the compact cloud.
TEST(Fractal, AFarPointChangesNoDimension) {
  std::vector<Eigen::Vector3f> cloud = BumpySurface(7);
  std::vector<Eigen::Vector3f> centres(cloud.begin(), cloud.begin() + 200);
  const std::vector<float> compact = BoxCountingDimensionAt(cloud, centres);
  cloud.emplace_back(20000.0f, -15000.0f, 800.0f);
  EXPECT_EQ(BoxCountingDimensionAt(cloud, centres), compact);
  EXPECT_EQ(BoxCountingDimensionAt(cloud, {cloud.back()})[0], 0.0f);  // alone in its cube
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
  const std::vector<float> d = BoxCountingDimension({{0, 0, 0}, {5, 5, 5}});
  EXPECT_EQ(d, (std::vector<float>{0.0f, 0.0f}));
  EXPECT_TRUE(BoxCountingDimension({}).empty());
  EXPECT_THROW(BoxCountingDimension({{0, NAN, 0}}), PlannerInputError);
  EXPECT_THROW(BoxCountingDimension({{0, 0, 0}}, std::vector<std::size_t>{1}), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

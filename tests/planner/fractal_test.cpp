// Box-counting dimension on shapes whose dimension is known.

#include "autoscan/planner/fractal.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numeric>
#include <random>
#include <set>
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

// The dimension as the fewest boxes over the 8 shifted grids, counted by brute force: the cube's
// points (inside its circumscribed sphere, on its half-finest-box cells), per level and shift a
// set of boxes, and the slope of log C against log 1 / eps.
float BruteForceDimension(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& centre,
                          const FractalParams& p) {
  const int levels = FractalLevels(p);
  const float half = 0.5f * p.finest_box * std::ldexp(1.0f, levels);
  const float sphere2 = half * std::sqrt(3.0f) * (half * std::sqrt(3.0f));
  const float cell = 0.5f * p.finest_box;
  const long side = 1L << (levels + 1);
  std::vector<Eigen::Vector3i> cells;
  for (const Eigen::Vector3f& q : points) {
    const Eigen::Vector3f d = centre - q;
    if (!(d.x() * d.x() + d.y() * d.y() + d.z() * d.z() < sphere2)) continue;
    const Eigen::Vector3f local = (q - (centre.array() - half).matrix()) / cell;
    if ((local.array() < 0.0f).any()) continue;
    const Eigen::Vector3i c = local.cast<int>();
    if ((c.array() < side).all()) cells.push_back(c);
  }
  if (cells.size() < 2) return 0.0f;
  std::vector<double> x, y;
  for (int k = 0; k < levels; ++k) {
    std::size_t fewest = cells.size();
    for (int shift = 0; shift < 8; ++shift) {
      std::set<std::tuple<int, int, int>> boxes;
      for (const Eigen::Vector3i& c : cells) {
        const auto box = [&](int a) { return ((c[a] >> k) + ((shift >> a) & 1)) >> 1; };
        boxes.insert({box(0), box(1), box(2)});
      }
      fewest = std::min(fewest, boxes.size());
    }
    x.push_back(-std::log(p.finest_box * std::ldexp(1.0, k)));
    y.push_back(std::log(static_cast<double>(fewest)));
  }
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / levels;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / levels;
  double cov = 0.0, var = 0.0;
  for (int k = 0; k < levels; ++k) {
    cov += (x[k] - mx) * (y[k] - my);
    var += (x[k] - mx) * (x[k] - mx);
  }
  return static_cast<float>(cov / var);
}

// The counts as the brute force's, on a bumpy surface and on sparse scattered points, at the
// default four levels and at five (whose grid of boxes is cleared box by box for a sparse cube).
TEST(Fractal, CountsTheFewestBoxesOverTheShiftedGrids) {
  std::vector<Eigen::Vector3f> sparse;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f);
  for (int i = 0; i < 400; ++i) sparse.emplace_back(u(rng), u(rng), 0.3f * u(rng));
  for (const FractalParams p : {FractalParams{}, FractalParams{.radius = 3.2f}}) {
    for (const std::vector<Eigen::Vector3f>& cloud : {BumpySurface(9), sparse}) {
      std::vector<Eigen::Vector3f> centres(cloud.begin(), cloud.begin() + 60);
      const std::vector<float> d = BoxCountingDimensionAt(cloud, centres, p);
      int between = 0;
      for (std::size_t c = 0; c < centres.size(); ++c) {
        EXPECT_NEAR(d[c], BruteForceDimension(cloud, centres[c], p), 1e-5f) << p.radius << " " << c;
        between += d[c] > 0.5f && d[c] < 2.8f;
      }
      EXPECT_GT(between, 20) << p.radius;  // the counts matter at most centres
    }
  }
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

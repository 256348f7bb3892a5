// Steps the robot cannot climb, found in synthetic ground clouds: roots, kerbs, a drop's rim; and
// none on slopes, noisy ground or steps it can climb.

#include "autoscan/planner/steps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "autoscan/core/thread_pool.h"
#include "moments.h"

namespace autoscan::planner {
namespace {

constexpr float kHusky = 0.08f;  // max_step [m]
constexpr float kRadius = 0.4f;

struct Cloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
};

// Ground every 0.1 m (the planner's map voxel) over [-3, 3]^2 at height(x, y), 5 mm of noise
// unless told.
template <class Height>
Cloud Ground(Height height, float sigma = 0.005f) {
  Cloud c;
  std::mt19937_64 rng(3);
  std::normal_distribution<float> noise(0.0f, sigma);
  for (float x = -3.0f; x <= 3.0f; x += 0.1f) {
    for (float y = -3.0f; y <= 3.0f; y += 0.1f) {
      c.points.emplace_back(x, y, height(x, y) + noise(rng));
      c.ground.push_back(true);
    }
  }
  return c;
}

int Count(const std::vector<bool>& flags) {
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

TEST(Steps, NoneOnSlopesAndNoisyGround) {
  const Cloud slope = Ground([](float x, float y) { return 0.36f * x + 0.1f * y; });  // 20 deg
  EXPECT_EQ(Count(FindSteps(slope.points, slope.ground, kRadius, kHusky)), 0);
  const Cloud hill =
      Ground([](float x, float y) { return 2.0f * std::cos(0.2f * x) * std::cos(0.25f * y); });
  EXPECT_EQ(Count(FindSteps(hill.points, hill.ground, kRadius, kHusky)), 0);
}

// A kerb a centimetre above max_step, on flat ground and on a slope (where the plane takes up
// the slope and the kerb stands out of it), is a step along its edge: the cells' extents, which
// rule most cells out before their residuals are worked out, must not rule these out. None is
// found away from the edge.
TEST(Steps, AKerbJustAboveMaxStepIsAStepOnTheFlatAndOnASlope) {
  for (const float slope : {0.0f, 0.36f}) {
    const Cloud c = Ground([&](float x, float y) {
      return slope * x + 0.1f * y + (x > 0.0f ? kHusky + 0.01f : 0.0f);
    });
    const std::vector<bool> step = FindSteps(c.points, c.ground, kRadius, kHusky);
    int at_edge = 0, edge = 0, away = 0;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const float x = c.points[i].x();
      if (std::abs(c.points[i].y()) > 2.5f) continue;
      if (std::abs(x - 0.05f) < 0.1f) {
        at_edge += step[i];
        ++edge;
      }
      if (std::abs(x) > 0.6f && std::abs(x) < 2.5f) away += step[i];
    }
    EXPECT_EQ(away, 0) << slope;
    EXPECT_GT(at_edge, edge / 2) << slope;
  }
}

TEST(Steps, ARootIsAStepAndTheGroundBesideItIsNot) {
  // A root 13 cm high and 20 cm wide along y = 0 (the forest: roots up to 13 cm).
  const Cloud c = Ground([](float, float y) { return std::abs(y) < 0.1f ? 0.13f : 0.0f; });
  const std::vector<bool> step = FindSteps(c.points, c.ground, kRadius, kHusky);
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const float y = std::abs(c.points[i].y()), x = std::abs(c.points[i].x());
    if (x > 2.5f) continue;  // the cloud's rim
    if (y < 0.05f) {
      EXPECT_TRUE(step[i]) << c.points[i].transpose();
    }
    if (y > 0.5f) {
      EXPECT_FALSE(step[i]) << c.points[i].transpose();
    }
  }
}

TEST(Steps, AKerbAboveMaxStepIsAStepOneBelowIsNot) {
  for (const float height : {0.15f, 0.05f}) {
    const Cloud c = Ground([&](float x, float) { return x > 0.0f ? height : 0.0f; });
    const std::vector<bool> step = FindSteps(c.points, c.ground, kRadius, kHusky);
    int at_edge = 0, away = 0;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const float x = c.points[i].x();
      if (std::abs(c.points[i].y()) > 2.5f) continue;
      if (std::abs(x - 0.05f) < 0.1f) at_edge += step[i];
      if (std::abs(x) > 0.6f) away += step[i];
    }
    EXPECT_EQ(away, 0) << height;
    if (height > kHusky) {
      EXPECT_GT(at_edge, 60) << height;  // both sides of the edge, along its 5 m
    } else {
      EXPECT_EQ(at_edge, 0) << height;
    }
  }
}

TEST(Steps, ObstaclesAreNotGroundToTest) {
  Cloud c = Ground([](float x, float) { return x < 0.0f ? 0.0f : 0.3f; });
  for (std::size_t i = 0; i < c.points.size(); ++i) c.ground[i] = c.points[i].x() < 0.0f;
  EXPECT_EQ(Count(FindSteps(c.points, c.ground, kRadius, kHusky)), 0);
}

// A 2 m drop at x = 0 whose face and foot were not seen: its lower ground begins 1 m out (seen
// from the side or from below; from above it begins farther out, and the path graph's support
// rule keeps the robot off the unseen rim instead).
TEST(Drops, TheRimOfADropIsFoundAndSlopesAreNot) {
  Cloud c = Ground([](float x, float) { return x < 0.0f ? 0.0f : -2.0f; });
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    if (c.points[i].x() > 0.0f && c.points[i].x() < 1.0f) c.ground[i] = false;
  }
  // More lower ground out to 6 m.
  for (float x = 3.05f; x <= 6.0f; x += 0.1f) {
    for (float y = -3.0f; y <= 3.0f; y += 0.1f) {
      c.points.emplace_back(x, y, -2.0f);
      c.ground.push_back(true);
    }
  }
  const std::vector<bool> drop = FindDrops(c.points, c.ground, 0.5f, 6.0f, kHusky, 30.0f);
  int rim = 0, lower = 0, far = 0;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    const float x = c.points[i].x();
    if (x > -0.5f && x < 0.0f) rim += drop[i];
    if (x > 1.0f) lower += drop[i];
    if (x < -3.0f + 0.05f) far += drop[i];
  }
  EXPECT_GT(rim, 200);  // the last half metre before the rim, along 6 m
  EXPECT_EQ(lower, 0);
  const Cloud slope = Ground([](float x, float y) { return 0.45f * x - 0.2f * y; });  // 24 deg
  EXPECT_EQ(Count(FindDrops(slope.points, slope.ground, 0.5f, 6.0f, kHusky, 30.0f)), 0);
}

TEST(Steps, TheSameFlagsOnAnyThreadCount) {
  const Cloud c = Ground([](float x, float y) { return std::abs(x - y) < 0.15f ? 0.12f : 0.0f; });
  core::ThreadPool two(2);
  EXPECT_EQ(FindSteps(c.points, c.ground, kRadius, kHusky),
            FindSteps(c.points, c.ground, kRadius, kHusky, &two));
}

// The step test sums each cell's moments about the cell's first point and moves them to the
// neighbourhood's centre: the same moments as summed about the centre, to rounding.
TEST(Steps, MovedMomentsAreTheMomentsAboutTheNewPoint) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.4f, 0.4f);
  const Eigen::Vector3d centre(10.1, -3.3, 1.7);
  detail::Moments direct, moved;
  direct.ref = moved.ref = centre;
  for (int cell = 0; cell < 5; ++cell) {
    const Eigen::Vector3f at(10.0f + 0.2f * cell, -3.4f + 0.1f * cell, 1.5f + 0.05f * cell);
    detail::Moments own;
    own.ref = (at + Eigen::Vector3f(0.01f, 0.02f, 0.03f)).cast<double>();
    for (int k = 0; k < 20 + cell; ++k) {
      const Eigen::Vector3f q = at + Eigen::Vector3f(u(rng), u(rng), 0.1f * u(rng));
      own.Add(q);
      direct.Add(q);
    }
    moved.AddMoved(own);
  }
  EXPECT_EQ(moved.n, direct.n);
  const double sums[][2] = {{moved.x, direct.x},   {moved.y, direct.y},   {moved.z, direct.z},
                            {moved.xx, direct.xx}, {moved.yy, direct.yy}, {moved.xy, direct.xy},
                            {moved.xz, direct.xz}, {moved.yz, direct.yz}};
  for (const auto& [m, d] : sums) EXPECT_NEAR(m, d, 1e-9 * (1.0 + std::abs(d)));
  EXPECT_GT(std::abs(direct.xz), 0.01);  // the cross terms are not trivially zero
}

// The step test by its definition, point by point: per cell of radius / 2, the least-squares
// plane of the ground in the 13 cells whose centres lie within the radius (6 points at least),
// and the cell's points whose residual is a quarter of the spread or more when the residuals
// spread wider than max_step.
std::vector<bool> StepsByDefinition(const Cloud& c, float radius, float max_step) {
  const float cell = 0.5f * radius;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    if (!c.ground[i]) continue;
    cells[{static_cast<long>(std::floor(c.points[i].x() / cell)),
           static_cast<long>(std::floor(c.points[i].y() / cell))}]
        .push_back(i);
  }
  std::vector<bool> step(c.points.size(), false);
  for (const auto& [at, own] : cells) {
    std::vector<Eigen::Vector3d> around;
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        if (dx * dx + dy * dy > 4) continue;
        const auto it = cells.find({at.first + dx, at.second + dy});
        if (it == cells.end()) continue;
        for (const std::size_t i : it->second) around.push_back(c.points[i].cast<double>());
      }
    }
    if (around.size() < 6) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& q : around) mean += q / static_cast<double>(around.size());
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (const Eigen::Vector3d& q : around) {
      const Eigen::Vector3d d = q - mean;
      A += d.head<2>() * d.head<2>().transpose();
      b += d.head<2>() * d.z();
    }
    const Eigen::Vector2d slope = A.ldlt().solve(b);
    const auto residual = [&](const Eigen::Vector3d& q) {
      return (q - mean).z() - slope.dot((q - mean).head<2>());
    };
    double lo = 0.0, hi = 0.0;
    for (const Eigen::Vector3d& q : around) {
      lo = std::min(lo, residual(q));
      hi = std::max(hi, residual(q));
    }
    if (hi - lo <= max_step) continue;
    for (const std::size_t i : own) {
      step[i] = std::abs(residual(c.points[i].cast<double>())) >= 0.25 * (hi - lo);
    }
  }
  return step;
}

// Rough ground with bumps from a few centimetres to twice max_step, on a slope: the cells that
// the extents rule out, with or without the fit, are those the definition rules out, and the
// same points are steps.
TEST(Steps, TheTestFindsWhatItsDefinitionFinds) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f), h(0.02f, 0.16f);
  std::vector<Eigen::Vector3f> bumps;
  for (int k = 0; k < 40; ++k) bumps.emplace_back(u(rng), u(rng), h(rng));
  const Cloud rough = Ground([&](float x, float y) {
    float z = 0.2f * x - 0.1f * y;
    for (const Eigen::Vector3f& b : bumps) {
      if (std::hypot(x - b.x(), y - b.y()) < 0.25f) z += b.z();
    }
    return z;
  });
  // Without noise the extents bound a ridge one point wide and 5 mm above max_step to within a
  // few millimetres (the plane beside it is all but level): a bound that spared less than it
  // should would pass its cells.
  const Cloud ridge = Ground(
      [](float x, float) { return std::abs(x - 0.1f) < 0.05f ? kHusky + 0.005f : 0.0f; }, 0.0f);
  for (const Cloud* c : {&rough, &ridge}) {
    const std::vector<bool> found = FindSteps(c->points, c->ground, kRadius, kHusky);
    const std::vector<bool> defined = StepsByDefinition(*c, kRadius, kHusky);
    int differ = 0;
    for (std::size_t i = 0; i < found.size(); ++i) differ += found[i] != defined[i];
    EXPECT_EQ(differ, 0);
    EXPECT_GT(Count(defined), 50);                                  // steps there are
    EXPECT_LT(Count(defined), static_cast<int>(found.size()) / 4);  // the rest is not
  }
}

}  // namespace
}  // namespace autoscan::planner

// Steps the robot cannot climb, found in synthetic ground clouds: roots, kerbs, a drop's rim; and
// none on slopes, noisy ground or steps it can climb.

#include "autoscan/planner/steps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "autoscan/core/thread_pool.h"

namespace autoscan::planner {
namespace {

constexpr float kHusky = 0.08f;  // max_step [m]
constexpr float kRadius = 0.4f;

struct Cloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
};

// Ground every 0.1 m (the planner's map voxel) over [-3, 3]^2 at height(x, y), 5 mm of noise.
template <class Height>
Cloud Ground(Height height) {
  Cloud c;
  std::mt19937_64 rng(3);
  std::normal_distribution<float> noise(0.0f, 0.005f);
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

}  // namespace
}  // namespace autoscan::planner

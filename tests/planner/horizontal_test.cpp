// The planner's horizontal radius test without a square root against the distance it stands for.

#include "horizontal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace autoscan::planner {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Pairs spread at every scale, and pairs a few floats either side of the radius along an axis or
// a diagonal: HorizontalWithin's answer is Horizontal(a, b) <= radius for each.
void ExpectAsTheDistance(float radius, unsigned seed) {
  const HorizontalWithin within(radius);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const float scale = std::isfinite(radius) && radius > 0.0f ? radius : 1.0f;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3f a(scale * unit(rng), scale * unit(rng), unit(rng));
    const Eigen::Vector3f b(scale * unit(rng), scale * unit(rng), unit(rng));
    ASSERT_EQ(within(a, b), Horizontal(a, b) <= radius) << radius << " " << k;
  }
  if (!std::isfinite(radius)) return;
  const Eigen::Vector3f origin(0.3f, -0.7f, 2.0f);
  for (const Eigen::Vector2f& direction :
       {Eigen::Vector2f(1.0f, 0.0f), Eigen::Vector2f(0.6f, 0.8f)}) {
    float d = std::abs(radius);
    for (int k = 0; k < 8; ++k) d = std::nextafter(d, 0.0f);
    for (int k = 0; k < 16; ++k, d = std::nextafter(d, kInf)) {
      const Eigen::Vector3f b =
          origin + Eigen::Vector3f(d * direction.x(), d * direction.y(), 1.0f);
      ASSERT_EQ(within(origin, b), Horizontal(origin, b) <= radius) << radius << " " << d;
    }
  }
}

TEST(HorizontalWithin, AnswersAsTheDistanceAgainstTheRadius) {
  unsigned seed = 1;
  for (const float radius : {0.0f, 1e-30f, 0.1f, 0.7f, 1.0f, 12.0f, 18.0f, 1e19f, 1e20f, kInf,
                             -1.0f, std::numeric_limits<float>::quiet_NaN()}) {
    ExpectAsTheDistance(radius, seed++);
  }
}

// The threshold is the last squared distance whose root is within the radius.
TEST(HorizontalWithin, TheThresholdIsTheLastSquareWithin) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> log_radius(-10.0f, 10.0f);
  for (int k = 0; k < 2000; ++k) {
    const float radius = std::exp(log_radius(rng));
    const float most = HorizontalWithin(radius).most();
    ASSERT_LE(std::sqrt(most), radius) << radius;
    ASSERT_GT(std::sqrt(std::nextafter(most, kInf)), radius) << radius;
  }
  EXPECT_EQ(HorizontalWithin(kInf).most(), kInf);
  EXPECT_LT(HorizontalWithin(-1.0f).most(), 0.0f);
  EXPECT_LT(HorizontalWithin(std::numeric_limits<float>::quiet_NaN()).most(), 0.0f);
}

}  // namespace
}  // namespace autoscan::planner

// The display cloud: budget, voxel thinning, order and determinism.

#include "autoscan/render/display_cloud.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "autoscan/render/colormap.h"
#include "autoscan/render/render_errors.h"

namespace autoscan::render {
namespace {

std::vector<Eigen::Vector3f> RandomPoints(int n, unsigned seed, float extent) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < n; ++i) points.emplace_back(u(rng), u(rng), 0.1f * u(rng));
  return points;
}

TEST(DisplayCloud, KeepsTheFirstPointOfEachVoxel) {
  DisplayCloud cloud({.budget = 100, .voxel = 1.0f});
  cloud.Add({0.2f, 0.2f, 0.2f}, {1, 0, 0});
  cloud.Add({0.8f, 0.9f, 0.1f}, {0, 1, 0});   // same voxel: dropped
  cloud.Add({1.2f, 0.2f, 0.2f}, {0, 0, 1});   // next voxel
  cloud.Add({-0.2f, 0.2f, 0.2f}, {0, 0, 1});  // across the origin: its own voxel
  cloud.Add({NAN, 0.0f, 0.0f}, {0, 0, 1});    // ignored
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.item().colors[0], Eigen::Vector3f(1, 0, 0));
  EXPECT_EQ(cloud.item().positions[1], Eigen::Vector3f(1.2f, 0.2f, 0.2f));
}

TEST(DisplayCloud, StaysWithinItsBudgetByCoarsening) {
  DisplayCloud cloud({.budget = 5000, .voxel = 0.05f});
  const auto points = RandomPoints(200000, 1, 50.0f);
  for (const auto& p : points) cloud.Add(p, {1, 1, 1});
  EXPECT_LE(cloud.size(), 5000u);
  EXPECT_GT(cloud.size(), 5000u / 8);  // thinned, not emptied
  EXPECT_GT(cloud.voxel(), 0.05f);
  // One point per voxel at the final edge.
  std::set<std::tuple<int, int, int>> cells;
  for (const auto& p : cloud.item().positions) {
    const Eigen::Vector3f c = (p / cloud.voxel()).array().floor();
    EXPECT_TRUE(cells.insert({int(c.x()), int(c.y()), int(c.z())}).second);
  }
  // Spread over the whole area, not only the first points added.
  float max_x = -1e9f, min_x = 1e9f;
  for (const auto& p : cloud.item().positions) {
    max_x = std::max(max_x, p.x());
    min_x = std::min(min_x, p.x());
  }
  EXPECT_GT(max_x - min_x, 90.0f);
  cloud.Clear();
  EXPECT_EQ(cloud.size(), 0u);
  EXPECT_FLOAT_EQ(cloud.voxel(), 0.05f);
}

TEST(DisplayCloud, SamePointsInTheSameOrderGiveTheSameCloud) {
  const auto points = RandomPoints(50000, 7, 20.0f);
  DisplayCloud a({.budget = 3000}), b({.budget = 3000});
  for (const auto& p : points) a.Add(p, {1, 0, 0});
  for (const auto& p : points) b.Add(p, {1, 0, 0});
  EXPECT_EQ(a.item().positions, b.item().positions);
}

TEST(DisplayCloud, ATinyBudgetNeverHangs) {
  DisplayCloud cloud({.budget = 1, .voxel = 0.05f});
  cloud.Add({-1, -1, -1}, {1, 1, 1});
  cloud.Add({1, 1, 1}, {1, 1, 1});  // never shares a voxel with the first: dropped
  EXPECT_EQ(cloud.size(), 1u);
}

TEST(DisplayCloud, RejectsBadParams) {
  EXPECT_THROW(DisplayCloud({.budget = 0}), RenderInputError);
  EXPECT_THROW(DisplayCloud({.voxel = 0.0f}), RenderInputError);
  EXPECT_THROW(DisplayCloud({.voxel = NAN}), RenderInputError);
}

TEST(Colormap, EndsAreBlueAndRedAndValuesAreClamped) {
  EXPECT_EQ(Colormap(0.0f).z(), 1.0f);
  EXPECT_EQ(Colormap(0.0f).x(), 0.0f);
  EXPECT_EQ(Colormap(1.0f).x(), 1.0f);
  EXPECT_EQ(Colormap(1.0f).z(), 0.0f);
  EXPECT_EQ(Colormap(7.0f), Colormap(1.0f));
  const PointItem item = ColorByValue({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0.0f, 1.0f, NAN}, 0, 1);
  EXPECT_EQ(item.colors[0], Colormap(0.0f));
  EXPECT_EQ(item.colors[1], Colormap(1.0f));
  EXPECT_EQ(item.colors[2], Eigen::Vector3f(0.5f, 0.5f, 0.5f));
  EXPECT_THROW(ColorByValue({{0, 0, 0}}, {}, 0, 1), RenderInputError);
}

}  // namespace
}  // namespace autoscan::render

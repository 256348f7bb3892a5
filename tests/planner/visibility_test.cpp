// GHPR visibility against exact visibility on a scene of ground behind a wall.

#include "autoscan/planner/visibility.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// Ground every 0.25 m over 40 x 40 m, a wall at x = 5 (|y| <= 3, 0..2.5 m) sampled every 0.1 m,
// and a viewpoint 1.8 m above the origin, as a LiDAR on a mast sees it.
struct WallScene {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> truth;
  Eigen::Vector3f viewpoint{0.0f, 0.0f, 1.8f};
  static bool Blocked(const Eigen::Vector3f& v, const Eigen::Vector3f& p) {
    if (p.x() <= 5.0f + 1e-4f) return false;  // in front of (or on) the wall
    const float s = (5.0f - v.x()) / (p.x() - v.x());
    const Eigen::Vector3f hit = v + s * (p - v);
    return std::abs(hit.y()) <= 3.0f && hit.z() >= 0.0f && hit.z() <= 2.5f;
  }
  WallScene() {
    for (float x = -20; x <= 20; x += 0.25f)
      for (float y = -20; y <= 20; y += 0.25f) points.emplace_back(x, y, 0.0f);
    for (float y = -3; y <= 3; y += 0.1f)
      for (float z = 0.05f; z <= 2.5f; z += 0.1f) points.emplace_back(5.0f, y, z);
    for (const auto& p : points) truth.push_back(!Blocked(viewpoint, p));
  }
};

std::pair<double, double> PrecisionRecall(const std::vector<bool>& got,
                                          const std::vector<bool>& truth) {
  int tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    tp += got[i] && truth[i];
    fp += got[i] && !truth[i];
    fn += !got[i] && truth[i];
  }
  return {tp + fp > 0 ? double(tp) / (tp + fp) : 0.0, double(tp) / (tp + fn)};
}

// Precision of "visible" counts only the points near the wall's shadow, where it is decided: far
// ground points the wall does not shade are visible in truth, and would swamp the figure.
TEST(Visibility, DefaultReachesPrecisionAndRecallOfPointEightFive) {
  const WallScene scene;
  std::vector<bool> relevant;
  for (const auto& p : scene.points) relevant.push_back(p.x() >= 3.0f && std::abs(p.y()) <= 12.0f);
  auto measure = [&](const VisibilityParams& params) {
    const Visibility v = VisibleFrom(scene.points, scene.viewpoint, params);
    EXPECT_FALSE(v.degenerate);
    std::vector<bool> got, truth;
    for (std::size_t i = 0; i < scene.points.size(); ++i) {
      if (!relevant[i]) continue;
      got.push_back(v.visible[i]);
      truth.push_back(scene.truth[i]);
    }
    return PrecisionRecall(got, truth);
  };
  for (const double alpha : {10.0, 100.0, 300.0, 1e3, 1e4}) {
    for (const float voxel : {0.0f, 0.2f, 0.3f}) {
      const auto [p, r] = measure({.alpha = alpha, .voxel = voxel});
      std::printf("alpha %8.0f voxel %.1f: precision %.3f recall %.3f\n", alpha, voxel, p, r);
    }
  }
  const auto [precision, recall] = measure({});
  EXPECT_GE(precision, 0.85);
  EXPECT_GE(recall, 0.85);
}

TEST(Visibility, EdgeCasesGiveAStatusNotACrash) {
  EXPECT_TRUE(VisibleFrom({}, {0, 0, 0}).visible.empty());
  const Visibility few = VisibleFrom({{1, 0, 0}, {0, 1, 0}}, {0, 0, 0});
  EXPECT_TRUE(few.degenerate);
  EXPECT_EQ(few.visible, (std::vector<bool>{true, true}));
  // A NaN point is never visible; the viewpoint may sit on a point.
  const Visibility v =
      VisibleFrom({{1, 0, 0}, {NAN, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}, {1, 1, 1}}, {0, 0, 0},
                  {.voxel = 0.0f});
  EXPECT_FALSE(v.visible[1]);
  EXPECT_THROW(VisibleFrom({{1, 0, 0}}, {NAN, 0, 0}), PlannerInputError);
  EXPECT_THROW(VisibleFrom({{1, 0, 0}}, {0, 0, 0}, {.alpha = 0.5}), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

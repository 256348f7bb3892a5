// Every visibility method against exact visibility: ground behind a wall, and ground behind a
// ridge of the terrain; and the edge cases.

#include "autoscan/planner/visibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// Points, whether each is ground, and whether the viewpoint sees it.
struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground, truth;
  Eigen::Vector3f viewpoint{0.0f, 0.0f, 1.8f};
  void Add(const Eigen::Vector3f& p, bool on_ground, bool seen) {
    points.push_back(p);
    ground.push_back(on_ground);
    truth.push_back(seen);
  }
};

// Ground every 0.25 m over 40 x 40 m, a wall at x = 5 (|y| <= 3, 0..2.5 m) sampled every 0.1 m,
// and a viewpoint 1.8 m above the origin, as a LiDAR on a mast sees it.
Scene WallScene() {
  Scene s;
  const auto blocked = [&](const Eigen::Vector3f& p) {
    if (p.x() <= 5.0f + 1e-4f) return false;  // in front of (or on) the wall
    const float t = (5.0f - s.viewpoint.x()) / (p.x() - s.viewpoint.x());
    const Eigen::Vector3f hit = s.viewpoint + t * (p - s.viewpoint);
    return std::abs(hit.y()) <= 3.0f && hit.z() >= 0.0f && hit.z() <= 2.5f;
  };
  for (float x = -20; x <= 20; x += 0.25f) {
    for (float y = -20; y <= 20; y += 0.25f) s.Add({x, y, 0.0f}, true, !blocked({x, y, 0.0f}));
  }
  for (float y = -3; y <= 3; y += 0.1f) {
    for (float z = 0.05f; z <= 2.5f; z += 0.1f) s.Add({5.0f, y, z}, false, true);
  }
  return s;
}

// Ground every 0.25 m over a ridge across x = 8 (1.5 m high, a Gaussian 2 m wide) seen from
// 1 m above the origin: the far side's foot is hidden. Truth by marching the segment over the
// exact terrain (a point is seen when the segment stays above it to within 1 cm short of it).
Scene RidgeScene() {
  Scene s;
  s.viewpoint = {0.0f, 0.0f, 1.0f};
  const auto height = [](float x) { return 1.5f * std::exp(-(x - 8.0f) * (x - 8.0f) / 8.0f); };
  for (float x = -16; x <= 24; x += 0.25f) {
    for (float y = -12; y <= 12; y += 0.25f) {
      const Eigen::Vector3f p(x, y, height(x));
      bool seen = true;
      const float length = (p - s.viewpoint).norm();
      for (float t = 0.0f; t < length - 0.3f && seen; t += 0.02f) {
        const Eigen::Vector3f q = s.viewpoint + t / length * (p - s.viewpoint);
        seen = q.z() >= height(q.x()) - 0.01f;
      }
      s.Add(p, true, seen);
    }
  }
  return s;
}

struct Score {
  double precision = 0, recall = 0;
};

// Precision and recall of "visible" over the points `relevant` keeps.
Score Measure(const Scene& s, const VisibilityParams& params,
              const std::function<bool(const Eigen::Vector3f&)>& relevant) {
  const Visibility v = VisibleFrom(s.points, s.viewpoint, params, s.ground);
  EXPECT_FALSE(v.degenerate);
  int tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!relevant(s.points[i])) continue;
    tp += v.visible[i] && s.truth[i];
    fp += v.visible[i] && !s.truth[i];
    fn += !v.visible[i] && s.truth[i];
  }
  return {tp + fp > 0 ? double(tp) / (tp + fp) : 0.0, double(tp) / (tp + fn)};
}

VisibilityParams With(VisibilityMethod method) {
  VisibilityParams p;
  p.method = method;
  return p;
}

// Precision counts only the points near the wall's shadow, where it is decided: far ground
// points the wall does not shade are visible in truth, and would swamp the figure.
bool NearTheWall(const Eigen::Vector3f& p) { return p.x() >= 3.0f && std::abs(p.y()) <= 12.0f; }
bool AroundTheCrest(const Eigen::Vector3f& p) { return p.x() >= 6.0f; }

TEST(Visibility, GhprKeepsItsMeasuredKernels) {
  const Scene scene = WallScene();
  for (const double alpha : {10.0, 100.0, 300.0, 1e3, 1e4}) {
    for (const float voxel : {0.0f, 0.2f, 0.3f}) {
      const Score s = Measure(
          scene, {.method = VisibilityMethod::kGhpr, .alpha = alpha, .voxel = voxel}, NearTheWall);
      std::printf("ghpr alpha %8.0f voxel %.1f: precision %.3f recall %.3f\n", alpha, voxel,
                  s.precision, s.recall);
    }
  }
  const Score paper = Measure(scene, With(VisibilityMethod::kGhpr), NearTheWall);
  EXPECT_GE(paper.precision, 0.85);
  EXPECT_GE(paper.recall, 0.85);
}

TEST(Visibility, TheDepthBufferSeesTheWallsShadow) {
  const Score s = Measure(WallScene(), {}, NearTheWall);
  std::printf("depth: precision %.3f recall %.3f\n", s.precision, s.recall);
  EXPECT_GE(s.precision, 0.97);
  EXPECT_GE(s.recall, 0.97);
}

TEST(Visibility, TheRaysSeeTheWallsShadow) {
  const Score s = Measure(WallScene(), With(VisibilityMethod::kRays), NearTheWall);
  std::printf("rays: precision %.3f recall %.3f\n", s.precision, s.recall);
  EXPECT_GE(s.precision, 0.85);
  EXPECT_GE(s.recall, 0.95);
}

// The same wall behind the viewpoint, across the azimuth where the buffer's columns wrap round
// (+-pi): its splats span both ends, and the shadow is kept whole.
TEST(Visibility, TheDepthBufferWrapsRoundBehindTheViewpoint) {
  Scene scene = WallScene();
  for (Eigen::Vector3f& p : scene.points) p.x() = -p.x();
  const Score s = Measure(scene, {}, [](const Eigen::Vector3f& p) {
    return NearTheWall(Eigen::Vector3f(-p.x(), p.y(), p.z()));
  });
  std::printf("depth, wall behind: precision %.3f recall %.3f\n", s.precision, s.recall);
  EXPECT_GE(s.precision, 0.97);
  EXPECT_GE(s.recall, 0.97);
}

// The terrain hides terrain: what the depth buffer's horizon and the rays' height map are for.
TEST(Visibility, TheRidgeHidesItsFarSide) {
  const Scene scene = RidgeScene();
  const Score depth = Measure(scene, {}, AroundTheCrest);
  std::printf("depth: precision %.3f recall %.3f\n", depth.precision, depth.recall);
  EXPECT_GE(depth.precision, 0.95);
  EXPECT_GE(depth.recall, 0.95);
  // The rays stop two voxels short and forgive the tolerance: just past the crest they see
  // what is hidden by less (precision 0.64 around it), the far foot they hide.
  const Visibility rays =
      VisibleFrom(scene.points, scene.viewpoint, With(VisibilityMethod::kRays), scene.ground);
  int foot = 0, hidden = 0;
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    if (scene.points[i].x() < 11.0f || scene.points[i].x() > 14.0f) continue;
    EXPECT_FALSE(scene.truth[i]);
    ++foot;
    hidden += !rays.visible[i];
  }
  EXPECT_GE(hidden, 0.95 * foot);
}

// Without ground labels the depth buffer splats every point facing the viewpoint: flat ground
// at grazing incidence then hides itself, which is why the labels are asked for.
TEST(Visibility, TheDepthBufferNeedsTheGroundLabels) {
  Scene scene = WallScene();
  const Score with = Measure(scene, {}, NearTheWall);
  scene.ground.assign(scene.points.size(), false);
  const Score without = Measure(scene, {}, NearTheWall);
  EXPECT_LT(without.recall, with.recall - 0.05);
}

TEST(Visibility, EdgeCasesGiveAStatusNotACrash) {
  for (const VisibilityMethod m : {VisibilityMethod::kGhpr, VisibilityMethod::kGhprExp,
                                   VisibilityMethod::kDepth, VisibilityMethod::kRays}) {
    VisibilityParams params = With(m);
    EXPECT_TRUE(VisibleFrom({}, {0, 0, 0}, params).visible.empty());
    // A NaN point is never visible; the viewpoint may sit on a point.
    params.voxel = params.surface_voxel = 0.0f;
    const Visibility v =
        VisibleFrom({{1, 0, 0}, {NAN, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}, {1, 1, 1}}, {0, 0, 0},
                    params, {true, false, true, false, false, false});
    EXPECT_FALSE(v.visible[1]) << static_cast<int>(m);
    EXPECT_TRUE(v.visible[4]) << static_cast<int>(m);
  }
  const Visibility few =
      VisibleFrom({{1, 0, 0}, {0, 1, 0}}, {0, 0, 0}, With(VisibilityMethod::kGhpr));
  EXPECT_TRUE(few.degenerate);
  EXPECT_EQ(few.visible, (std::vector<bool>{true, true}));
  EXPECT_THROW(VisibleFrom({{1, 0, 0}}, {NAN, 0, 0}), PlannerInputError);
  EXPECT_THROW(VisibleFrom({{1, 0, 0}}, {0, 0, 0}, {.alpha = 0.5}), PlannerInputError);
  EXPECT_THROW(VisibleFrom({{1, 0, 0}}, {0, 0, 0}, {}, {true, false}), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

#include "triangle_bvh.h"

#include <gtest/gtest.h>

#include <random>

#include "autoscan/sim/sample_meshes.h"
#include "ray_test_support.h"
#include "ray_tiles.h"

namespace autoscan::sim::detail {
namespace {

// The caster's BVH walk and triangle test against Bullet's own over the same triangles: the same
// face, the hit on its plane to Bullet's float rounding, but where a ray passes within Bullet's
// edge tolerance of an edge (there either may take the neighbouring triangle, or at an outer edge
// miss); on meshes of every kind it takes: leaf cards, an irregular terrain, a float grid. Cast in
// two overlapping pieces, as the tile walk casts, a ray finds what it finds whole.
class TriangleBvhOn : public ::testing::TestWithParam<int> {};

TriangleMesh MeshOf(int kind) {
  switch (kind) {
    case 0:
      return LeafCardTree(9.0, 2.5, 0.2, 470, 5);
    case 1:
      return JitteredTerrain(30.0, 30, 4.0, 3);
    default:
      return FloatNoiseGrid(30.0, 40, 4.0);
  }
}

TEST_P(TriangleBvhOn, FindsBulletsClosestHit) {
  const TriangleMesh mesh = MeshOf(GetParam());
  const BvhMesh bullet(mesh);
  const std::vector<btVector3> corners = TriangleCorners(mesh);
  const TriangleBvh bvh(corners);
  ASSERT_EQ(bvh.Triangles(), mesh.triangles.size());
  const Bounds3 box = ComputeBounds(mesh);
  std::mt19937_64 rng(21);
  const auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int hits = 0, on_an_edge = 0;
  for (int i = 0; i < 20000; ++i) {
    // From around and inside the mesh's box, through a point in it.
    const btVector3 from(u(box.min.x() - 5, box.max.x() + 5), u(box.min.y() - 5, box.max.y() + 5),
                         u(box.min.z() - 1, box.max.z() + 5));
    const btVector3 via(u(box.min.x(), box.max.x()), u(box.min.y(), box.max.y()),
                        u(box.min.z(), box.max.z()));
    const btVector3 to = from + 2.5 * (via - from);
    Closest reference(from, to), ours(from, to), pieces(from, to);
    BulletRay(from, to, bullet.object, *bullet.shape, reference);
    CastPiece(from, to, 0.0, 1.0, bullet.object, bvh, ours);
    CastPiece(from, to, 0.0, 0.41, bullet.object, bvh, pieces);
    CastPiece(from, to, 0.39, 1.0, bullet.object, bvh, pieces);
    ASSERT_EQ(pieces.hasHit(), ours.hasHit()) << "ray " << i;
    if (ours.hasHit()) {
      ASSERT_EQ(pieces.triangle, ours.triangle) << "ray " << i;
      ASSERT_EQ(pieces.m_closestHitFraction, ours.m_closestHitFraction) << "ray " << i;
    }
    if (!SameFace(reference, ours)) {
      ++on_an_edge;
      ASSERT_TRUE(NearAnEdge(corners, reference, ours)) << "ray " << i;
      continue;
    }
    if (!reference.hasHit()) continue;
    ++hits;
    ASSERT_NEAR(ours.m_closestHitFraction * (to - from).length(),
                reference.m_closestHitFraction * (to - from).length(), 1e-4)
        << "ray " << i;
  }
  std::printf("%d hits, %d on an edge\n", hits, on_an_edge);
  EXPECT_GT(hits, 2000);
  EXPECT_LE(on_an_edge, hits / 1000);
}

INSTANTIATE_TEST_SUITE_P(Meshes, TriangleBvhOn, ::testing::Values(0, 1, 2),
                         [](const auto& test_info) {
                           return std::string(test_info.param == 0   ? "LeafCards"
                                              : test_info.param == 1 ? "IrregularTerrain"
                                                                     : "FloatGrid");
                         });

TEST(TriangleBvh, IdenticalTrianglesStillBuildAndHit) {
  // Ten thousand copies of one triangle: no plane separates them; the walk still finds it.
  std::vector<btVector3> corners;
  for (int i = 0; i < 10000; ++i) {
    corners.insert(corners.end(), {btVector3(0, 0, 0), btVector3(1, 0, 0), btVector3(0, 1, 0)});
  }
  const TriangleBvh bvh(corners);
  btCollisionObject object;
  Closest hit(btVector3(0.2f, 0.2f, 1), btVector3(0.2f, 0.2f, -1));
  CastPiece(hit.m_rayFromWorld, hit.m_rayToWorld, 0.0, 1.0, object, bvh, hit);
  ASSERT_TRUE(hit.hasHit());
  EXPECT_FLOAT_EQ(hit.m_closestHitFraction, 0.5f);
}

}  // namespace
}  // namespace autoscan::sim::detail

// Convex solids: which meshes are recognised, and their plane clipping against Bullet's triangle
// test on the same triangles.

#include "ray_convex.h"

#include <gtest/gtest.h>

#include <random>

#include "ray_tiles.h"
#include "sim/ray_test_support.h"

namespace autoscan::sim::detail {
namespace {

TriangleMesh Moved(TriangleMesh mesh, const Eigen::Vector3d& by) {
  TransformMesh(mesh, Eigen::Isometry3d(Eigen::Translation3d(by)));
  return mesh;
}

TEST(ConvexSolid, RecognisesClosedConvexMeshesWithOnePlanePerFace) {
  const std::unique_ptr<ConvexSolid> box = ConvexSolid::Of(TriangleCorners(MakeBox({4, 3, 2})));
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->Planes(), 6u);  // 12 triangles, 2 per face
  const std::unique_ptr<ConvexSolid> trunk =
      ConvexSolid::Of(TriangleCorners(MakeCylinder(0.25, 3, 10)));
  ASSERT_NE(trunk, nullptr);
  EXPECT_EQ(trunk->Planes(), 12u);  // 10 sides and 2 caps
  const std::unique_ptr<ConvexSolid> crown = ConvexSolid::Of(TriangleCorners(MakeCone(2, 6, 16)));
  ASSERT_NE(crown, nullptr);
  EXPECT_EQ(crown->Planes(), 17u);  // 16 sides and the base
  // Far from the origin, where float coordinates round the corners off their planes.
  EXPECT_NE(ConvexSolid::Of(TriangleCorners(Moved(MakeCylinder(0.3, 4), {310.7, -95.3, 12.1}))),
            nullptr);
}

TEST(ConvexSolid, RejectsOpenConcaveAndSeparateMeshes) {
  TriangleMesh open = MakeBox({4, 3, 2});
  open.triangles.pop_back();
  EXPECT_EQ(ConvexSolid::Of(TriangleCorners(open)), nullptr);
  TriangleMesh dented = MakeBox({2, 2, 2});
  for (Eigen::Vector3d& v : dented.vertices) {
    if (v.x() > 0 && v.y() > 0 && v.z() > 0) v *= 0.2;  // a corner pushed in towards the centre
  }
  EXPECT_EQ(ConvexSolid::Of(TriangleCorners(dented)), nullptr);
  TriangleMesh two = MakeBox({1, 1, 1});
  AppendMesh(two, Moved(MakeBox({1, 1, 1}), {3, 0, 0}));
  EXPECT_EQ(ConvexSolid::Of(TriangleCorners(two)), nullptr);
  TriangleMesh tree = MakeCylinder(0.25, 3, 10);  // a trunk in a crown: two solids
  AppendMesh(tree, Moved(MakeCone(2, 6, 16), {0, 0, 1}));
  EXPECT_EQ(ConvexSolid::Of(TriangleCorners(tree)), nullptr);
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};  // closed, but no volume
  EXPECT_EQ(ConvexSolid::Of(TriangleCorners(flat)), nullptr);
}

class ConvexSolidOf : public testing::TestWithParam<int> {};

// Rays from outside and from inside, some ending short of the solid: the hits of Bullet's
// triangle test on every triangle, up to its float rounding (micrometres off the face), except
// where a ray grazes an edge (Bullet's test takes hits a relative 1e-4 beyond a triangle's edges,
// the planes none).
TEST_P(ConvexSolidOf, FindsTheTriangleTestsHits) {
  const Eigen::Vector3d at(12.3, -7.9, 0.4);
  const TriangleMesh mesh = Moved(GetParam() == 0   ? MakeBox({4, 3, 2})
                                  : GetParam() == 1 ? MakeCylinder(0.25, 3, 10)
                                                    : MakeCone(2, 6, 16),
                                  at);
  const std::vector<btVector3> corners = TriangleCorners(mesh);
  const std::unique_ptr<ConvexSolid> solid = ConvexSolid::Of(corners);
  ASSERT_NE(solid, nullptr);
  const BvhMesh bullet(mesh);
  btCollisionObject object;
  std::mt19937_64 rng(6);
  const auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  Eigen::Vector3d lo = mesh.vertices[0], hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const auto point_in = [&](double grow) {
    return btVector3(static_cast<btScalar>(u(lo.x() - grow, hi.x() + grow)),
                     static_cast<btScalar>(u(lo.y() - grow, hi.y() + grow)),
                     static_cast<btScalar>(u(lo.z() - grow, hi.z() + grow)));
  };
  int hits = 0, misses = 0, from_inside = 0, on_an_edge = 0;
  for (int i = 0; i < 20000; ++i) {
    const btVector3 from = point_in(i % 5 == 0 ? 0.0 : 8.0);  // one in five from the box
    const btVector3 through = point_in(0.0);
    const btVector3 to = from + static_cast<btScalar>(u(0.3, 3.0)) * (through - from);
    Closest reference(from, to), planes(from, to);
    BulletRay(from, to, object, *bullet.shape, reference);
    solid->Cast(from, to, object, planes);
    if (!SameFace(reference, planes)) {
      ++on_an_edge;
      ASSERT_TRUE(NearAnEdge(corners, reference, planes)) << "ray " << i;
      continue;
    }
    if (!reference.hasHit()) {
      ++misses;
      continue;
    }
    ++hits;
    // Inside a convex solid, rays up and down both reach its surface.
    const btVector3 up(0, 0, 20);
    Closest above(from, from + up), below(from, from - up);
    BulletRay(from, from + up, object, *bullet.shape, above);
    BulletRay(from, from - up, object, *bullet.shape, below);
    from_inside += above.hasHit() && below.hasHit();
    // The normal faces the ray's start: from inside, that of the face it leaves by, reversed.
    ASSERT_LT(planes.m_hitNormalWorld.dot(to - from), 0) << "ray " << i;
  }
  std::printf("%d hits (%d from inside), %d misses, %d on an edge\n", hits, from_inside, misses,
              on_an_edge);
  EXPECT_GT(hits, 3000);
  EXPECT_GT(misses, 3000);
  EXPECT_GT(from_inside, 200);
  EXPECT_LE(on_an_edge, hits / 500);
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, ConvexSolidOf, testing::Values(0, 1, 2), [](const testing::TestParamInfo<int>& mesh) {
      return std::string(mesh.param == 0 ? "Box" : mesh.param == 1 ? "Trunk" : "Crown");
    });

}  // namespace
}  // namespace autoscan::sim::detail

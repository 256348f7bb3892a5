// The tiled caster's terrain grid walk and small-mesh path against Bullet's BVH walk of the same
// triangles: the same triangle test, so the same hits.

#include "ray_grid.h"

#include <gtest/gtest.h>

#include <random>

#include "autoscan/sim/heightfield.h"
#include "ray_tiles.h"

namespace autoscan::sim::detail {
namespace {

// A mesh as one Bullet BVH at the identity, the reference the faster paths must agree with.
struct BvhMesh {
  explicit BvhMesh(const TriangleMesh& mesh) {
    for (const Eigen::Vector3d& v : mesh.vertices) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<btScalar>(v[k]));
    }
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<int>(t[k]));
    }
    arrays = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), indices.data(), 3 * sizeof(int),
        static_cast<int>(mesh.vertices.size()), positions.data(), 3 * sizeof(btScalar));
    shape = std::make_unique<btBvhTriangleMeshShape>(arrays.get(), false, true);
    object.setCollisionShape(shape.get());
  }
  std::vector<btScalar> positions;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> arrays;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  btCollisionObject object;
};

// Keeps the triangle index of the closest hit as well.
struct Closest : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& hit, bool world) override {
    triangle = hit.m_localShapeInfo->m_triangleIndex;
    return ClosestRayResultCallback::addSingleResult(hit, world);
  }
  int triangle = -1;
};

HeightfieldParams Hills() {
  HeightfieldParams p;
  p.size_x = 30;
  p.size_y = 20;
  p.resolution = 0.5;
  p.relief = 4.0;
  p.feature_size = 8.0;
  p.seed = 5;
  return p;
}

TEST(RayGrid, RecognisesOnlyAHeightGrid) {
  const TriangleMesh hills = Heightfield(Hills()).ToMesh();
  EXPECT_NE(RayGrid::Of(hills), nullptr);
  TriangleMesh moved = hills;
  moved.vertices[40].x() += 0.01;  // a node off its grid line
  EXPECT_EQ(RayGrid::Of(moved), nullptr);
  TriangleMesh flipped = hills;
  flipped.triangles[10] = {flipped.triangles[10][0], flipped.triangles[10][2],
                           flipped.triangles[10][1]};
  EXPECT_EQ(RayGrid::Of(flipped), nullptr);
  TriangleMesh fewer = hills;
  fewer.triangles.pop_back();
  EXPECT_EQ(RayGrid::Of(fewer), nullptr);
  EXPECT_EQ(RayGrid::Of(MakeBox({1, 2, 3})), nullptr);
}

TEST(RayGrid, FindsTheHitsOfBulletsBvhWalk) {
  const TriangleMesh hills = Heightfield(Hills()).ToMesh();
  const std::unique_ptr<RayGrid> grid = RayGrid::Of(hills);
  ASSERT_NE(grid, nullptr);
  const BvhMesh bvh(hills);
  std::mt19937_64 rng(9);
  const auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int hits = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    // Rays from above the hills, grazing to steep, some leaving the grid, some vertical.
    const btVector3 from(u(-18, 18), u(-12, 12), u(2, 8));
    const btVector3 to = i % 100 == 0 ? from - btVector3(0, 0, 20)
                                      : from + btVector3(u(-40, 40), u(-40, 40), u(-12, 1));
    Closest reference(from, to), whole(from, to), pieces(from, to);
    CastPiece(from, to, 0.0, 1.0, bvh.object, *bvh.shape, reference);
    grid->CastPiece(from, to, 0.0, 1.0, bvh.object, whole);
    // In two pieces that overlap, as the tile walk casts them.
    grid->CastPiece(from, to, 0.0, 0.41, bvh.object, pieces);
    grid->CastPiece(from, to, 0.39, 1.0, bvh.object, pieces);
    ASSERT_EQ(whole.hasHit(), reference.hasHit()) << "ray " << i;
    ASSERT_EQ(pieces.hasHit(), reference.hasHit()) << "ray " << i;
    if (!reference.hasHit()) {
      ++misses;
      continue;
    }
    ++hits;
    // The same triangle through the same test on the same piece: bit for bit.
    ASSERT_EQ(whole.triangle, reference.triangle) << "ray " << i;
    ASSERT_EQ(whole.m_closestHitFraction, reference.m_closestHitFraction) << "ray " << i;
    ASSERT_EQ(whole.m_hitNormalWorld, reference.m_hitNormalWorld) << "ray " << i;
    ASSERT_EQ(pieces.triangle, reference.triangle) << "ray " << i;
    // Other pieces re-parametrise the hit: float rounding.
    ASSERT_NEAR(pieces.m_closestHitFraction * (to - from).length(),
                reference.m_closestHitFraction * (to - from).length(), 1e-4)
        << "ray " << i;
  }
  EXPECT_GT(hits, 4000);
  EXPECT_GT(misses, 4000);
}

// Bullet's triangle test takes hits up to a relative 1e-4 outside a triangle's edges; a BVH walk
// sees only triangles whose boxes the ray crosses, so on a box edge it may find the other face,
// or nothing where the ray passes a fraction of a millimetre beside the box.
TEST(RayTiles, SmallMeshTrianglesOneByOneFindTheBvhHits) {
  const Eigen::Vector3d size(4, 3, 2);
  TriangleMesh box = MakeBox(size);
  const BvhMesh bvh(box);
  std::vector<btVector3> corners;
  for (const auto& t : box.triangles) {
    for (const std::uint32_t v : t) {
      corners.emplace_back(static_cast<btScalar>(box.vertices[v].x()),
                           static_cast<btScalar>(box.vertices[v].y()),
                           static_cast<btScalar>(box.vertices[v].z()));
    }
  }
  const SmallMesh small(std::move(corners));
  ASSERT_EQ(small.planes.size(), 12u);
  // Within 1 mm of two of the box's faces: on an edge.
  const auto on_edge = [&](const btVector3& p) {
    int near = 0;
    for (int k = 0; k < 3; ++k) near += std::abs(std::abs(p[k]) - 0.5 * size[k]) < 1e-3;
    return near >= 2;
  };
  std::mt19937_64 rng(4);
  const auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int hits = 0, edge_cases = 0;
  for (int i = 0; i < 5000; ++i) {
    // From outside and inside the box, through its inside.
    const btVector3 from(u(-6, 6), u(-6, 6), u(-3, 3));
    const btVector3 inside(u(-1.9, 1.9), u(-1.4, 1.4), u(-0.9, 0.9));
    const btVector3 end = from + 3.0 * (inside - from);
    Closest reference(from, end), one_by_one(from, end);
    CastPiece(from, end, 0.0, 1.0, bvh.object, *bvh.shape, reference);
    CastTriangles(from, end, 0.0, 1.0, bvh.object, small, one_by_one);
    // Every triangle the BVH walk tests is tested one by one too.
    if (reference.hasHit()) {
      ASSERT_TRUE(one_by_one.hasHit()) << "ray " << i;
    }
    if (!one_by_one.hasHit()) continue;
    ++hits;
    if (reference.hasHit() && one_by_one.triangle == reference.triangle) {
      ASSERT_EQ(one_by_one.m_closestHitFraction, reference.m_closestHitFraction) << "ray " << i;
      continue;
    }
    ++edge_cases;
    ASSERT_TRUE(on_edge(one_by_one.m_hitPointWorld)) << "ray " << i;
    if (reference.hasHit()) {
      ASSERT_NEAR(one_by_one.m_closestHitFraction * (end - from).length(),
                  reference.m_closestHitFraction * (end - from).length(), 1e-3)
          << "ray " << i;
    }
  }
  std::printf("%d hits, %d on an edge with another face or none through the BVH\n", hits,
              edge_cases);
  EXPECT_LT(edge_cases, hits / 100);
}

}  // namespace
}  // namespace autoscan::sim::detail

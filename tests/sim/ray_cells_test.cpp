// The terrain cells (RayCells) against Bullet's BVH walk and triangle test over the same
// triangles, on the terrains that lie on no exact height grid: irregular, rounded to float, with
// vertical cliffs standing on the cells' edges, and with a dense patch among large triangles.

#include "ray_cells.h"

#include <gtest/gtest.h>

#include <random>

#include "autoscan/sim/sample_meshes.h"
#include "sim/ray_test_support.h"

namespace autoscan::sim::detail {
namespace {

// A grid of 1 m cells over x in [-10, 10], y in [-8, 8]: at z = 0 for x <= 0 and z = 2 for
// x >= 0, joined by a vertical wall of quads in the plane x = 0, which is a cells' edge.
TriangleMesh Terrace() {
  TriangleMesh mesh;
  const auto node = [&](double x, double y, double z) {
    mesh.vertices.emplace_back(x, y, z);
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  };
  const auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  };
  for (int y = -8; y < 8; ++y) {
    for (int x = -10; x < 10; ++x) {
      const double z = x < 0 ? 0.0 : 2.0;
      quad(node(x, y, z), node(x + 1, y, z), node(x + 1, y + 1, z), node(x, y + 1, z));
    }
    quad(node(0, y, 0), node(0, y + 1, 0), node(0, y + 1, 2), node(0, y, 2));
  }
  return mesh;
}

// A 40 x 40 m terrain of 1 m cells, and 512 triangles of a bumpy 1 x 1 m rock on it: the cells
// sized for the large triangles, those under the rock far more crowded than kDense.
TriangleMesh RockOnPlain() {
  TriangleMesh mesh = FloatNoiseGrid(40.0, 40, 1.0);
  TriangleMesh rock = JitteredTerrain(1.0, 16, 0.3, 7);
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Eigen::Vector3d& v : rock.vertices)
    mesh.vertices.push_back(v + Eigen::Vector3d(3.3, 5.6, 1.5));
  for (const auto& t : rock.triangles)
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  return mesh;
}

TriangleMesh TerrainOf(int kind) {
  switch (kind) {
    case 0:
      return JitteredTerrain(30.0, 30, 4.0, 3);
    case 1:
      return FloatNoiseGrid(30.0, 40, 4.0);
    case 2:
      return Terrace();
    default:
      return RockOnPlain();
  }
}

class RayCellsOn : public testing::TestWithParam<int> {};

// The same face as Bullet, the hit on its plane to Bullet's float rounding, but where a ray passes
// within Bullet's edge tolerance of an edge (there either may take the neighbouring triangle, or
// at the rim miss). Cast in two overlapping pieces, as the tile walk casts, a ray finds what it
// finds whole.
TEST_P(RayCellsOn, FindsTheHitsOfBulletsTriangleTest) {
  const TriangleMesh mesh = TerrainOf(GetParam());
  const RayCells cells(mesh);
  const BvhMesh bullet(mesh);
  const std::vector<btVector3> corners = TriangleCorners(mesh);
  const Bounds3 box = ComputeBounds(mesh);
  std::mt19937_64 rng(17);
  const auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int hits = 0, misses = 0, on_an_edge = 0;
  for (int i = 0; i < 20000; ++i) {
    // From above the terrain, grazing to steep, some vertical, some leaving it; one in four nearly
    // level and low, into the cliffs.
    const btVector3 from(
        u(box.min.x() - 3, box.max.x() + 3), u(box.min.y() - 3, box.max.y() + 3),
        i % 4 == 0 ? u(box.min.z(), box.max.z()) : u(box.max.z(), box.max.z() + 6));
    const btVector3 to = i % 100 == 0 ? from - btVector3(0, 0, 30)
                         : i % 4 == 0 ? from + btVector3(u(-40, 40), u(-40, 40), u(-1, 1))
                                      : from + btVector3(u(-40, 40), u(-40, 40), u(-15, 1));
    Closest reference(from, to), whole(from, to), pieces(from, to);
    BulletRay(from, to, bullet.object, *bullet.shape, reference);
    const RaySegment g(from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
    cells.CastPiece(g, 0.0, 1.0, bullet.object, whole);
    cells.CastPiece(g, 0.0, 0.41, bullet.object, pieces);
    cells.CastPiece(g, 0.39, 1.0, bullet.object, pieces);
    ASSERT_EQ(pieces.hasHit(), whole.hasHit()) << "ray " << i;
    if (whole.hasHit()) {
      ASSERT_EQ(pieces.triangle, whole.triangle) << "ray " << i;
      ASSERT_EQ(pieces.m_closestHitFraction, whole.m_closestHitFraction) << "ray " << i;
    }
    if (!SameFace(reference, whole)) {
      ++on_an_edge;
      ASSERT_TRUE(NearAnEdge(corners, reference, whole)) << "ray " << i;
      continue;
    }
    if (!reference.hasHit()) {
      ++misses;
      continue;
    }
    ++hits;
    ASSERT_NEAR(whole.m_closestHitFraction * (to - from).length(),
                reference.m_closestHitFraction * (to - from).length(), 1e-4)
        << "ray " << i;
  }
  std::printf("cells of %.3f m, at most %u triangles listed; %d hits, %d misses, %d on an edge\n",
              cells.CellSize(), cells.MostListed(), hits, misses, on_an_edge);
  EXPECT_GT(hits, 3000);
  EXPECT_GT(misses, 3000);
  EXPECT_LE(on_an_edge, hits / 1000);
}

INSTANTIATE_TEST_SUITE_P(Terrains, RayCellsOn, testing::Values(0, 1, 2, 3),
                         [](const testing::TestParamInfo<int>& kind) {
                           return std::string(kind.param == 0   ? "Irregular"
                                              : kind.param == 1 ? "FloatGrid"
                                              : kind.param == 2 ? "VerticalCliffOnACellEdge"
                                                                : "DenseRockOnAPlain");
                         });

// A grid rounded to float, its last cells narrower, gets cells of nearly its spacing, each
// listing the triangles over it and not its neighbours' (which reach into it by rounding only);
// a dense patch among large triangles leaves the cells at the large ones' size and gets BVHs.
TEST(RayCells, SizesCellsToTheTriangles) {
  const RayCells grid(FloatNoiseGrid(30.0, 40, 4.0));
  EXPECT_NEAR(grid.CellSize(), 0.75, 0.01);
  EXPECT_LE(grid.MostListed(), 4u);
  const RayCells rock(RockOnPlain());
  EXPECT_NEAR(rock.CellSize(), 1.0, 1e-5);
  EXPECT_GT(rock.MostListed(), RayCells::kDense);
}

// Rays along the terrace's upper level towards the cliff's edge, and level ones into the wall
// below it: the wall stands on a cells' edge, and is listed in the cells on both sides of it.
TEST(RayCells, HitsAWallStandingOnACellsEdge) {
  const RayCells cells(Terrace());
  btCollisionObject object;
  for (double y = -7.5; y < 7.5; y += 0.37) {
    const btVector3 from(-6, static_cast<btScalar>(y), 1.0f), to(6, static_cast<btScalar>(y), 1.0f);
    Closest hit(from, to);
    cells.CastPiece(RaySegment(from.x(), from.y(), from.z(), to.x(), to.y(), to.z()), 0.0, 1.0,
                    object, hit);
    ASSERT_TRUE(hit.hasHit()) << "y " << y;
    EXPECT_NEAR(hit.m_hitPointWorld.x(), 0.0, 1e-5) << "y " << y;
    EXPECT_NEAR(hit.m_hitNormalWorld.x(), -1.0, 1e-6) << "y " << y;
  }
}

}  // namespace
}  // namespace autoscan::sim::detail

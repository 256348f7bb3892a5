// The tiled caster's terrain grid walk and small-mesh path against Bullet's BVH walk of the same
// triangles: the same accepted region of each triangle, so the same hits but at edges.

#include "ray_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "autoscan/sim/heightfield.h"
#include "ray_tiles.h"
#include "sim/ray_test_support.h"

namespace autoscan::sim::detail {
namespace {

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

// The hills as a mesh file may come: vertices in another order (as a loader's welding leaves
// them), triangles in another order, some wound the other way, some cells split along the other
// diagonal.
TriangleMesh Shuffled(const TriangleMesh& grid, int nx) {
  std::mt19937 rng(2);
  std::vector<std::uint32_t> order(grid.vertices.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::uint32_t> where(order.size());
  TriangleMesh out;
  for (std::uint32_t k = 0; k < order.size(); ++k) {
    out.vertices.push_back(grid.vertices[order[k]]);
    where[order[k]] = k;
  }
  for (std::size_t t = 0; t + 1 < grid.triangles.size(); t += 2) {
    const std::uint32_t a = grid.triangles[t][0], b = a + 1, c = a + static_cast<std::uint32_t>(nx),
                        d = c + 1;
    if (t % 6 == 0) {  // the other diagonal, b-c
      out.triangles.push_back({where[a], where[b], where[c]});
      out.triangles.push_back({where[c], where[d], where[b]});
    } else if (t % 6 == 2) {  // wound the other way
      out.triangles.push_back({where[a], where[d], where[b]});
      out.triangles.push_back({where[c], where[d], where[a]});
    } else {
      out.triangles.push_back({where[a], where[b], where[d]});
      out.triangles.push_back({where[a], where[d], where[c]});
    }
  }
  std::shuffle(out.triangles.begin(), out.triangles.end(), rng);
  return out;
}

TEST(RayGrid, RecognisesOnlyAHeightGrid) {
  const TriangleMesh hills = Heightfield(Hills()).ToMesh();
  EXPECT_NE(RayGrid::Of(hills), nullptr);
  EXPECT_NE(RayGrid::Of(Shuffled(hills, Heightfield(Hills()).nodes_x())), nullptr);
  TriangleMesh moved = hills;
  moved.vertices[40].x() += 0.01;  // a node off its grid line
  EXPECT_EQ(RayGrid::Of(moved), nullptr);
  TriangleMesh wide = hills;
  wide.triangles[10][2] += 2;  // a triangle reaching over two cells
  EXPECT_EQ(RayGrid::Of(wide), nullptr);
  TriangleMesh twice = hills;
  twice.triangles[11] = twice.triangles[10];  // a cell covered by one triangle twice
  EXPECT_EQ(RayGrid::Of(twice), nullptr);
  TriangleMesh crossed = hills;
  {
    // The cell's second triangle along the other diagonal: {b, c, d} instead of {a, d, c}.
    const std::uint32_t a = crossed.triangles[10][0], b = crossed.triangles[10][1],
                        d = crossed.triangles[10][2], c = crossed.triangles[11][2];
    crossed.triangles[11] = {b, c, d};
    ASSERT_EQ(crossed.triangles[11][0], a + 1);  // b is a's neighbour along x
  }
  EXPECT_EQ(RayGrid::Of(crossed), nullptr);
  TriangleMesh fewer = hills;
  fewer.triangles.pop_back();
  EXPECT_EQ(RayGrid::Of(fewer), nullptr);
  EXPECT_EQ(RayGrid::Of(MakeBox({1, 2, 3})), nullptr);
}

// The heightfield's mesh as it is, and shuffled as a mesh file may come.
class RayGridOf : public testing::TestWithParam<bool> {
 protected:
  static TriangleMesh HillsMesh(bool shuffled) {
    const Heightfield field(Hills());
    return shuffled ? Shuffled(field.ToMesh(), field.nodes_x()) : field.ToMesh();
  }
};

// The half-cell test in double precision against Bullet's triangle test (through its BVH walk)
// on the same triangles: the same triangle, the hit on the same plane up to Bullet's float
// rounding, except where a ray passes within Bullet's edge tolerance of an edge, where either
// may take the neighbouring triangle or, at the grid's rim, miss.
TEST_P(RayGridOf, FindsTheHitsOfBulletsTriangleTest) {
  const TriangleMesh hills = HillsMesh(GetParam());
  const std::unique_ptr<RayGrid> grid = RayGrid::Of(hills);
  ASSERT_NE(grid, nullptr);
  const BvhMesh bvh(hills);
  const std::vector<btVector3> corners = TriangleCorners(hills);
  std::mt19937_64 rng(9);
  const auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int hits = 0, misses = 0, on_an_edge = 0;
  for (int i = 0; i < 20000; ++i) {
    // Rays from above the hills, grazing to steep, some leaving the grid, some vertical.
    const btVector3 from(u(-18, 18), u(-12, 12), u(2, 8));
    const btVector3 to = i % 100 == 0 ? from - btVector3(0, 0, 20)
                                      : from + btVector3(u(-40, 40), u(-40, 40), u(-12, 1));
    Closest reference(from, to), whole(from, to), pieces(from, to);
    BulletRay(from, to, bvh.object, *bvh.shape, reference);
    grid->CastPiece(from, to, 0.0, 1.0, bvh.object, whole);
    // In two pieces that overlap, as the tile walk casts them: the same hit.
    grid->CastPiece(from, to, 0.0, 0.41, bvh.object, pieces);
    grid->CastPiece(from, to, 0.39, 1.0, bvh.object, pieces);
    const double length = (to - from).length();
    ASSERT_EQ(pieces.hasHit(), whole.hasHit()) << "ray " << i;
    if (whole.hasHit()) {
      ASSERT_EQ(pieces.triangle, whole.triangle) << "ray " << i;
      ASSERT_NEAR(pieces.m_closestHitFraction * length, whole.m_closestHitFraction * length, 1e-5)
          << "ray " << i;
    }
    if (!SameFace(reference, whole) || whole.triangle != reference.triangle) {
      ++on_an_edge;
      ASSERT_TRUE(NearAnEdge(corners, reference, whole)) << "ray " << i;
      continue;
    }
    ++(reference.hasHit() ? hits : misses);
  }
  std::printf("%d hits, %d misses, %d on an edge\n", hits, misses, on_an_edge);
  EXPECT_GT(hits, 4000);
  EXPECT_GT(misses, 4000);
  EXPECT_LE(on_an_edge, hits / 1000);
}

// A band of heights that holds the terrain's only spares the walk the cells above and below it:
// the same hits, bit for bit, whole and in pieces. A band beside the terrain finds nothing.
TEST_P(RayGridOf, AHeightBandHoldingTheTerrainChangesNoHit) {
  const TriangleMesh hills = HillsMesh(GetParam());
  const std::unique_ptr<RayGrid> grid = RayGrid::Of(hills);
  ASSERT_NE(grid, nullptr);
  double lo = hills.vertices[0].z(), hi = lo;
  for (const Eigen::Vector3d& v : hills.vertices) {
    lo = std::min(lo, v.z());
    hi = std::max(hi, v.z());
  }
  const BvhMesh bvh(hills);
  std::mt19937_64 rng(12);
  const auto u = [&rng](double a, double b) {
    return a + (b - a) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    // From above the hills, from within their heights and from below them; some vertical.
    const btVector3 from(u(-18, 18), u(-12, 12), i % 3 == 0 ? u(lo, hi) : u(hi, hi + 6));
    const btVector3 to = i % 50 == 0 ? from - btVector3(0, 0, 20)
                                     : from + btVector3(u(-40, 40), u(-40, 40), u(-12, 6));
    Closest free(from, to), banded(from, to), pieces(from, to), beside(from, to);
    grid->CastPiece(from, to, 0.0, 1.0, bvh.object, free);
    grid->CastPiece(from, to, 0.0, 1.0, bvh.object, banded, lo, hi);
    grid->CastPiece(from, to, 0.0, 0.41, bvh.object, pieces, lo, hi);
    grid->CastPiece(from, to, 0.39, 1.0, bvh.object, pieces, lo, hi);
    grid->CastPiece(from, to, 0.0, 1.0, bvh.object, beside, hi + 1.0, hi + 2.0);
    ASSERT_EQ(banded.hasHit(), free.hasHit()) << "ray " << i;
    ASSERT_EQ(pieces.hasHit(), free.hasHit()) << "ray " << i;
    EXPECT_FALSE(beside.hasHit()) << "ray " << i;
    if (!free.hasHit()) continue;
    ++hits;
    ASSERT_EQ(banded.triangle, free.triangle) << "ray " << i;
    ASSERT_EQ(banded.m_closestHitFraction, free.m_closestHitFraction) << "ray " << i;
    ASSERT_EQ(pieces.triangle, free.triangle) << "ray " << i;
  }
  EXPECT_GT(hits, 3000);
}

INSTANTIATE_TEST_SUITE_P(Meshes, RayGridOf, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& shuffled) {
                           return shuffled.param ? std::string("Shuffled") : std::string("AsBuilt");
                         });

// Bullet's triangle test takes hits up to a relative 1e-4 outside a triangle's edges; a BVH walk
// sees only triangles whose boxes the ray crosses, so on a box edge it may find the other face,
// or nothing where the ray passes a fraction of a millimetre beside the box.
TEST(RayTiles, SmallMeshTrianglesOneByOneFindTheBvhHits) {
  const Eigen::Vector3d size(4, 3, 2);
  TriangleMesh box = MakeBox(size);
  const BvhMesh bvh(box);
  const RayTriangles small(TriangleCorners(box));
  ASSERT_EQ(small.size(), 12u);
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
    BulletRay(from, end, bvh.object, *bvh.shape, reference);
    CastTriangles(from, end, bvh.object, small, one_by_one);
    // Every triangle the BVH walk tests is tested one by one too.
    if (reference.hasHit()) {
      ASSERT_TRUE(one_by_one.hasHit()) << "ray " << i;
    }
    if (!one_by_one.hasHit()) continue;
    ++hits;
    if (reference.hasHit() && one_by_one.triangle == reference.triangle) {
      // The same triangle: the same crossing of its plane, to Bullet's float rounding.
      ASSERT_NEAR(one_by_one.m_closestHitFraction * (end - from).length(),
                  reference.m_closestHitFraction * (end - from).length(), 1e-5)
          << "ray " << i;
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

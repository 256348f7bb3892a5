// Ground split and map on synthetic scenes whose labels are known.

#include "autoscan/planner/ground.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <utility>

#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/scan_map.h"
#include "square_minimum.h"

namespace autoscan::planner {
namespace {

struct Labelled {
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
  void Add(const Eigen::Vector3f& p, bool g) {
    points.push_back(p);
    ground.push_back(g);
  }
};

// Rolling terrain up to about 20 degrees, a wall, a box and a tree with a canopy.
Labelled Scene() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f), h(0.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  auto terrain = [](float x, float y) {
    return 2.0f * std::sin(0.15f * x) + 1.5f * std::cos(0.12f * y);
  };
  Labelled s;
  for (int i = 0; i < 40000; ++i) {
    const float x = u(rng), y = u(rng);
    s.Add({x, y, terrain(x, y) + noise(rng)}, true);
  }
  for (int i = 0; i < 6000; ++i) {  // a wall 3 m high along y = 5, x in [-10, 0]
    const float x = -10.0f + 10.0f * h(rng), z = 3.0f * h(rng);
    s.Add({x, 5.0f, terrain(x, 5.0f) + z}, false);
  }
  for (int i = 0; i < 3000; ++i) {  // a tree canopy 2-5 m up around (8, -8), ground visible below
    const float a = 6.283f * h(rng), r = 2.0f * std::sqrt(h(rng)), z = 2.0f + 3.0f * h(rng);
    const float x = 8.0f + r * std::cos(a), y = -8.0f + r * std::sin(a);
    s.Add({x, y, terrain(x, y) + z}, false);
  }
  return s;
}

TEST(Ground, PrecisionAndRecallOnSlopesWallsAndCanopy) {
  const Labelled s = Scene();
  const std::vector<bool> g = SegmentGround(s.points);
  int tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    tp += g[i] && s.ground[i];
    fp += g[i] && !s.ground[i];
    fn += !g[i] && s.ground[i];
  }
  const double precision = double(tp) / (tp + fp), recall = double(tp) / (tp + fn);
  std::printf("ground split: precision %.4f recall %.4f\n", precision, recall);
  EXPECT_GT(precision, 0.95);
  EXPECT_GT(recall, 0.95);
}

// The flat tops of a 6 m monument (radius 3 m) and a 14 x 14 m block, seen from afar with no
// wall returns below their rims, beside flat ground: the window alone (3 m) finds nothing lower
// near the middle of either top, the wide envelope does.
TEST(Ground, WideFlatRoofsAreNotGround) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-25.0f, 25.0f);
  Labelled s;
  const auto in_block = [](float x, float y) { return x > 4 && x < 18 && y > 4 && y < 18; };
  for (int i = 0; i < 60000; ++i) {
    const float x = u(rng), y = u(rng);
    if (std::hypot(x + 10, y + 10) < 3.0f) {
      s.Add({x, y, 6.0f}, false);  // the monument's top
    } else if (in_block(x, y)) {
      s.Add({x, y, 8.0f}, false);  // the block's roof
    } else {
      s.Add({x, y, 0.0f}, true);
    }
  }
  const auto roof_ground = [&](const std::vector<bool>& g) {
    int n = 0, ground_kept = 0, ground_n = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (s.ground[i]) {
        ground_kept += g[i];
        ++ground_n;
      } else {
        n += g[i];
      }
    }
    EXPECT_GT(ground_kept, 0.99 * ground_n);
    return n;
  };
  EXPECT_EQ(roof_ground(SegmentGround(s.points)), 0);
  // Without the wide envelope the middles of both tops pass for ground.
  EXPECT_GT(roof_ground(SegmentGround(s.points, {.wide_window = 0.0f})), 1000);
}

// The cells and points are shared among threads: the same flags, bit for bit, on 1 to 4 threads
// (with the wide-roof pass and the column test, each of which splits its own loop).
TEST(Ground, ThreadsDoNotChangeTheSplit) {
  const Labelled s = Scene();
  const std::vector<bool> one = SegmentGround(s.points, {});
  for (const int threads : {1, 2, 3, 4}) {
    core::ThreadPool pool(threads);
    EXPECT_EQ(SegmentGround(s.points, {}, &pool), one) << threads;
  }
  int ground = 0, obstacle = 0;
  for (std::size_t i = 0; i < one.size(); ++i) (one[i] ? ground : obstacle) += 1;
  EXPECT_GT(ground, 35000);
  EXPECT_GT(obstacle, 7000);
}

// A trunk's foot lies as low as the ground around it; the returns above it in its column make it
// obstacle. The columns are counted over the points' bounds, or, for points spread far apart (a
// patch 2 km off), sorted by column: the same labels either way.
TEST(Ground, TrunkFootIsObstacleWithNearOrFarPoints) {
  Labelled s;
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) s.Add({0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.0f}, true);
  }
  const std::size_t foot = s.points.size();
  s.Add({0.03f, 0.03f, 0.0f}, false);
  for (int k = 1; k <= 20; ++k) s.Add({0.04f, 0.04f, 0.1f * k}, false);  // the trunk, 2 m
  const std::vector<bool> near = SegmentGround(s.points);
  std::vector<Eigen::Vector3f> far = s.points;
  for (int k = 0; k < 5; ++k) far.push_back({2000.0f + 0.1f * k, 0.0f, 0.0f});
  const std::vector<bool> with_far = SegmentGround(far);
  EXPECT_FALSE(near[foot]);
  int ground = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    ASSERT_EQ(with_far[i], near[i]) << "point " << i;
    ground += near[i] && s.ground[i];
  }
  EXPECT_GT(ground, 1600);  // of 1681: the ground around stays ground
}

// The column test against its rule read point by point: a ground point leaves the ground exactly
// when another return in its column (cells of column_cell) lies more than column_height and at
// most 1 m above it. Returns are strewn above a patch of ground at every height, some columns
// with several, so that each case occurs: nothing above, only below the band, in it, above it.
TEST(Ground, TheColumnTestTakesExactlyTheGroundWithReturnsInTheBand) {
  Labelled s;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> along(-2.0f, 2.0f), swell(-0.02f, 0.02f), up(0.05f, 1.6f);
  for (int i = -20; i < 20; ++i) {
    for (int j = -20; j < 20; ++j) s.Add({0.1f * i + 0.05f, 0.1f * j + 0.05f, swell(rng)}, true);
  }
  const std::size_t ground_points = s.points.size();
  for (int k = 0; k < 400; ++k) s.Add({along(rng), along(rng), up(rng)}, false);
  const GroundParams with{}, without{.column_cell = 0.0f};
  const std::vector<bool> split = SegmentGround(s.points, with);
  const std::vector<bool> envelope_only = SegmentGround(s.points, without);
  const auto column = [&](const Eigen::Vector3f& q) {
    return std::pair(std::floor(q.x() / with.column_cell), std::floor(q.y() / with.column_cell));
  };
  int taken = 0, kept_under_canopy = 0, judged = 0;
  for (std::size_t i = 0; i < ground_points; ++i) {
    if (!envelope_only[i]) continue;  // what the column test has to judge
    ++judged;
    bool in_band = false, above_band = false;
    for (const Eigen::Vector3f& q : s.points) {
      if (column(q) != column(s.points[i])) continue;
      const float z = s.points[i].z();
      in_band = in_band || (q.z() > z + with.column_height && q.z() <= z + 1.0f);
      above_band = above_band || q.z() > z + 1.0f;
    }
    EXPECT_EQ(split[i], !in_band) << "point " << i;
    taken += in_band;
    kept_under_canopy += above_band && !in_band;
  }
  EXPECT_GT(judged, 1400);  // of the patch's 1600
  EXPECT_GT(taken, 100);
  EXPECT_GT(kept_under_canopy, 10);
}

// Where too few cells lie around for a local plane (posts 1 m apart, each at the start of its
// cell of 0.5 m, so that no two share a cell or touch), the envelope's cones alone decide: a
// return right above a post's foot is ground up to the tolerance and not beyond it, one displaced
// sideways gets the slope's allowance over its distance from the foot as well.
TEST(Ground, WithoutAPlaneTheConesDecide) {
  const GroundParams p{.wide_window = 0.0f, .column_cell = 0.0f};
  const float slope = std::tan(p.max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  std::vector<Eigen::Vector3f> points;
  struct Case {
    std::size_t index;
    bool ground;
  };
  std::vector<Case> cases;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const Eigen::Vector3f foot(1.0f * i + 0.25f, 1.0f * j + 0.25f, 0.02f * (i + j));
      points.push_back(foot);
      cases.push_back({points.size() - 1, true});
      const auto add = [&](const Eigen::Vector3f& q, bool ground) {
        points.push_back(q);
        cases.push_back({points.size() - 1, ground});
      };
      add(foot + Eigen::Vector3f(0.0f, 0.0f, p.tolerance - 0.01f), true);
      add(foot + Eigen::Vector3f(0.0f, 0.0f, p.tolerance + 0.03f), false);
      const float sideways = 0.3f;
      add(foot + Eigen::Vector3f(sideways, 0.0f, p.tolerance + slope * sideways - 0.02f), true);
      add(foot + Eigen::Vector3f(0.0f, sideways, p.tolerance + slope * sideways + 0.03f), false);
    }
  }
  const std::vector<bool> split = SegmentGround(points, p);
  for (const Case& c : cases) {
    EXPECT_EQ(split[c.index], c.ground) << points[c.index].transpose();
  }
}

// The square minimum against every cell of each square, on grids with empty (+inf) cells,
// squares from a single cell to wider than the grid.
TEST(Ground, TheSquareMinimumIsTheLeastOfEachSquare) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  for (const auto& [nx, ny] : {std::pair{1, 1}, std::pair{7, 3}, std::pair{40, 23}}) {
    std::vector<float> grid(static_cast<std::size_t>(nx) * ny);
    for (float& g : grid) g = u(rng) > 3.0f ? std::numeric_limits<float>::infinity() : u(rng);
    for (const int half : {0, 1, 2, 6, 12, 50}) {
      const std::vector<float> least = detail::SquareMinimum(grid, nx, ny, half);
      for (int y = 0; y < ny; ++y) {
        for (int x = 0; x < nx; ++x) {
          float m = std::numeric_limits<float>::infinity();
          for (int v = std::max(0, y - half); v <= std::min(ny - 1, y + half); ++v) {
            for (int w = std::max(0, x - half); w <= std::min(nx - 1, x + half); ++w) {
              m = std::min(m, grid[static_cast<std::size_t>(v) * nx + w]);
            }
          }
          ASSERT_EQ(least[static_cast<std::size_t>(y) * nx + x], m)
              << nx << "x" << ny << " " << half;
        }
      }
    }
  }
}

TEST(Ground, BadInputIsRejected) {
  EXPECT_TRUE(SegmentGround({}).empty());
  EXPECT_THROW(SegmentGround({{0, NAN, 0}}), PlannerInputError);
  EXPECT_THROW(SegmentGround({{0, 0, 0}}, {.cell = 0.0f}), PlannerInputError);
  EXPECT_THROW(SegmentGround({{0, 0, 0}}, {.max_slope_deg = 90.0f}), PlannerInputError);
  EXPECT_THROW(SegmentGround({{0, 0, 0}}, {.wide_window = NAN}), PlannerInputError);
}

TEST(ScanMap, MemoryIsBoundedByTheVoxelNotTheScans) {
  ScanMap map({.voxel = 0.1f});
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int scan = 0; scan < 50; ++scan) {
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 5000; ++i) points.emplace_back(u(rng), u(rng), 0.0f);
    points.emplace_back(NAN, 0.0f, 0.0f);
    EXPECT_EQ(map.Integrate(points, Eigen::Vector3f::Zero(), scan * 0.1), 5000u);
  }
  EXPECT_EQ(map.size(), 100u);  // a 1 x 1 m plane at 0.1 m: 10 x 10 voxels, however many scans
  EXPECT_EQ(map.scans(), 50u);
  for (const MapPoint& m : map.points()) {
    EXPECT_EQ(m.scans, 50u);
    EXPECT_EQ(m.last_seen, 49 * 0.1);
    EXPECT_GT(m.hits, 1000u);
    // The centroid stays inside its voxel.
    const Eigen::Vector3f cell = (m.p / 0.1f).array().floor();
    EXPECT_TRUE(((m.p / 0.1f).array() - cell.array() < 1.0f).all());
  }
  EXPECT_THROW(ScanMap({.voxel = -1.0f}), PlannerInputError);
}

// Each voxel keeps the least distance from the sensor at which a return of it was seen, scan
// after scan; a voxel seen once keeps that scan's distance.
TEST(ScanMap, EachVoxelKeepsTheNearestItWasSeenFrom) {
  ScanMap map({.voxel = 0.1f});
  const Eigen::Vector3f far_point(20.05f, 0.05f, 0.05f), near_point(2.05f, 0.05f, 0.05f);
  map.Integrate({far_point, near_point}, Eigen::Vector3f(-10.0f, 0.05f, 0.05f), 0.0);
  map.Integrate({far_point}, Eigen::Vector3f(12.05f, 0.05f, 0.05f), 1.0);
  map.Integrate({far_point}, Eigen::Vector3f(40.05f, 0.05f, 0.05f), 2.0);
  ASSERT_EQ(map.size(), 2u);
  EXPECT_NEAR(map.points()[0].nearest, 8.0f, 1e-4f);    // 30.05 m, then 8 m, then 20 m
  EXPECT_NEAR(map.points()[1].nearest, 12.05f, 1e-4f);  // seen once
}

// A copy of the positions updated from TakeMoved() alone stays equal to the map's, scan after
// scan; each voxel is listed once however many scans hit it, and an untouched one not at all.
TEST(ScanMap, TheMovedVoxelsKeepACopyOfThePositionsEqual) {
  ScanMap map({.voxel = 0.1f});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  std::vector<Eigen::Vector3f> copy;
  const auto sync = [&] {
    const std::vector<std::uint32_t> moved = map.TakeMoved();
    copy.resize(map.size());
    for (const std::uint32_t i : moved) copy[i] = map.points()[i].p;
    return moved;
  };
  for (int round = 0; round < 6; ++round) {
    const float reach = round % 2 == 0 ? 2.0f : 1.0f;  // odd rounds hit the lower left only
    for (int scan = 0; scan < 3; ++scan) {
      std::vector<Eigen::Vector3f> points;
      for (int i = 0; i < 3000; ++i)
        points.emplace_back(reach / 2.0f * u(rng), reach / 2.0f * u(rng), 0.1f);
      map.Integrate(points, Eigen::Vector3f::Zero(), round * 3 + scan);
    }
    const std::vector<std::uint32_t> moved = sync();
    std::vector<std::uint32_t> sorted = moved;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "listed twice";
    for (std::size_t i = 0; i < map.size(); ++i) ASSERT_EQ(copy[i], map.points()[i].p) << i;
    if (round % 2 == 1) {
      EXPECT_LT(moved.size(), map.size() / 2);  // the upper right stayed where it was
      for (const std::uint32_t i : moved) EXPECT_LT(map.points()[i].p.x(), 1.0f);
    } else {
      EXPECT_EQ(moved.size(), map.size());
    }
  }
  EXPECT_TRUE(map.TakeMoved().empty());
}

// Many voxels, each hit by several returns spread through one batch, NaNs among them: every
// voxel's hit count, centroid and scan count match a plain recount, so the look-ahead lookups
// never lose or misplace a return (the hash table grows several times within the batch).
TEST(ScanMap, LargeBatchesMatchAPlainRecount) {
  ScanMap map({.voxel = 0.1f});
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> cell(0, 199);
  std::uniform_real_distribution<float> inside(0.01f, 0.09f);
  struct Expected {
    std::uint32_t hits = 0, scans = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int last_scan = -1;
  };
  std::map<std::pair<int, int>, Expected> expected;
  for (int scan = 0; scan < 3; ++scan) {
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 60000; ++i) {
      const int x = cell(rng), y = cell(rng);
      points.emplace_back(0.1f * x + inside(rng), 0.1f * y + inside(rng), 0.05f);
      Expected& e = expected[{x, y}];
      ++e.hits;
      e.sum += points.back().cast<double>();
      if (e.last_scan != scan) {
        e.last_scan = scan;
        ++e.scans;
      }
      if (i % 1000 == 0) points.emplace_back(NAN, 0.0f, 0.0f);
    }
    EXPECT_EQ(map.Integrate(points, Eigen::Vector3f::Zero(), scan), 60000u);
  }
  ASSERT_EQ(map.size(), expected.size());
  for (const MapPoint& m : map.points()) {
    const auto x = static_cast<int>(std::floor(m.p.x() / 0.1f));
    const auto y = static_cast<int>(std::floor(m.p.y() / 0.1f));
    const auto it = expected.find({x, y});
    ASSERT_NE(it, expected.end()) << m.p.transpose();
    EXPECT_EQ(m.hits, it->second.hits);
    EXPECT_EQ(m.scans, it->second.scans);
    EXPECT_LT((m.p.cast<double>() - it->second.sum / it->second.hits).norm(), 1e-4);
  }
}

}  // namespace
}  // namespace autoscan::planner

// Geodesic paths on ground grids with walls whose shortest detours are known.

#include "autoscan/planner/geodesic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <span>

#include "autoscan/planner/planner_error.h"
#include "synthetic_scenes.h"

namespace autoscan::planner {
namespace {

std::vector<Eigen::Vector3f> Wall(float y0, float y1) {  // along x = 0, 0..2 m high
  std::vector<Eigen::Vector3f> w;
  for (float y = y0; y <= y1; y += 0.1f)
    for (float z = 0.1f; z <= 2.0f; z += 0.3f) w.emplace_back(0.0f, y, z);
  return w;
}

TEST(Geodesic, StraightAcrossOpenGround) {
  const GroundGraph graph(test::FlatGrid(10, 0.5f), {});
  const GeodesicPath p = graph.Find({-5, 0, 0}, {5, 0, 0});
  ASSERT_EQ(p.status, PathStatus::kFound);
  EXPECT_NEAR(p.length, 10.0, 1e-4);
  EXPECT_EQ(p.points.front(), Eigen::Vector3f(-5, 0, 0));
  EXPECT_EQ(p.points.back(), Eigen::Vector3f(5, 0, 0));
}

TEST(Geodesic, GoesAroundAWallKeepingClearance) {
  const std::vector<Eigen::Vector3f> wall = Wall(-5.0f, 10.0f);
  const GroundGraph graph(test::FlatGrid(10, 0.25f), wall);
  const GeodesicPath p = graph.Find({-5, 0, 0}, {5, 0, 0});
  ASSERT_EQ(p.status, PathStatus::kFound);
  // Around the wall's end at y = -5 with 1 m to spare: at least via (0, -6).
  const double lower = 2 * std::hypot(5.0, 6.0);
  EXPECT_GT(p.length, lower - 0.1);
  EXPECT_LT(p.length, lower * 1.08);  // a grid path is a little longer than the straight legs
  for (const Eigen::Vector3f& q : p.points) {
    for (const Eigen::Vector3f& w : wall) EXPECT_GE((q - w).norm(), 1.0f - 1e-4f);
  }
}

TEST(Geodesic, DijkstraAgreesWithAStar) {
  const GroundGraph graph(test::FlatGrid(10, 0.5f), Wall(-5.0f, 10.0f));
  const long source = graph.Attach({-5, 0, 0});
  ASSERT_GE(source, 0);
  const std::vector<float> d = graph.DistancesFrom(source);
  for (const Eigen::Vector3f& goal :
       {Eigen::Vector3f(5, 0, 0), Eigen::Vector3f(-9, 9, 0), Eigen::Vector3f(8, -8, 0)}) {
    const GeodesicPath p = graph.Find({-5, 0, 0}, goal);
    ASSERT_EQ(p.status, PathStatus::kFound);
    EXPECT_NEAR(d[static_cast<std::size_t>(graph.Attach(goal))], p.length, 1e-3);
  }
  EXPECT_EQ(graph.Attach({50, 0, 0}), -1);  // off the map
}

// Rough ground with a wall across it and an island out of reach, as a cycle's graph may be.
GroundGraph RoughGround() {
  std::vector<Eigen::Vector3f> ground;
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 40; ++j) {
      const float x = 0.5f * i + 0.11f * static_cast<float>((i * 7 + j * 3) % 5);
      const float y = 0.5f * j + 0.13f * static_cast<float>((i * 5 + j * 11) % 4);
      ground.emplace_back(x, y, 0.05f * std::sin(1.3f * x) + 0.04f * std::cos(0.7f * y));
    }
  }
  for (float x = 50.0f; x < 53.0f; x += 0.5f) ground.emplace_back(x, 5.0f, 0.0f);  // the island
  std::vector<Eigen::Vector3f> wall;
  for (float y = -1.0f; y <= 14.0f; y += 0.1f) wall.emplace_back(15.0f, y, 0.5f);
  return GroundGraph(std::move(ground), wall);
}

TEST(Geodesic, DijkstraReachesTheLeastFixedPoint) {
  // Every length is the least of its neighbours' lengths plus the edge, summed in float as the
  // search sums them: relaxing every edge until nothing changes gives the same bits.
  const GroundGraph graph = RoughGround();
  const long source = graph.Attach({1, 1, 0});
  ASSERT_GE(source, 0);
  const std::vector<float> d = graph.DistancesFrom(source);
  std::vector<float> fixed(graph.nodes(), std::numeric_limits<float>::infinity());
  fixed[static_cast<std::size_t>(source)] = 0.0f;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t u = 0; u < graph.nodes(); ++u) {
      for (const GroundGraph::Edge& e : graph.EdgesOf(u)) {
        if (fixed[u] + e.length < fixed[e.to]) {
          fixed[e.to] = fixed[u] + e.length;
          changed = true;
        }
      }
    }
  }
  std::size_t reached = 0;
  for (std::size_t v = 0; v < graph.nodes(); ++v) {
    EXPECT_EQ(d[v], fixed[v]) << "node " << v;
    reached += std::isfinite(d[v]) ? 1 : 0;
  }
  EXPECT_GT(reached, 2000u);          // round the wall's end
  EXPECT_LT(reached, graph.nodes());  // not the island
}

TEST(Geodesic, DistancesToStopsWithTheWholeSearchsLengths) {
  const GroundGraph graph = RoughGround();
  const long source = graph.Attach({1, 1, 0});
  const long island = graph.Attach({51, 5, 0});
  const long behind = graph.Attach({20, 3, 0});  // round the wall
  ASSERT_GE(source, 0);
  ASSERT_GE(island, 0);
  ASSERT_GE(behind, 0);
  const std::vector<float> all = graph.DistancesFrom(source);
  const std::vector<long> near = {graph.Attach({3, 2, 0}), graph.Attach({5, 1, 0}), source, -1,
                                  graph.Attach({3, 2, 0})};
  const std::vector<long> with_far = {behind, graph.Attach({2, 3, 0}), island};
  for (const std::vector<long>& targets : {near, with_far}) {
    const std::vector<float> d = graph.DistancesTo(source, targets);
    ASSERT_EQ(d.size(), targets.size());
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const float expected = targets[t] < 0 ? std::numeric_limits<float>::infinity()
                                            : all[static_cast<std::size_t>(targets[t])];
      EXPECT_EQ(d[t], expected) << "target " << t;
    }
  }
  EXPECT_EQ(graph.DistancesTo(source, {island})[0], std::numeric_limits<float>::infinity());
  EXPECT_GT(graph.DistancesTo(source, {behind})[0], 15.0f);  // farther than the straight line
  EXPECT_EQ(graph.DistancesTo(-1, {behind})[0], std::numeric_limits<float>::infinity());
}

TEST(Geodesic, BlockedAndUnreachableAreStatuses) {
  const GroundGraph graph(test::FlatGrid(10, 0.5f), Wall(-11.0f, 11.0f));  // cuts the ground in two
  EXPECT_EQ(graph.Find({-5, 0, 0}, {5, 0, 0}).status, PathStatus::kUnreachable);
  // On the wall, with no clear ground point within max_edge when 2 m of clearance are asked.
  const GroundGraph wide(test::FlatGrid(10, 0.5f), Wall(-11.0f, 11.0f), {.clearance = 2.0f});
  EXPECT_EQ(wide.Find({0, 0, 0}, {5, 0, 0}).status, PathStatus::kStartBlocked);
  EXPECT_EQ(graph.Find({-5, 0, 0}, {50, 0, 0}).status, PathStatus::kGoalBlocked);  // off the map
  EXPECT_STREQ(PathStatusName(PathStatus::kUnreachable), "unreachable");
  const GroundGraph empty({}, {});
  EXPECT_EQ(empty.Find({0, 0, 0}, {1, 0, 0}).status, PathStatus::kStartBlocked);
  EXPECT_THROW(GroundGraph(test::FlatGrid(1, 0.5f), {}, {.k = 0}), PlannerInputError);
  EXPECT_THROW(graph.Find({NAN, 0, 0}, {1, 0, 0}), PlannerInputError);
}

TEST(Geodesic, StepsTooHighAreNotEdges) {
  std::vector<Eigen::Vector3f> ground = test::FlatGrid(5, 0.5f);
  for (auto& p : ground) {
    if (p.x() > 0.1f) p.z() = 1.0f;  // a 1 m ledge along x = 0
  }
  const GroundGraph graph(ground, {});
  EXPECT_EQ(graph.Find({-3, 0, 0}, {3, 0, 1}).status, PathStatus::kUnreachable);
}

// The robot's limits decide, on nodes 0.7 m apart as the planner thins them: a 20 degree slope
// is driven, a 50 degree one is not (every edge up it rises more than max_step, 0.08 m, plus
// tan(max_slope = 30 degrees) times its run); a 5 cm step is, a 1 m one is not. Steps between
// are the ground split's to find (steps.h): an edge's slope allowance would let them pass.
TEST(Geodesic, EdgesFollowTheRobotsSlopeAndStep) {
  const auto ground = [](float slope_deg, float step) {
    std::vector<Eigen::Vector3f> g = test::FlatGrid(7, 0.7f);
    const float t = std::tan(slope_deg * 3.14159265f / 180.0f);
    for (auto& p : g) p.z() = t * std::max(0.0f, p.x()) + (p.x() > 0.1f ? step : 0.0f);
    return g;
  };
  const GeodesicParams husky;
  const auto status = [&](float slope_deg, float step) {
    const std::vector<Eigen::Vector3f> g = ground(slope_deg, step);
    return GroundGraph(g, {}, husky).Find({-4.9f, 0, 0}, g[g.size() / 2 + 7 * 10]).status;
  };
  EXPECT_EQ(status(20, 0), PathStatus::kFound);
  EXPECT_EQ(status(50, 0), PathStatus::kUnreachable);
  EXPECT_EQ(status(0, 0.05f), PathStatus::kFound);
  EXPECT_EQ(status(0, 1.0f), PathStatus::kUnreachable);
}

// The edges by their definition, on scattered ground with a wall: per clear node, its k + 1
// nearest nodes (itself among them) that are clear, within max_edge and climbable make an edge
// both ways; each node's edges once each, by neighbour, with their lengths.
TEST(Geodesic, TheEdgesAreTheNearestClimbableClearPairsBothWays) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  std::vector<Eigen::Vector3f> ground(1500);
  for (Eigen::Vector3f& g : ground) g = {u(rng), u(rng), 0.0f};
  for (Eigen::Vector3f& g : ground) g.z() = 0.05f * u(rng) + (g.x() > 2.0f ? 0.3f : 0.0f);
  const GeodesicParams p;
  const GroundGraph graph(ground, Wall(-2.0f, 2.0f), p);
  const float climb = std::tan(p.max_slope_deg * 3.14159265f / 180.0f);
  std::vector<std::map<std::uint32_t, float>> expected(ground.size());
  for (std::size_t i = 0; i < ground.size(); ++i) {
    if (!graph.Clear(i)) continue;
    for (const std::size_t j : graph.ground().Knn(ground[i], static_cast<std::size_t>(p.k) + 1)) {
      const Eigen::Vector3f d = ground[j] - ground[i];
      if (j == i || !graph.Clear(j) || d.norm() > p.max_edge ||
          std::abs(d.z()) > p.max_step + climb * d.head<2>().norm()) {
        continue;
      }
      expected[i][static_cast<std::uint32_t>(j)] = d.norm();
      expected[j][static_cast<std::uint32_t>(i)] = d.norm();
    }
  }
  std::size_t edges = 0, blocked = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const std::span<const GroundGraph::Edge> got = graph.EdgesOf(i);
    ASSERT_EQ(got.size(), expected[i].size()) << i;
    auto want = expected[i].begin();
    for (const GroundGraph::Edge& e : got) {
      EXPECT_EQ(e.to, want->first) << i;
      EXPECT_EQ(e.length, want->second) << i;
      ++want;
    }
    edges += got.size();
    blocked += !graph.Clear(i);
  }
  EXPECT_EQ(edges, 2 * graph.edges());  // each counted from both ends
  EXPECT_GT(edges, 4 * ground.size());  // most nodes have several neighbours
  EXPECT_GT(blocked, 20u);              // and the wall keeps some nodes out
}

}  // namespace
}  // namespace autoscan::planner

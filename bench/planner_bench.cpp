// Micro-benchmarks of planner stages on synthetic input; whole planning cycles on simulator
// scans come from `autoscan bench planner`.

#include <benchmark/benchmark.h>

#include <random>

#include "autoscan/planner/fractal.h"
#include "autoscan/planner/geodesic.h"
#include "autoscan/planner/tour.h"
#include "autoscan/planner/visibility.h"

namespace {

using autoscan::planner::SolveTour;
using autoscan::planner::TourProblem;

// Random planar sites: geodesic-like costs divided by a reward in [0.5, 1].
TourProblem Sites(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 60.0), reward(0.5, 1.0);
  std::vector<Eigen::Vector2d> p(n);
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) {
    p[i] = {u(rng), u(rng)};
    r[i] = reward(rng);
  }
  TourProblem problem;
  problem.cost.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) problem.cost(i, j) = i == j ? 0.0 : (p[i] - p[j]).norm() / r[j];
  return problem;
}

// Exact (Held-Karp) up to 14 nodes (the robot and 13 sites), the heuristic beyond.
void BM_SolveTour(benchmark::State& state) {
  const TourProblem problem = Sites(static_cast<int>(state.range(0)), 3);
  int capped = 0;
  for (auto _ : state) {
    const autoscan::planner::Tour tour = SolveTour(problem);
    capped += tour.time_capped ? 1 : 0;
    benchmark::DoNotOptimize(tour.cost);
  }
  // Tours the heuristic's time limit stopped: their order depends on the machine's speed.
  state.counters["capped"] = capped;
  state.counters["cost"] = SolveTour(problem).cost;
}
// The soak's estate trial holds 200 to 300 sites beyond the planning area (frontier sites).
BENCHMARK(BM_SolveTour)
    ->Arg(8)
    ->Arg(14)
    ->Arg(15)
    ->Arg(40)
    ->Arg(100)
    ->Arg(250)
    ->Unit(benchmark::kMillisecond);

// The path graph of a scanned estate: ground nodes 1 m apart over range(0) x range(0) m of
// rolling ground, round copses of obstacle points, as BuildCycleGraph keeps them.
autoscan::planner::GroundGraph Estate(int side) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> jitter(-0.2f, 0.2f), where(0.0f, static_cast<float>(side));
  const auto height = [](float x, float y) {
    return 2.0f * std::sin(0.05f * x) * std::cos(0.04f * y);
  };
  std::vector<Eigen::Vector3f> ground, obstacles;
  for (int i = 0; i < side; ++i) {
    for (int j = 0; j < side; ++j) {
      const float x = static_cast<float>(i) + jitter(rng), y = static_cast<float>(j) + jitter(rng);
      ground.emplace_back(x, y, height(x, y));
    }
  }
  for (int copse = 0; copse < side / 3; ++copse) {
    const float cx = where(rng), cy = where(rng);
    for (float a = 0.0f; a < 6.28f; a += 0.3f) {
      for (float z = 0.2f; z < 2.0f; z += 0.3f) {
        obstacles.emplace_back(cx + 2.0f * std::cos(a), cy + 2.0f * std::sin(a),
                               height(cx, cy) + z);
      }
    }
  }
  return autoscan::planner::GroundGraph(std::move(ground), obstacles);
}

// The online tour's cost rows on the estate's graph: one Dijkstra from each of range(1) sites
// spread over it, each read at every other site (OnlineTour), against a single full Dijkstra.
void BM_TourRows(benchmark::State& state) {
  const autoscan::planner::GroundGraph graph = Estate(static_cast<int>(state.range(0)));
  std::mt19937 rng(11);
  std::uniform_int_distribution<long> node(0, static_cast<long>(graph.nodes()) - 1);
  std::vector<long> sites;
  while (sites.size() < static_cast<std::size_t>(state.range(1))) {
    const long n = node(rng);
    if (graph.Clear(static_cast<std::size_t>(n))) sites.push_back(n);
  }
  double sum = 0.0;
  for (auto _ : state) {
    for (const long s : sites) {
      const std::vector<float> row = graph.DistancesTo(s, sites);
      for (const float d : row) sum += std::isfinite(d) ? d : 0.0f;
    }
  }
  benchmark::DoNotOptimize(sum);
  state.counters["nodes"] = static_cast<double>(graph.nodes());
  state.counters["edges"] = static_cast<double>(graph.edges());
}
BENCHMARK(BM_TourRows)->Args({300, 25})->Args({300, 200})->Unit(benchmark::kMillisecond);

// GHPR on ground behind a wall, as many points as a planning area holds.
void BM_Visibility(benchmark::State& state) {
  std::vector<Eigen::Vector3f> points;
  const float step = static_cast<float>(state.range(0)) / 100.0f;
  for (float x = -12; x <= 12; x += step)
    for (float y = -12; y <= 12; y += step) points.emplace_back(x, y, 0.0f);
  for (float y = -3; y <= 3; y += 0.1f)
    for (float z = 0.05f; z <= 2.5f; z += 0.1f) points.emplace_back(5.0f, y, z);
  for (auto _ : state) {
    benchmark::DoNotOptimize(autoscan::planner::VisibleFrom(points, {0, 0, 1.8f}).hull_input);
  }
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_Visibility)->Arg(25)->Arg(10)->Unit(benchmark::kMillisecond);

// Box-counting dimension of 500 points on a dense plane.
void BM_BoxCounting(benchmark::State& state) {
  std::vector<Eigen::Vector3f> plane;
  for (float x = -6; x <= 6; x += 0.1f)
    for (float y = -6; y <= 6; y += 0.1f) plane.emplace_back(x, y, 0.0f);
  std::vector<std::size_t> queries;
  for (std::size_t i = 0; i < plane.size(); i += plane.size() / 500) queries.push_back(i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(autoscan::planner::BoxCountingDimension(plane, queries).data());
  }
}
BENCHMARK(BM_BoxCounting)->Unit(benchmark::kMillisecond);

}  // namespace

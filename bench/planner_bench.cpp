// Micro-benchmarks of planner stages on synthetic input; whole planning cycles on simulator
// scans come from `autoscan bench planner`.

#include <benchmark/benchmark.h>

#include <random>

#include "autoscan/planner/fractal.h"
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
  for (auto _ : state) benchmark::DoNotOptimize(SolveTour(problem).cost);
}
BENCHMARK(BM_SolveTour)->Arg(8)->Arg(14)->Arg(15)->Arg(40)->Unit(benchmark::kMillisecond);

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

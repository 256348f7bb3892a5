// Google Benchmark micro-benchmarks of autoscan::sim. Run: build/release/bench/autoscan_sim_bench
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>

#include "autoscan/sim/simulation.h"

namespace {

autoscan::sim::WorldSpec Hills() {
  return autoscan::sim::LoadWorldSpec(std::string(AUTOSCAN_BENCH_SOURCE_DIR) +
                                      "/worlds/hills.yaml");
}

// One 240 Hz physics step of the Husky weaving over `hills`.
void BM_HuskyStepOnHills(benchmark::State& state) {
  autoscan::sim::Simulation sim(Hills());
  sim.Settle();
  for (auto _ : state) {
    sim.vehicle().SetCommand({0.8, 0.6 * std::sin(0.4 * sim.time())});
    sim.Step();
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * sim.world().step(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HuskyStepOnHills)->Unit(benchmark::kMicrosecond);

// Building the `hills` world (51,200 triangles, BVH and internal-edge data).
void BM_BuildHillsWorld(benchmark::State& state) {
  const autoscan::sim::WorldSpec spec = Hills();
  for (auto _ : state) {
    autoscan::sim::World world(spec);
    benchmark::DoNotOptimize(world.TriangleCount());
  }
}
BENCHMARK(BM_BuildHillsWorld)->Unit(benchmark::kMillisecond);

// A terrain height query (one vertical ray cast).
void BM_TerrainHeight(benchmark::State& state) {
  const autoscan::sim::World world(Hills());
  double x = -30.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.TerrainHeight(x, 0.37 * x));
    x = x > 30.0 ? -30.0 : x + 0.731;
  }
}
BENCHMARK(BM_TerrainHeight);

}  // namespace

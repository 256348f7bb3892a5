// `autoscan bench physics`: the real-time factor of the Husky driving at the physics rate.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/statistics.h"
#include "autoscan/sim/simulation.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct BenchPhysicsOptions {
  std::string world;      // default: worlds/hills.yaml in the data folder
  int runs = 5;           // repetitions, the median is reported
  double seconds = 30.0;  // simulated seconds per run
  std::string json;       // optional JSON report file
};

int Run(const BenchPhysicsOptions& o) {
  const std::string world =
      o.world.empty() ? (std::filesystem::path(sim::DataDir()) / "worlds/hills.yaml").string()
                      : o.world;
  if (o.runs < 1) throw core::InputError("--runs " + std::to_string(o.runs) + ": must be >= 1");
  if (!(o.seconds > 0)) throw core::InputError("--seconds must be > 0");
  const sim::WorldSpec spec = sim::LoadWorldSpec(world);
  std::vector<double> factors;
  std::printf("bench physics: %s, %.0f Hz, %.0f s simulated per run, %d runs, one thread\n",
              world.c_str(), spec.physics.step_hz, o.seconds, o.runs);
  for (int run = 0; run < o.runs; ++run) {
    sim::Simulation simulation(spec);
    simulation.Settle();
    const double start = simulation.time();
    const auto wall_start = std::chrono::steady_clock::now();
    // A weaving course at 0.8 m/s: contacts change on every wheel, as in a real trial.
    while (simulation.time() - start < o.seconds) {
      const double t = simulation.time() - start;
      simulation.vehicle().SetCommand({0.8, 0.6 * std::sin(0.4 * t)});
      simulation.Step();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    factors.push_back(o.seconds / wall);
    std::printf("  run %d: %.1fx real time (%.3f s wall)\n", run + 1, factors.back(), wall);
  }
  const double median = core::MedianOf(factors);
  std::printf("real-time factor: median %.1fx (min %.1fx, max %.1fx)\n", median,
              *std::min_element(factors.begin(), factors.end()),
              *std::max_element(factors.begin(), factors.end()));
  if (!o.json.empty()) {
    const nlohmann::json report = {{"benchmark", "physics"},
                                   {"world", world},
                                   {"physics_hz", spec.physics.step_hz},
                                   {"seconds_per_run", o.seconds},
                                   {"real_time_factors", factors},
                                   {"median_real_time_factor", median}};
    core::WriteFileAtomically(o.json, report.dump(2) + "\n");
  }
  return kExitDone;
}

}  // namespace

void AddBenchPhysicsCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchPhysicsOptions>();
  CLI::App* cmd = Subcommand(
      bench, "physics", "Real-time factor of the Husky driving at the physics rate, one thread");
  Optional(*cmd, "--world", o->world, "World YAML file (default: worlds/hills.yaml)");
  WithDefault(*cmd, "--runs", o->runs, "Repetitions; the median is reported");
  WithDefault(*cmd, "--seconds", o->seconds, "Simulated seconds per run");
  Optional(*cmd, "--json", o->json, "Also write the figures to this JSON file");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app

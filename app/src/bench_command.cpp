#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "commands.h"

namespace autoscan::app {

int RunBenchPhysics(const BenchPhysicsOptions& o) {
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
  std::vector<double> sorted = factors;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  std::printf("real-time factor: median %.1fx (min %.1fx, max %.1fx)\n", median, sorted.front(),
              sorted.back());
  if (!o.json.empty()) {
    const nlohmann::json report = {{"benchmark", "physics"},
                                   {"world", world},
                                   {"physics_hz", spec.physics.step_hz},
                                   {"seconds_per_run", o.seconds},
                                   {"real_time_factors", factors},
                                   {"median_real_time_factor", median}};
    core::WriteFileAtomically(o.json, report.dump(2) + "\n");
  }
  return 0;
}

int RunCalibrate(const CalibrateOptions& o) {
  if (!(o.wheel_speed > 0) || !(o.seconds > 0))
    throw core::InputError("--wheel-speed and --seconds must be > 0");
  const sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  const double track = sim::MeasureEffectiveTrack(spec, o.wheel_speed, o.seconds);
  std::printf(
      "effective track width: %.4f m (turn in place, wheels at +-%.2f m/s, yaw rate %.3f rad/s)\n",
      track, o.wheel_speed, 2.0 * o.wheel_speed / track);
  std::printf("set robot.drive.effective_track: %.4f in the world file to use it\n", track);
  return 0;
}

}  // namespace autoscan::app

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "autoscan/planner/scan_planner.h"
#include "autoscan/sim/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "commands.h"

namespace autoscan::app {
namespace {

struct Summary {
  double median = 0, p95 = 0, max = 0;
};

Summary Summarise(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * v.size())) - 1)];
  };
  return {v[v.size() / 2], at(0.95), v.back()};
}

}  // namespace

int RunBenchPlanner(const BenchPlannerOptions& o) {
  const std::string world =
      o.world.empty() ? (std::filesystem::path(sim::DataDir()) / "worlds/valley.yaml").string()
                      : o.world;
  if (!(o.seconds > 0)) throw sim::InputError("--seconds must be > 0");
  if (!(o.plan_every > 0)) throw sim::InputError("--plan-every must be > 0 seconds");
  const sim::WorldSpec spec = sim::LoadWorldSpec(world);
  const sim::LidarSpec lidar_spec = SensorFor(spec, "");
  sim::Simulation simulation(spec);
  simulation.Settle();
  sim::Lidar lidar(simulation.world(), lidar_spec);
  const Eigen::Isometry3d X_RL = sim::LidarMount(lidar_spec, simulation.vehicle().model());
  planner::ScanPlanner scan_planner;
  std::printf(
      "bench planner: %s, %s, a %.0f s weaving drive at 0.8 m/s recorded in the simulator, a "
      "plan every %.1f s, one thread\n",
      world.c_str(), lidar_spec.name.c_str(), o.seconds, o.plan_every);
  // The stages of StageTimes, in its order.
  const char* names[] = {"ground", "distance", "medial",  "observability", "sites",
                         "tour",   "geodesic", "fractal", "refinement",    "total"};
  std::vector<std::vector<double>> ms(10);
  std::vector<double> area_ground, area_obstacles, map_points;
  std::vector<std::string> statuses;
  const double start = simulation.time();
  double next_plan = start + o.plan_every;
  while (simulation.time() - start < o.seconds) {
    const double t = simulation.time() - start;
    simulation.vehicle().SetCommand({0.8, 0.5 * std::sin(0.25 * t)});
    simulation.Step();
    const Eigen::Isometry3d X_WL = simulation.vehicle().state().X_WR * X_RL;
    if (lidar.Update(X_WL, simulation.time())) {
      std::vector<Eigen::Vector3f> points;
      points.reserve(lidar.revolution().points.size());
      for (const sim::LidarPoint& p : lidar.revolution().points) points.push_back(p.p_W);
      scan_planner.Integrate(points, X_WL.translation().cast<float>(), simulation.time());
    }
    if (simulation.time() >= next_plan) {
      next_plan += o.plan_every;
      const Eigen::Vector3f robot = simulation.vehicle().state().X_WR.translation().cast<float>();
      const planner::PlanResult r = scan_planner.Plan(robot, simulation.time(), 1e9);
      const planner::StageTimes& s = r.ms;
      const double values[] = {s.ground, s.distance, s.medial,  s.observability, s.sites,
                               s.tour,   s.geodesic, s.fractal, s.refinement,    s.total};
      for (int k = 0; k < 10; ++k) ms[k].push_back(values[k]);
      area_ground.push_back(static_cast<double>(r.area_ground));
      area_obstacles.push_back(static_cast<double>(r.area_obstacles));
      map_points.push_back(static_cast<double>(scan_planner.map().size()));
      statuses.push_back(planner::PlanStatusName(r.status));
      if (!o.quiet) {
        std::fprintf(stderr, "  t %5.1f s: %-20s %3zu sites, %6.1f m, %7.1f ms, map %zu\n",
                     simulation.time() - start, statuses.back().c_str(), r.sites.size(), r.length,
                     s.total, scan_planner.map().size());
      }
    }
  }
  nlohmann::json report = {{"world", world}, {"cycles", ms[9].size()}, {"sensor", lidar_spec.name}};
  std::printf("  %-14s %9s %9s %9s   (ms over %zu planning cycles)\n", "stage", "median", "p95",
              "max", ms[9].size());
  for (int k = 0; k < 10; ++k) {
    const Summary m = Summarise(ms[k]);
    std::printf("  %-14s %9.1f %9.1f %9.1f\n", names[k], m.median, m.p95, m.max);
    report["ms"][names[k]] = {{"median", m.median}, {"p95", m.p95}, {"max", m.max}};
  }
  const Summary g = Summarise(area_ground), ob = Summarise(area_obstacles),
                mp = Summarise(map_points);
  std::printf(
      "  planning area: median %.0f ground and %.0f obstacle points; map %.0f-%.0f voxels\n",
      g.median, ob.median, map_points.empty() ? 0.0 : map_points.front(), mp.max);
  report["area_ground_median"] = g.median;
  report["area_obstacles_median"] = ob.median;
  report["map_voxels_max"] = mp.max;
  report["statuses"] = statuses;
  if (!o.json.empty()) sim::WriteFileAtomically(o.json, report.dump(2) + "\n");
  return 0;
}

}  // namespace autoscan::app

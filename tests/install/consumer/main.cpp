// Another program using an installed autoscan: loads a world and its robot, runs a short
// closed-loop trial on it, and touches each library once.
#include <autoscan/core/version.h>
#include <autoscan/planner/tracker.h>
#include <autoscan/render/colormap.h>
#include <autoscan/sim/simulation.h>
#include <autoscan/trial/trial.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const autoscan::sim::WorldSpec spec = autoscan::sim::LoadWorldSpec(argv[1]);
  autoscan::sim::Simulation simulation(spec);
  for (int i = 0; i < 24; ++i) simulation.Step();
  std::printf("wheels: %zu, mass %.3f kg\n", simulation.vehicle().wheels().size(),
              simulation.vehicle().mass());
  autoscan::trial::TrialSpec trial;
  trial.world = argv[1];
  trial.budget = {autoscan::trial::BudgetKind::kDistance, 12.0};
  trial.threads = 1;
  const autoscan::trial::TrialResult r = autoscan::trial::RunTrial(trial);
  std::printf("trial: %s after %.1f s, %.1f m, %zu map points, %ld revolutions (%s)\n",
              autoscan::trial::TrialStatusName(r.status), r.sim_time_s, r.distance_m,
              r.map.points.size(), r.revolutions, autoscan::core::VersionString().c_str());
  const Eigen::Vector3f blue = autoscan::render::Colormap(0.0f);
  std::printf("lookahead at 1 m/s: %.2f m; colormap(0) blue %.2f\n",
              autoscan::planner::LookaheadDistance(1.0, {}), blue.z());
  return autoscan::trial::EndedNormally(r.status) && r.distance_m > 1.0 ? 0 : 1;
}

// Loads a world and its robot through an installed autoscan and prints what it found.
#include <autoscan/sim/simulation.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const autoscan::sim::WorldSpec spec = autoscan::sim::LoadWorldSpec(argv[1]);
  autoscan::sim::Simulation simulation(spec);
  for (int i = 0; i < 24; ++i) simulation.Step();
  std::printf("wheels: %zu, mass %.3f kg\n", simulation.vehicle().wheels().size(),
              simulation.vehicle().mass());
  return 0;
}

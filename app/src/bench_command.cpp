// `autoscan bench`: the benchmarks, one subcommand each.

#include "command.h"

namespace autoscan::app {

void AddBenchCommand(CLI::App& app, Commands& commands) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  AddBenchPhysicsCommand(*bench, commands);
  AddBenchPlannerCommand(*bench, commands);
  AddBenchTrialsCommand(*bench, commands);
  AddBenchLidarCommand(*bench, commands);
  AddBenchRenderCommand(*bench, commands);
}

}  // namespace autoscan::app

// `autoscan bench`: the benchmarks, one subcommand each.

#include "command.h"

namespace autoscan::app {

void AddBenchCommand(CLI::App& app, Commands& commands) {
  CLI::App* bench = Subcommand(app, "bench", "Benchmarks");
  NeedsSubcommand(*bench);
  AddBenchPhysicsCommand(*bench, commands);
  AddBenchPlannerCommand(*bench, commands);
  AddBenchTrialsCommand(*bench, commands);
  AddBenchCompareCommand(*bench, commands);
  AddBenchSoakCommand(*bench, commands);
  AddBenchLidarCommand(*bench, commands);
  AddBenchRenderCommand(*bench, commands);
}

}  // namespace autoscan::app

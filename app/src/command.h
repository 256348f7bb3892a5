#pragma once
// The autoscan command line: one file per subcommand, each adding itself with AddXCommand. A
// subcommand's run function returns the exit code; it throws core::InputError for bad input,
// which main() turns into one line on stderr and exit code 2 (every other error: exit code 1).

#include <functional>
#include <vector>

#include "flags.h"
#include "interrupts.h"

namespace autoscan::app {

/// Exit codes of every subcommand.
constexpr int kExitDone = 0;
constexpr int kExitFailure = 1;     // an internal failure
constexpr int kExitBadInput = 2;    // a file, a flag, a world the robot cannot spawn in
constexpr int kExitEndedEarly = 3;  // the run ended early (flipped, Ctrl-C): outputs written

/// A parsed subcommand and what runs it. `run` may take the interrupts' stop token.
struct Command {
  CLI::App* cli = nullptr;
  std::function<int(Interrupts& interrupts)> run;
};
using Commands = std::vector<Command>;

void AddRunCommand(CLI::App& app, Commands& commands);
void AddDriveCommand(CLI::App& app, Commands& commands);
void AddTrackCommand(CLI::App& app, Commands& commands);
void AddTuneCommand(CLI::App& app, Commands& commands);
void AddScanCommand(CLI::App& app, Commands& commands);
void AddCloudCommand(CLI::App& app, Commands& commands);
void AddRenderCommand(CLI::App& app, Commands& commands);
void AddWorldCommand(CLI::App& app, Commands& commands);
void AddWorldImportCommand(CLI::App& world, Commands& commands);
void AddParamsCommand(CLI::App& app, Commands& commands);
void AddCalibrateCommand(CLI::App& app, Commands& commands);
void AddMeshCommand(CLI::App& app, Commands& commands);
/// `experiment` and its subcommands: run.
void AddExperimentCommand(CLI::App& app, Commands& commands);
/// `bench` and its subcommands: physics, lidar, render, planner, trials.
void AddBenchCommand(CLI::App& app, Commands& commands);
void AddBenchPhysicsCommand(CLI::App& bench, Commands& commands);
void AddBenchLidarCommand(CLI::App& bench, Commands& commands);
void AddBenchRenderCommand(CLI::App& bench, Commands& commands);
void AddBenchPlannerCommand(CLI::App& bench, Commands& commands);
void AddBenchTrialsCommand(CLI::App& bench, Commands& commands);
void AddBenchCompareCommand(CLI::App& bench, Commands& commands);
void AddBenchSoakCommand(CLI::App& bench, Commands& commands);

}  // namespace autoscan::app

// The autoscan command: closed-loop trials, scripted drives, path tracking, world checks, planner
// stages on clouds, snapshots, benchmarks and mesh tools. Each subcommand lives in a file of its
// own (command.h); this file parses, runs the one chosen, and turns its errors into exit codes,
// the one place that does.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "autoscan/core/errors.h"
#include "autoscan/core/version.h"
#include "command.h"

int main(int argc, char** argv) {
  using namespace autoscan::app;
  Interrupts interrupts;  // first: before any other thread exists
  CLI::App app{"autoscan: a testbed for autonomous outdoor LiDAR scanning (Husky, Bullet, URDF)"};
  app.set_version_flag("--version", autoscan::core::VersionString());
  app.require_subcommand(1);
  app.get_formatter()->column_width(34);
  Commands commands;
  AddRunCommand(app, commands);
  AddDriveCommand(app, commands);
  AddTrackCommand(app, commands);
  AddTuneCommand(app, commands);
  AddWorldCommand(app, commands);
  AddBenchCommand(app, commands);
  AddExperimentCommand(app, commands);
  AddScanCommand(app, commands);
  AddCloudCommand(app, commands);
  AddRenderCommand(app, commands);
  AddParamsCommand(app, commands);
  AddCalibrateCommand(app, commands);
  AddMeshCommand(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::fprintf(stderr, "autoscan: error: %s (see autoscan --help)\n", e.what());
    return kExitBadInput;
  }
  for (const Command& command : commands) {
    if (!command.cli->parsed()) continue;
    try {
      return command.run(interrupts);
    } catch (const autoscan::core::InputError& e) {
      std::fflush(stdout);
      std::fprintf(stderr, "autoscan: error: %s\n", e.what());
      return kExitBadInput;
    } catch (const std::exception& e) {
      std::fflush(stdout);
      std::fprintf(stderr, "autoscan: failed: %s\n", e.what());
      return kExitFailure;
    }
  }
  return kExitFailure;
}

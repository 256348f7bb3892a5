#pragma once
// Running another program (sbatch, squeue) and reading what it prints; this program's path.

#include <string>
#include <vector>

namespace autoscan::app {

struct CommandOutput {
  int code = -1;       // its exit code; -1: it could not start or was killed by a signal
  std::string output;  // stdout and stderr together
};

/// Runs argv[0] (found on PATH) with the arguments, no shell between, and waits for it.
CommandOutput RunProgram(const std::vector<std::string>& argv);

/// This program's own file (/proc/self/exe), for a script or a job that calls autoscan again;
/// throws core::Error when it cannot be read.
std::string ThisProgram();

}  // namespace autoscan::app

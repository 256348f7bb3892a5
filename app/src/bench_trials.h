#pragma once
// `autoscan bench trials`: the benchmark suite, every scene over several seeds, as one table.

#include <string>
#include <vector>

#include "trial.h"

namespace autoscan::app {

struct BenchTrialsOptions {
  std::vector<std::string> worlds;        // default: every worlds/bench/*.yaml, sorted
  int seeds = 3;                          // seeds 1..N (drawn spawns)
  std::string out = "runs/bench-trials";  // trial folders, table.csv and table.md
  bool force = false;                     // replace earlier trial folders
  TrialBudget budget;
  TrialParams params;
  int threads = 0;
  bool quiet = false;
};

/// Runs the suite; prints the Markdown table and writes table.csv and table.md into `out`.
/// Returns 0 when every trial ended normally, 3 otherwise.
int RunBenchTrials(const BenchTrialsOptions& options);

}  // namespace autoscan::app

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
  int threads = 0;  // ray-casting threads per trial (0: the cores shared out among the jobs)
  int jobs = 1;     // trials at once, each in a process of its own
  bool quiet = false;
};

/// Runs the suite, `jobs` trials at a time (forked worker processes: each trial's World, Bullet
/// and caches are its own); prints the Markdown table, in scene and seed order whatever order the
/// trials end in, and writes table.csv and table.md into `out`. Returns 0 when every trial ended
/// normally, 3 otherwise. Throws InputError when a trial could not run (its error is printed).
int RunBenchTrials(const BenchTrialsOptions& options);

}  // namespace autoscan::app

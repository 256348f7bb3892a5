#pragma once
// `autoscan bench trials`: the benchmark suite, every scene over several seeds, as one table.

#include <string>
#include <vector>

#include "trial.h"

namespace autoscan::app {

/// The suite's targets, as the summary checks them per scene: every seed's trial at least this
/// coverage [%] of the ground truth's drivable cells with no collision, and the seeds' median
/// real-time factor (wall time without video) at least this.
constexpr double kSuiteCoverageTarget = 90.0;
constexpr double kSuiteRealTimeTarget = 5.0;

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
/// trials end in, and a summary per scene against the targets above, and writes them into `out`
/// as table.csv, table.md, summary.csv and summary.md. Returns 0 when every trial ended
/// normally, 3 otherwise. Throws InputError when a trial could not run (its error is printed).
int RunBenchTrials(const BenchTrialsOptions& options);

}  // namespace autoscan::app

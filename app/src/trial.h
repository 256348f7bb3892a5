#pragma once
// The closed-loop scanning trial (`autoscan run`): physics, LiDAR, the paper's planner and the
// pure-pursuit tracker on one simulated clock, under a budget, writing one trial folder.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "trial_params.h"
#include "trial_recorder.h"

namespace autoscan::app {

enum class BudgetKind { kDistance, kTime, kEnergy };

struct TrialBudget {
  BudgetKind kind = BudgetKind::kTime;
  double value = 600.0;  // [m], [s] or [Wh]
};

struct TrialOptions {
  std::string world;
  std::string planner = "paper";
  std::uint64_t seed = 0;  // 0: the world's spawn and sensor seed; N: a drawn spawn, seed + N
  TrialBudget budget;
  std::string out;     // the trial folder
  bool force = false;  // replace an existing trial folder
  TrialParams params;
  int threads = 0;  // ray-casting threads, 0: every core
  bool quiet = false;
  RecorderOptions recorder;  // video and snapshots (recorder.video empty and no snapshots: none)
};

/// Runs one trial into `options.out` and returns its metrics.json. Throws core::InputError for
/// bad input before anything is written.
nlohmann::json RunTrial(const TrialOptions& options);

/// `autoscan run`: RunTrial plus the summary line; exit code 0 when the trial ended as the
/// paper's loop ends (no sites left, or the budget), 3 otherwise.
int RunRunCommand(const TrialOptions& options);

/// The folder name a trial's status maps to an exit code with.
bool TrialEndedNormally(const std::string& status);

}  // namespace autoscan::app

#pragma once
// The command-line flags of `autoscan run` and `autoscan bench trials`.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bench_trials.h"
#include "trial.h"

namespace autoscan::app {

/// The budget and --param flags shared by both commands, turned into options after parsing.
struct TrialFlags {
  std::vector<std::string> params;
  std::optional<double> budget_m, budget_s, budget_wh;
  /// Applies the flags (throws core::InputError for a bad --param or budget).
  void ApplyTo(TrialBudget& budget, TrialParams& trial_params) const;
};

struct RunCli {
  TrialOptions trial;
  TrialFlags flags;
  bool no_overlay = false;
  CLI::App* command = nullptr;
};
void AddRunCommand(CLI::App& app, RunCli& cli);
/// Runs the parsed `autoscan run`.
int RunRunCli(RunCli& cli);

struct BenchTrialsCli {
  BenchTrialsOptions bench;
  TrialFlags flags;
  CLI::App* command = nullptr;
};
void AddBenchTrialsCommand(CLI::App& bench, BenchTrialsCli& cli);
int RunBenchTrialsCli(BenchTrialsCli& cli);

}  // namespace autoscan::app

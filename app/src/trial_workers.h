#pragma once
// Trials run in worker processes of their own, a few at once: `bench trials` and `experiment run`.

#include <cstddef>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "autoscan/trial/tracking.h"
#include "autoscan/trial/trial.h"
#include "interrupts.h"

namespace autoscan::app {

/// Prints trial::TimeCapWarning's line on stderr as "WHO: warning: ...", when it has one: every
/// command that runs a trial says so where a time limit made its results the machine's.
void PrintTimeCapWarning(const std::string& who, const trial::TrialResult& r);

struct TrialJob {
  trial::TrialSpec spec;
  std::string out;         // its trial folder
  std::string error_file;  // where a failure's one-line message is written (empty: stderr only)
  /// Set: a tracking run (autoscan track) instead of the trial.
  std::optional<trial::TrackingSpec> tracking;
};

struct TrialJobEvents {
  std::function<void(std::size_t job)> started;
  /// `ok`: the worker wrote the trial folder (whatever the trial's status).
  std::function<void(std::size_t job, bool ok)> ended;
};

/// Runs one job here: 0 once its folder is written, 2 on an input error, 1 on anything else
/// (the message on stderr and in its error file).
int RunTrialJob(const TrialJob& job, bool force, std::stop_token stop);

/// Runs the jobs in order, at most `jobs` at once, each in a forked process that writes its
/// trial folder (RunTrialToFolder with `force`). A Ctrl-C reaches the workers (their trials end
/// "interrupted", folders whole) and no new job starts after it. Returns how many jobs started.
std::size_t RunTrialJobs(const std::vector<TrialJob>& all, int jobs, bool force,
                         Interrupts& interrupts, const TrialJobEvents& events);

}  // namespace autoscan::app

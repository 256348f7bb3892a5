#pragma once
// An experiment's pending trials as one Slurm job array: the batch script and the task list
// kept in OUT/slurm/, submitted with sbatch, followed with squeue; each array task runs
// `autoscan experiment task` for one trial.

#include <filesystem>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "autoscan/trial/experiment.h"

namespace autoscan::app {

struct SlurmOptions {
  bool use = false;
  std::string partition;                  // --partition, empty: the cluster's default
  std::string time_limit;                 // --time per task, empty: the partition's
  int throttle = 0;                       // tasks at once ("%N" of --array), 0: no limit
  std::vector<std::string> sbatch_lines;  // more "#SBATCH ..." options, as given
  bool no_wait = false;                   // return once submitted
};

/// Writes OUT/slurm/tasks.txt (the trials' ids, one per array index) and OUT/slurm/array.sh, and
/// submits it. Returns the job id, also kept in OUT/slurm/job. Throws core::InputError when sbatch
/// is missing or refuses.
std::string SubmitArray(const std::filesystem::path& out, const trial::Experiment& e,
                        const std::vector<std::size_t>& trials, int threads, const SlurmOptions& o);

/// Whether the job has no task left in squeue's list. Throws core::Error when squeue fails.
bool ArrayGone(const std::string& job);
/// The job OUT/slurm/job names when it still has tasks queued or running, else "".
std::string QueuedArray(const std::filesystem::path& out);

/// Polls squeue once a second until the job has no task left (true) or `stop` is requested
/// (false), calling `poll` after each look.
bool FollowArray(const std::string& job, std::stop_token stop, const std::function<void()>& poll);

/// `autoscan experiment task`: array task `index` of OUT/slurm/tasks.txt. Exit code as a local
/// worker's (0 also when the trial's folder is already there).
int RunArrayTask(const std::string& spec, const std::filesystem::path& out, int index, int threads,
                 std::stop_token stop);

}  // namespace autoscan::app

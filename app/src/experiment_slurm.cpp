#include "experiment_slurm.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "experiment_folder.h"
#include "subprocess.h"
#include "trial_workers.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

// A word for bash: single-quoted, each ' as '\''.
std::string Quoted(const std::string& word) {
  std::string q = "'";
  for (const char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string BatchScript(const fs::path& out, const trial::Experiment& e, std::size_t tasks,
                        int threads, const SlurmOptions& o) {
  const fs::path dir = fs::absolute(out).lexically_normal();
  std::string array = "0-" + std::to_string(tasks - 1);
  if (o.throttle > 0) array += "%" + std::to_string(o.throttle);
  std::string s = "#!/bin/bash\n";
  s += "# autoscan experiment " + e.name + ": " + std::to_string(tasks) +
       " trials, one array task each (written by `autoscan experiment run --slurm`; submit it\n"
       "# again with `sbatch` to finish what is missing: a task whose trial is done exits at "
       "once).\n";
  s += "#SBATCH --job-name=autoscan-" + e.name + "\n";
  s += "#SBATCH --array=" + array + "\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(threads) + "\n";
  s += "#SBATCH --output=" + (dir / "slurm" / "task-%a.out").string() + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time_limit.empty()) s += "#SBATCH --time=" + o.time_limit + "\n";
  for (const std::string& line : o.sbatch_lines) s += "#SBATCH " + line + "\n";
  s += "exec " + Quoted(ThisProgram()) + " experiment task " +
       Quoted(fs::absolute(e.file).lexically_normal().string()) + " --out " + Quoted(dir.string()) +
       " --index \"$SLURM_ARRAY_TASK_ID\" --threads " + std::to_string(threads) + "\n";
  return s;
}

// Sleeps `seconds` in short steps, waking early on a stop request.
void Nap(double seconds, const std::stop_token& stop) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!stop.stop_requested() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace

std::string SubmitArray(const fs::path& out, const trial::Experiment& e,
                        const std::vector<std::size_t>& trials, int threads,
                        const SlurmOptions& o) {
  const fs::path slurm = out / "slurm";
  fs::create_directories(slurm);
  std::string list;
  for (const std::size_t k : trials) list += e.trials[k].id + "\n";
  core::WriteFileAtomically((slurm / "tasks.txt").string(), list);
  const fs::path script = slurm / "array.sh";
  core::WriteFileAtomically(script.string(), BatchScript(out, e, trials.size(), threads, o));
  const CommandOutput r = RunProgram({"sbatch", "--parsable", script.string()});
  std::string job = r.output;
  while (!job.empty() && (job.back() == '\n' || job.back() == ' ')) job.pop_back();
  if (r.code == 127) {
    throw core::InputError(
        "--slurm: sbatch not found: install Slurm's client commands (Debian: "
        "slurm-client) or run without --slurm");
  }
  if (r.code != 0 || job.empty()) {
    std::string why = r.output;
    for (char& c : why) c = c == '\n' ? ' ' : c;
    throw core::InputError("--slurm: sbatch refused " + script.string() + ": " + why);
  }
  // "JOBID" or "JOBID;CLUSTER".
  job = job.substr(0, job.find(';'));
  core::WriteFileAtomically((slurm / "job").string(), job + "\n");
  return job;
}

bool ArrayGone(const std::string& job) {
  const CommandOutput q = RunProgram({"squeue", "-h", "-j", job, "-o", "%T"});
  // A finished job leaves squeue's list; once purged, squeue calls its id invalid.
  const bool gone = q.code == 0 ? q.output.find_first_not_of(" \n") == std::string::npos
                                : q.output.find("Invalid job id") != std::string::npos;
  if (!gone && q.code != 0 && q.code != 1) {
    throw core::Error("squeue -j " + job + " failed: " + q.output);
  }
  return gone;
}

std::string QueuedArray(const fs::path& out) {
  std::ifstream in(out / "slurm" / "job");
  std::string job;
  if (!std::getline(in, job) || job.empty()) return "";
  return ArrayGone(job) ? "" : job;
}

bool FollowArray(const std::string& job, std::stop_token stop, const std::function<void()>& poll) {
  // sbatch --wait notices the end late (up to 30 s): squeue once a second instead.
  while (!stop.stop_requested()) {
    const bool gone = ArrayGone(job);
    poll();
    if (gone) return true;
    Nap(1.0, stop);
  }
  return false;
}

int RunArrayTask(const std::string& spec, const fs::path& out, int index, int threads,
                 std::stop_token stop) {
  const trial::Experiment e = trial::LoadExperiment(spec);
  std::ifstream list(out / "slurm" / "tasks.txt");
  std::string id;
  for (int k = 0; k <= index && std::getline(list, id); ++k) {
  }
  if (index < 0 || !list) {
    throw core::InputError((out / "slurm" / "tasks.txt").string() + ": no task " +
                           std::to_string(index));
  }
  for (const trial::ExperimentTrial& t : e.trials) {
    if (t.id != id) continue;
    const std::string dir = trial::ExperimentTrialDir(out.string(), t);
    if (StateOf(dir).metrics.is_object()) {
      std::printf("%s: done already\n", id.c_str());
      return 0;
    }
    const TrialJob job = JobFor(t, dir, threads, e.video_fps);
    std::error_code ec;
    fs::remove(job.error_file, ec);
    return RunTrialJob(job, false, std::move(stop));
  }
  throw core::InputError(spec + ": has no trial " + id +
                         " any more (the spec changed since it was submitted): run "
                         "`autoscan experiment run` again");
}

}  // namespace autoscan::app

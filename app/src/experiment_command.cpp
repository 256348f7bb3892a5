// `autoscan experiment run`: a spec's trials not yet done, in worker processes here or as a
// Slurm job array, with OUT/index.csv kept current as they end; `autoscan experiment task`: one
// array task (docs/experiments.md).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "autoscan/core/errors.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/trial/experiment.h"
#include "command.h"
#include "experiment_folder.h"
#include "experiment_slurm.h"
#include "report_script.h"
#include "subprocess.h"
#include "trial_workers.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

struct ExperimentRunOptions {
  std::string spec;
  std::string out;
  int jobs = 1;
  int threads = 0;  // overrides the spec's
  bool quiet = false;
  bool dry_run = false;
  SlurmOptions slurm;
};

struct ExperimentReportOptions {
  std::string dir;
  std::string out;  // default: DIR/report
};

struct ExperimentTaskOptions {
  std::string spec;
  std::string out;
  int index = 0;
  int threads = 1;
};

// The trials still to run and the index's states; prints progress as they end.
class Sweep {
 public:
  Sweep(const trial::Experiment& e, fs::path out, int threads, bool quiet)
      : e_(e), out_(std::move(out)), quiet_(quiet), start_(std::chrono::steady_clock::now()) {
    for (std::size_t k = 0; k < e.trials.size(); ++k) {
      const std::string dir = trial::ExperimentTrialDir(out_.string(), e.trials[k]);
      states_.push_back(StateOf(dir));
      if (states_.back().metrics.is_object()) continue;
      std::error_code ec;
      fs::remove(dir + ".error", ec);  // tried again
      states_.back() = TrialState{};
      todo_.push_back(k);
      jobs_.push_back(JobFor(e.trials[k], dir, threads, e.video_fps));
    }
    WriteIndex(out_, e_, states_);
  }

  const std::vector<std::size_t>& todo() const { return todo_; }
  const std::vector<TrialJob>& jobs() const { return jobs_; }
  std::size_t skipped() const { return e_.trials.size() - todo_.size(); }

  /// Job `j` (of todo) ended; `ok`: its process says it wrote the folder.
  void Ended(std::size_t j, bool ok, const std::string& lost_reason) {
    const std::size_t k = todo_[j];
    states_[k] = StateOf(jobs_[j].out);
    if (states_[k].status == "pending") {
      states_[k].status = "error";
      states_[k].reason = lost_reason;
    }
    ok = ok && states_[k].metrics.is_object();
    ++ended_;
    failed_ += ok ? 0 : 1;
    WriteIndex(out_, e_, states_);
    if (quiet_) return;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta =
        wall / static_cast<double>(ended_) * static_cast<double>(todo_.size() - ended_);
    const std::string left = ended_ < todo_.size() ? ", ETA " + Duration(eta) : "";
    std::fprintf(stderr, "experiment %s: %zu/%zu done, %zu failed%s: %s %s\n", e_.name.c_str(),
                 skipped() + ended_, e_.trials.size(), failed_, left.c_str(),
                 e_.trials[k].id.c_str(), states_[k].status.c_str());
  }

  /// On Slurm: the jobs whose folder or error file appeared since the last look.
  void Look(bool finished) {
    seen_.resize(jobs_.size(), false);
    for (std::size_t j = 0; j < jobs_.size(); ++j) {
      if (seen_[j]) continue;
      const TrialState s = StateOf(jobs_[j].out);
      if (s.status == "pending" && !finished) continue;
      seen_[j] = true;
      Ended(j, s.metrics.is_object(),
            "the Slurm task ended without writing its folder (see slurm/task-" + std::to_string(j) +
                ".out)");
    }
  }

  /// The closing line; the exit code.
  int Finish(const std::string& unfinished) {
    WriteIndex(out_, e_, states_);
    const std::size_t missing = todo_.size() - ended_;
    std::printf("%s: %zu of %zu trials done, %zu failed, %zu not run; %s\n", e_.name.c_str(),
                skipped() + ended_ - failed_, e_.trials.size(), failed_, missing,
                (out_ / "index.csv").c_str());
    if (missing > 0 && !unfinished.empty()) {
      std::fprintf(stderr, "experiment %s: %s\n", e_.name.c_str(), unfinished.c_str());
    }
    return failed_ > 0 || missing > 0 ? kExitEndedEarly : kExitDone;
  }

 private:
  const trial::Experiment& e_;
  fs::path out_;
  bool quiet_;
  std::chrono::steady_clock::time_point start_;
  std::vector<TrialState> states_;
  std::vector<std::size_t> todo_;
  std::vector<TrialJob> jobs_;
  std::vector<bool> seen_;
  std::size_t ended_ = 0, failed_ = 0;
};

int RunHere(Sweep& sweep, const ExperimentRunOptions& o, Interrupts& interrupts) {
  TrialJobEvents events;
  events.ended = [&](std::size_t j, bool ok) {
    sweep.Ended(j, ok, "the worker ended without a message (killed?)");
  };
  RunTrialJobs(sweep.jobs(), o.jobs, false, interrupts, events);
  return sweep.Finish("interrupted; run it again to finish the rest");
}

int RunOnSlurm(Sweep& sweep, const trial::Experiment& e, const ExperimentRunOptions& o, int threads,
               Interrupts& interrupts) {
  if (sweep.todo().empty()) return sweep.Finish("");
  // An array submitted before is still queued or running: its tasks read slurm/tasks.txt, so
  // submitting again would rewrite their list under them and run trials twice. Follow it.
  std::string job = QueuedArray(o.out);
  if (!job.empty()) {
    std::printf(
        "%s: Slurm job %s from an earlier submission is still in the queue: following it, "
        "not submitting again\n",
        e.name.c_str(), job.c_str());
  } else {
    job = SubmitArray(o.out, e, sweep.todo(), threads, o.slurm);
    std::printf("%s: submitted %zu trial%s as Slurm job %s (%s)\n", e.name.c_str(),
                sweep.todo().size(), sweep.todo().size() == 1 ? "" : "s", job.c_str(),
                (fs::path(o.out) / "slurm/array.sh").c_str());
  }
  std::fflush(stdout);
  const std::string later = "Slurm job " + job + " goes on: `squeue -j " + job +
                            "` follows it, `scancel " + job +
                            "` cancels it; run this again afterwards to update index.csv";
  if (o.slurm.no_wait) {
    std::printf("%s\n", later.c_str());
    return kExitDone;
  }
  const bool finished = FollowArray(job, interrupts.Token(), [&] { sweep.Look(false); });
  if (finished) sweep.Look(true);
  return sweep.Finish(later);
}

// --dry-run: the trials, and which are done in OUT already; nothing written.
int ListTrials(const trial::Experiment& e, const fs::path& out) {
  std::size_t done = 0;
  for (const trial::ExperimentTrial& t : e.trials) {
    const bool there = StateOf(trial::ExperimentTrialDir(out.string(), t)).metrics.is_object();
    done += there ? 1 : 0;
    std::printf("%s  %s  %s\n", there ? "done   " : "to run ", t.id.c_str(),
                t.settings.empty() ? "(defaults)" : t.settings.c_str());
  }
  std::printf("%s: %zu trials, %zu done, %zu to run\n", e.name.c_str(), e.trials.size(), done,
              e.trials.size() - done);
  return kExitDone;
}

int RunExperiment(const ExperimentRunOptions& o, Interrupts& interrupts) {
  const trial::Experiment e = trial::LoadExperiment(o.spec);
  const fs::path out(o.out);
  if (o.dry_run) return ListTrials(e, out);
  PrepareExperimentFolder(out, e);
  // Threads per trial: given, else the spec's, else the cores shared out (one per Slurm task).
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int shared = o.slurm.use ? 1 : std::max(1, cores / o.jobs);
  const int threads = o.threads > 0 ? o.threads : e.threads > 0 ? e.threads : shared;
  Sweep sweep(e, out, threads, o.quiet);
  if (!o.quiet) {
    std::fprintf(
        stderr, "experiment %s: %zu trials, %zu done already, %zu to run%s\n", e.name.c_str(),
        e.trials.size(), sweep.skipped(), sweep.todo().size(),
        o.slurm.use ? " on Slurm" : (" here, " + std::to_string(o.jobs) + " at once").c_str());
  }
  if (o.slurm.use) return RunOnSlurm(sweep, e, o, threads, interrupts);
  return RunHere(sweep, o, interrupts);
}

void AddRunSubcommand(CLI::App& experiment, Commands& commands) {
  auto o = std::make_shared<ExperimentRunOptions>();
  CLI::App* run = Subcommand(
      experiment, "run",
      "Run every trial of SPEC not yet done into OUT/trials/<id>/ (here, a few at once, or as a "
      "Slurm job array) and keep OUT/index.csv current");
  Required(*run, "spec", o->spec, "Experiment spec (YAML; docs/experiments.md)");
  Required(*run, "--out", o->out, "Output folder (new, empty, or an experiment's to resume)");
  Bounded(*run, "--jobs", o->jobs, "Trials at once here, each in a process of its own", 1, 256);
  WithDefault(*run, "--threads", o->threads,
              "Ray-casting threads per trial (0: the spec's, else the cores shared out among the "
              "jobs; on Slurm 1), Slurm's CPUs per task");
  Flag(*run, "--quiet", o->quiet, "No per-trial lines on stderr");
  Flag(*run, "--dry-run", o->dry_run,
       "Check the spec and list its trials (done in OUT or to run); run and write nothing");
  SlurmOptions& s = o->slurm;
  Flag(*run, "--slurm", s.use, "Submit the trials as one Slurm job array (sbatch) instead");
  Optional(*run, "--partition", s.partition, "Slurm partition (default: the cluster's)");
  Optional(*run, "--time-limit", s.time_limit, "Slurm time limit per trial, e.g. 1:00:00");
  WithDefault(*run, "--throttle", s.throttle, "Array tasks at once on Slurm (0: no limit)");
  Repeated(*run, "--sbatch", s.sbatch_lines,
           "One more #SBATCH option for the batch script, e.g. --sbatch=--mem=4G (repeatable)");
  Flag(*run, "--no-wait", s.no_wait, "Return once submitted instead of following the job");
  commands.push_back({run, [o](Interrupts& i) {
                        if (!o->slurm.use &&
                            (!o->slurm.partition.empty() || !o->slurm.time_limit.empty() ||
                             o->slurm.throttle != 0 || !o->slurm.sbatch_lines.empty() ||
                             o->slurm.no_wait)) {
                          throw core::InputError(
                              "--partition, --time-limit, --throttle, --sbatch and --no-wait "
                              "are Slurm's: add --slurm");
                        }
                        return RunExperiment(*o, i);
                      }});
}

// The report is drawn by tools/experiment_report.py with matplotlib; a tracking run's top view by
// this program's renderer (`render --camera course`), which the script calls.
int Report(const ExperimentReportOptions& o) {
  std::vector<std::string> args = {o.dir, "--autoscan", ThisProgram()};
  if (!o.out.empty()) args.insert(args.end(), {"--out", o.out});
  std::fputs(RunReportScript("experiment_report.py", args).c_str(), stdout);
  return kExitDone;
}

void AddReportSubcommand(CLI::App& experiment, Commands& commands) {
  auto o = std::make_shared<ExperimentReportOptions>();
  CLI::App* report = Subcommand(
      experiment, "report",
      "An experiment's report: trials.csv, summary.csv, plots (PNG and SVG), index.html and "
      "report.md in DIR/report");
  Required(*report, "dir", o->dir, "The experiment's output folder");
  Optional(*report, "--out", o->out, "The report's folder (default: DIR/report)");
  commands.push_back({report, [o](Interrupts&) { return Report(*o); }});
}

void AddTaskSubcommand(CLI::App& experiment, Commands& commands) {
  auto o = std::make_shared<ExperimentTaskOptions>();
  CLI::App* task = Subcommand(
      experiment, "task",
      "One task of an experiment's Slurm job array (what OUT/slurm/array.sh runs): the trial on "
      "line INDEX of OUT/slurm/tasks.txt, unless its folder is there already");
  Required(*task, "spec", o->spec, "The experiment's spec");
  Required(*task, "--out", o->out, "The experiment's output folder");
  Required(*task, "--index", o->index, "Array task index (SLURM_ARRAY_TASK_ID)");
  WithDefault(*task, "--threads", o->threads, "Ray-casting threads");
  commands.push_back({task, [o](Interrupts& i) {
                        return RunArrayTask(o->spec, o->out, o->index, o->threads, i.Token());
                      }});
}

}  // namespace

void AddExperimentCommand(CLI::App& app, Commands& commands) {
  CLI::App* experiment = Subcommand(
      app, "experiment", "Sweeps of trials from one YAML spec, resumable (docs/experiments.md)");
  NeedsSubcommand(*experiment);
  AddRunSubcommand(*experiment, commands);
  AddReportSubcommand(*experiment, commands);
  AddTaskSubcommand(*experiment, commands);
}

}  // namespace autoscan::app

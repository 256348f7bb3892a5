// `autoscan tune`: a derivative-free search of a tracker's params over training courses.

#include <cstdio>
#include <memory>

#include "autoscan/trial/tuning.h"
#include "cli_args.h"
#include "command.h"
#include "report_script.h"

namespace autoscan::app {
namespace {

struct TuneOptions {
  std::string spec;
  std::string out;
  int jobs = 0;
  bool force = false;
  bool quiet = false;
};

std::string ParamsText(const trial::TuneSpec& spec, const std::vector<double>& x) {
  std::string text;
  for (std::size_t i = 0; i < x.size(); ++i) {
    char one[128];
    std::snprintf(one, sizeof one, "%s%s=%.4g", text.empty() ? "" : " ", spec.bounds[i].key.c_str(),
                  x[i]);
    text += one;
  }
  return text;
}

int Run(const TuneOptions& o, Interrupts& interrupts) {
  const trial::TuneSpec spec = trial::LoadTuneSpec(o.spec);
  trial::TuneProgress progress;
  if (!o.quiet) {
    std::fprintf(stderr,
                 "autoscan tune: %s, %s on %zu training and %zu held-out courses, at most %d "
                 "evaluations\n",
                 spec.tracker.c_str(), spec.algorithm.c_str(), spec.training.size(),
                 spec.held_out.size(), spec.evaluations);
    progress = [&spec](const trial::TuneEvaluation& e, const trial::TuneEvaluation& best) {
      std::fprintf(stderr,
                   "autoscan tune: evaluation %3d/%d  objective %.4f  best %.4f (#%d)  %s%s\n",
                   e.index, spec.evaluations, e.objective, best.objective, best.index,
                   ParamsText(spec, e.x).c_str(), e.index == 0 ? " (the defaults)" : "");
    };
  }
  const auto plots = [](const std::string& staged) { RunReportScript("tune_report.py", {staged}); };
  const trial::TuneResult r =
      trial::RunTuneToFolder(spec, o.out, o.force, o.jobs, progress, interrupts.Token(), plots);
  if (!o.quiet) {
    const trial::TuneEvaluation& best = r.history[r.best];
    std::fprintf(stderr,
                 "autoscan tune: %s after %zu evaluations: training objective %.4f -> %.4f; %s "
                 "-> %s/best.yaml\n",
                 r.stop_reason.c_str(), r.history.size() - 1,
                 spec.objective.Cost(r.default_training), best.objective,
                 ParamsText(spec, best.x).c_str(), o.out.c_str());
    if (!r.best_held_out.empty()) {
      std::fprintf(stderr, "autoscan tune: held-out objective %.4f -> %.4f\n",
                   spec.objective.Cost(r.default_held_out), spec.objective.Cost(r.best_held_out));
    }
  }
  return r.interrupted ? kExitEndedEarly : kExitDone;
}

}  // namespace

void AddTuneCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = Subcommand(app, "tune",
                             "Search a path tracker's params for the lowest cost over a spec's "
                             "training courses, with NLopt (docs/tuning.md)");
  Required(*cmd, "spec", o->spec, "Tuning spec YAML (docs/tuning.md)");
  Required(*cmd, "--out", o->out,
           "Output folder: best.yaml (for --tracker-params), evaluations.csv, courses.csv, "
           "report.md, summary.json, plots");
  WithDefault(*cmd, "--jobs", o->jobs,
              "Courses run at once within an evaluation (0: every core); results do not depend "
              "on it");
  Flag(*cmd, "--force", o->force, "Replace a non-empty output folder");
  Flag(*cmd, "--quiet", o->quiet, "No progress lines on stderr");
  commands.push_back({cmd, [o](Interrupts& i) { return Run(*o, i); }});
}

}  // namespace autoscan::app

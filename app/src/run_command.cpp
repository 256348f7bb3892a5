// `autoscan run`: one closed-loop scanning trial into a trial folder, or the replay of one.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "autoscan/core/errors.h"
#include "autoscan/trial/tracker_settings.h"
#include "autoscan/trial/trial_folder.h"
#include "cli_args.h"
#include "command.h"
#include "trial_workers.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

struct RunOptions {
  trial::TrialSpec spec;
  std::vector<std::string> params;
  BudgetFlags budget;
  bool no_overlay = false;
  std::string out;
  bool force = false;
  bool quiet = false;
  std::string from;  // a trial folder to replay
  std::string localization = "truth";
  std::string tracker_params;  // a settings file (tracker_settings.h)
};

// The flags that say what the trial is: a replay takes them all from the stored spec.
const std::vector<std::string> kSpecFlags = {"world",   "--planner",      "--tracker",
                                             "--robot", "--sensor",       "--seed",
                                             "--param", "--localization", "--tracker-params"};

void PrintProgress(const trial::TrialProgress& p) {
  std::fprintf(stderr,
               "autoscan run: t %5.0f s  coverage %5.1f %%  distance %6.1f m  budget %.1f/%.0f %s  "
               "planner %.0f ms  %.1fx real time\n",
               p.t, 100 * p.coverage, p.distance_m, p.budget_used, p.budget_limit, p.budget_unit,
               p.planner_median_ms, p.real_time_factor);
}

void PrintSummary(const trial::TrialResult& r, const std::string& out) {
  std::fprintf(stderr,
               "autoscan run: %s (%s) after %.0f s: coverage %.1f %% (IoU %.3f), %.1f m, "
               "%.2f Wh, %ld collisions, %.1fx real time -> %s\n",
               trial::TrialStatusName(r.status), r.reason.c_str(), r.sim_time_s, 100 * r.coverage,
               r.iou, r.distance_m, r.total_energy_wh, r.collisions, r.compute.real_time_factor,
               out.c_str());
}

// The spec to run: the stored one of a replay (with this run's recording and threads), or the
// one the flags give.
trial::TrialSpec SpecOf(const RunOptions& o, const CLI::App& cmd) {
  if (o.from.empty()) {
    if (o.spec.world.empty()) throw core::InputError("run: give a WORLD file (or --from TRIALDIR)");
    trial::TrialSpec spec = o.spec;
    std::vector<std::string> assignments = o.params;
    if (Given(cmd, "--localization")) assignments.push_back("localization.mode=" + o.localization);
    spec.params = ParseParams(assignments);
    if (!o.tracker_params.empty()) {
      trial::ApplyTrackerSettings(o.tracker_params, Given(cmd, "--tracker"), spec.tracker,
                                  spec.params);
    }
    spec.budget = o.budget.Resolve();
    spec.recorder.overlay = !o.no_overlay;
    return spec;
  }
  for (const std::string& flag : kSpecFlags) {
    if (Given(cmd, flag)) {
      throw core::InputError("--from " + o.from + " replays the stored spec: " + flag +
                             " cannot change it (run the trial anew instead)");
    }
  }
  if (o.budget.Given()) {
    throw core::InputError("--from " + o.from +
                           " replays the stored spec: the budget cannot change it");
  }
  trial::TrialSpec spec = trial::ReadTrialSpec(o.from);
  spec.recorder = o.spec.recorder;
  spec.recorder.overlay = !o.no_overlay;
  spec.threads = o.spec.threads;
  return spec;
}

std::string OutOf(const RunOptions& o, const trial::TrialSpec& spec) {
  if (!o.out.empty()) return o.out;
  if (!o.from.empty()) {
    std::string from = o.from;
    while (from.size() > 1 && from.back() == '/') from.pop_back();
    return from + "-replay";
  }
  return "runs/" + fs::path(spec.world).stem().string() + "-seed" + std::to_string(spec.seed);
}

int Run(const RunOptions& o, const CLI::App& cmd, Interrupts& interrupts) {
  const trial::TrialSpec spec = SpecOf(o, cmd);
  const std::string out = OutOf(o, spec);
  trial::TrialHooks hooks;
  if (!o.quiet) hooks.progress = PrintProgress;
  hooks.stop = interrupts.Token();
  const trial::TrialResult r = trial::RunTrialToFolder(spec, out, o.force, hooks);
  if (!o.quiet) PrintSummary(r, out);
  PrintTimeCapWarning("autoscan run", r);
  return trial::EndedNormally(r.status) ? kExitDone : kExitEndedEarly;
}

}  // namespace

void AddRunCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = Subcommand(
      app, "run",
      "A closed-loop scanning trial: a planner and a tracker drive the Husky under a budget; "
      "writes a trial folder (docs/trial.md)");
  trial::TrialSpec& s = o->spec;
  Optional(*cmd, "world", s.world, "World YAML file (worlds/README.md)");
  Optional(*cmd, "--from", o->from,
           "Replay the trial folder's spec.json, bit for bit (only --out, --force, the "
           "recording flags, --threads and --quiet may be given with it)");
  WithDefault(*cmd, "--planner", s.planner, "Scanning planner (listed below)");
  WithDefault(*cmd, "--tracker", s.tracker, "Path tracker (listed below)");
  Optional(*cmd, "--tracker-params", o->tracker_params,
           "A tracker and its params from a YAML file (what `autoscan tune` writes); --param "
           "wins over it");
  Optional(*cmd, "--robot", s.robot, "URDF file instead of the world's robot");
  Optional(*cmd, "--sensor", s.sensor,
           "Sensor preset (pandar40p, vlp16, paper) or spec file instead of the world's");
  WithDefault(*cmd, "--seed", s.seed,
              "0: the world's spawn; N > 0: a spawn drawn from the drivable ground, and the "
              "sensor's noise seed + N");
  Optional(*cmd, "--out", o->out,
           "Trial folder (default: runs/WORLD-seedN; with --from: TRIALDIR-replay)");
  Flag(*cmd, "--force,--overwrite", o->force,
       "Replace an existing trial folder (--overwrite: the old name)");
  WithDefault(*cmd, "--threads", s.threads,
              "Ray-casting and planner threads (0: every core); results do not depend on it");
  Flag(*cmd, "--quiet", o->quiet, "No progress lines on stderr");
  AddRecorderFlags(*cmd, s.recorder, o->no_overlay);
  o->budget.Add(*cmd);
  AddParamOption(*cmd, o->params);
  AddLocalizationOption(*cmd, o->localization);
  Footer(*cmd, TrialHelpFooter(s.planner, s.tracker));
  commands.push_back({cmd, [o, cmd](Interrupts& i) { return Run(*o, *cmd, i); }});
}

}  // namespace autoscan::app

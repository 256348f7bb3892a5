#include "run_cli.h"

#include <filesystem>

#include "autoscan/sim/errors.h"
#include "trial_budget.h"

namespace autoscan::app {

void TrialFlags::ApplyTo(TrialBudget& budget, TrialParams& trial_params) const {
  for (const std::string& p : params) SetParam(trial_params, p);
  if (budget_m) budget = {BudgetKind::kDistance, *budget_m};
  if (budget_s) budget = {BudgetKind::kTime, *budget_s};
  if (budget_wh) budget = {BudgetKind::kEnergy, *budget_wh};
  const BudgetMeter check(budget, trial_params.idle_power_w);  // throws for a bad value
  (void)check;
}

namespace {

void AddTrialFlags(CLI::App& cmd, TrialFlags& flags) {
  CLI::Option* m = cmd.add_option("--budget-m", flags.budget_m, "Distance budget [m]");
  CLI::Option* s =
      cmd.add_option("--budget-s", flags.budget_s, "Time budget [s] (the default: 600 s)");
  CLI::Option* wh =
      cmd.add_option("--budget-wh", flags.budget_wh,
                     "Energy budget [Wh]: wheel motors' mechanical energy plus energy.idle-power");
  m->excludes(s)->excludes(wh);
  s->excludes(wh);
  cmd.add_option("--param", flags.params, "key=value, repeatable; the keys are listed below")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd.footer("Params (--param key=value; key, default, meaning):\n" + ParamHelp());
}

}  // namespace

void AddRunCommand(CLI::App& app, RunCli& cli) {
  TrialOptions& t = cli.trial;
  CLI::App* cmd = app.add_subcommand(
      "run",
      "A closed-loop scanning trial: the paper's planner and pure pursuit drive the Husky under a "
      "budget; writes a trial folder");
  cli.command = cmd;
  cmd->add_option("world", t.world, "World YAML file")->required();
  cmd->add_option("--planner", t.planner, "Scanning planner: paper")->capture_default_str();
  cmd->add_option("--seed", t.seed,
                  "0: the world's spawn; N > 0: a spawn drawn from the drivable ground, and the "
                  "sensor's noise seed + N")
      ->capture_default_str();
  cmd->add_option("--out", t.out, "Trial folder (default: runs/WORLD-seedN)");
  cmd->add_flag("--force", t.force, "Replace an existing trial folder");
  cmd->add_option("--threads", t.threads,
                  "Ray-casting threads, also the planner's (GHPR, box counting, ground split, "
                  "TSP rows, path graph; 0: every core)")
      ->capture_default_str();
  cmd->add_flag("--quiet", t.quiet, "No progress lines on stderr");
  RecorderOptions& r = t.recorder;
  cmd->add_option("--video", r.video, "Also record an H.264 MP4 (EGL, off-screen)");
  cmd->add_option("--camera", r.camera, "Video camera: chase, top, orbit or fixed")
      ->capture_default_str();
  cmd->add_option("--fps", r.fps, "Video frames per simulated second")->capture_default_str();
  cmd->add_option("--width", r.width, "Video and snapshot width [px]")->capture_default_str();
  cmd->add_option("--height", r.height, "Video and snapshot height [px]")->capture_default_str();
  cmd->add_option("--snapshot-every", r.snapshot_every,
                  "PNG into snapshots/ every so many simulated seconds (0: none)")
      ->capture_default_str();
  cmd->add_option("--display-points", r.display_points, "Most scanned points drawn")
      ->capture_default_str();
  cmd->add_flag("--no-overlay", cli.no_overlay, "Leave out the text panel");
  AddTrialFlags(*cmd, cli.flags);
}

int RunRunCli(RunCli& cli) {
  TrialOptions& t = cli.trial;
  cli.flags.ApplyTo(t.budget, t.params);
  t.recorder.overlay = !cli.no_overlay;
  if (t.out.empty()) {
    t.out =
        "runs/" + std::filesystem::path(t.world).stem().string() + "-seed" + std::to_string(t.seed);
  }
  return RunRunCommand(t);
}

void AddBenchTrialsCommand(CLI::App& bench, BenchTrialsCli& cli) {
  BenchTrialsOptions& b = cli.bench;
  CLI::App* cmd = bench.add_subcommand(
      "trials",
      "The benchmark suite (worlds/bench) over seeds: one table of coverage, IoU, distance, "
      "curvature, collisions, planner ms and wall time, then a summary per scene against the "
      "suite's targets (90 % coverage and 0 collisions on every seed, a median of 5x real "
      "time), as CSV and Markdown");
  cli.command = cmd;
  cmd->add_option("--seeds", b.seeds, "Seeds 1..N per scene (drawn spawns)")->capture_default_str();
  cmd->add_option("--world", b.worlds, "Scenes to run instead of worlds/bench/*.yaml (repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--out", b.out, "Folder for the trial folders, table.csv/.md and summary.csv/.md")
      ->capture_default_str();
  cmd->add_flag("--force", b.force, "Replace earlier trial folders");
  cmd->add_option("--jobs", b.jobs, "Trials at once, each in a process of its own")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--threads", b.threads,
                  "Ray-casting threads per trial (0: the cores shared out among the jobs)")
      ->capture_default_str();
  cmd->add_flag("--quiet", b.quiet, "No per-trial lines on stderr");
  AddTrialFlags(*cmd, cli.flags);
}

int RunBenchTrialsCli(BenchTrialsCli& cli) {
  cli.flags.ApplyTo(cli.bench.budget, cli.bench.params);
  return RunBenchTrials(cli.bench);
}

}  // namespace autoscan::app

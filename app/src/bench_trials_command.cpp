// `autoscan bench trials`: the benchmark suite over seeds, as one table and a summary per scene.

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/statistics.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/trial/trial_folder.h"
#include "cli_args.h"
#include "command.h"
#include "table_text.h"
#include "trial_workers.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

/// The suite's targets, as the summary checks them per scene: every seed's trial at least this
/// coverage [%] of the ground truth's drivable cells with no collision, and the seeds' median
/// real-time factor (wall time without video) at least this.
constexpr double kSuiteCoverageTarget = 90.0;
constexpr double kSuiteRealTimeTarget = 5.0;

struct BenchTrialsOptions {
  std::vector<std::string> worlds;  // default: every worlds/bench/*.yaml, sorted
  int seeds = 3;                    // seeds first_seed.. first_seed + N - 1 (drawn spawns)
  int first_seed = 1;
  std::string out = "runs/bench-trials";  // trial folders, table.csv and table.md
  bool force = false;                     // replace earlier trial folders
  std::string planner = "paper";
  std::string tracker = "pure-pursuit";
  BudgetFlags budget;
  std::vector<std::string> params;
  int threads = 0;  // ray-casting threads per trial (0: the cores shared out among the jobs)
  int jobs = 1;     // trials at once, each in a process of its own
  bool quiet = false;
};

std::vector<std::string> SuiteWorlds() {
  std::vector<std::string> worlds;
  const fs::path dir = fs::path(sim::DataDir()) / "worlds" / "bench";
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".yaml") worlds.push_back(e.path().string());
  }
  std::sort(worlds.begin(), worlds.end());
  if (worlds.empty()) throw core::InputError(dir.string() + ": no benchmark worlds (*.yaml) found");
  return worlds;
}

struct Job {
  std::string scene;
  int seed = 1;
};

// Every trial, at most `jobs` at once; throws when one failed (after the others have ended).
void RunJobs(const std::vector<Job>& all, const std::vector<TrialJob>& trials,
             const BenchTrialsOptions& o, Interrupts& interrupts) {
  std::string failed;
  TrialJobEvents events;
  const auto say = [&](std::size_t k, const char* what) {
    if (!o.quiet) {
      std::fprintf(stderr, "bench trials: %s seed %d %s\n", all[k].scene.c_str(), all[k].seed,
                   what);
    }
  };
  events.started = [&](std::size_t k) { say(k, "..."); };
  events.ended = [&](std::size_t k, bool ok) {
    if (ok) return say(k, "done");
    failed += (failed.empty() ? "" : ", ") + all[k].scene + " seed " + std::to_string(all[k].seed);
  };
  const std::size_t started = RunTrialJobs(trials, o.jobs, o.force, interrupts, events);
  if (started < all.size()) {
    throw core::InputError("bench trials: interrupted; " + std::to_string(all.size() - started) +
                           " trials not started");
  }
  if (!failed.empty()) {
    throw core::InputError("bench trials: these trials did not finish (see above): " + failed);
  }
}

// One scene's trials against the suite's targets.
struct SceneTally {
  int seeds = 0, normal = 0;
  long collisions = 0;
  double coverage_min = 100.0;  // [%]
  std::vector<double> real_time;
  std::vector<int> short_seeds;  // seeds below the coverage target
};

std::vector<std::string> SummaryCells(const std::string& scene, const SceneTally& t) {
  const double median = core::MedianOf(t.real_time);
  const double slowest = *std::min_element(t.real_time.begin(), t.real_time.end());
  std::string missed;
  const auto miss = [&](const std::string& what) { missed += (missed.empty() ? "" : "; ") + what; };
  if (t.normal < t.seeds) miss("trials ended abnormally");
  if (!t.short_seeds.empty()) {
    std::string seeds;
    for (const int seed : t.short_seeds) seeds += (seeds.empty() ? "" : "/") + std::to_string(seed);
    char what[96];
    std::snprintf(what, sizeof what, "coverage below %.0f %% (seed%s %s)", kSuiteCoverageTarget,
                  t.short_seeds.size() > 1 ? "s" : "", seeds.c_str());
    miss(what);
  }
  if (t.collisions > 0) miss("collisions");
  if (median < kSuiteRealTimeTarget) {
    char what[64];
    std::snprintf(what, sizeof what, "median below %.0fx real time", kSuiteRealTimeTarget);
    miss(what);
  }
  return {scene,
          std::to_string(t.seeds),
          std::to_string(t.normal),
          Number(t.coverage_min, "%.1f"),
          std::to_string(t.collisions),
          Number(median, "%.1f"),
          Number(slowest, "%.1f"),
          missed.empty() ? "met" : "missed: " + missed};
}

nlohmann::json ReadMetrics(const std::string& folder) {
  const std::string file = (fs::path(folder) / "metrics.json").string();
  std::ifstream in(file);
  nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    throw core::InputError(file + ": missing or not JSON after the trial ran");
  }
  return m;
}

int Run(const BenchTrialsOptions& o, Interrupts& interrupts) {
  if (o.seeds < 1) throw core::InputError("--seeds must be >= 1");
  if (o.first_seed < 1)
    throw core::InputError("--first-seed must be >= 1 (seed 0 is the world's own spawn)");
  const int last_seed = o.first_seed + o.seeds - 1;
  if (o.jobs < 1) throw core::InputError("--jobs must be >= 1");
  const std::vector<std::string> worlds = o.worlds.empty() ? SuiteWorlds() : o.worlds;
  const trial::Budget budget = o.budget.Resolve();
  const trial::ParamOverrides params = ParseParams(o.params);
  trial::TrialSpec check;
  check.planner = o.planner;
  check.tracker = o.tracker;
  check.params = params;
  check.budget = budget;
  trial::ValidateSpec(check);  // a bad --param fails here, not in every worker
  // Refuse bad --out folders before any trial starts.
  for (const std::string& world : worlds) {
    for (int seed = o.first_seed; seed <= last_seed; ++seed) {
      trial::CheckTrialFolder(
          (fs::path(o.out) / (fs::path(world).stem().string() + "-seed" + std::to_string(seed)))
              .string(),
          o.force);
    }
  }
  // Ray-casting threads per trial: the cores shared out among the jobs unless given.
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / o.jobs);
  std::vector<Job> jobs;
  std::vector<TrialJob> trials;
  for (const std::string& world : worlds) {
    const std::string scene = fs::path(world).stem().string();
    for (int seed = o.first_seed; seed <= last_seed; ++seed) {
      jobs.push_back({scene, seed});
      TrialJob job{{},
                   (fs::path(o.out) / (scene + "-seed" + std::to_string(seed))).string(),
                   "",
                   std::nullopt};
      trial::TrialSpec& t = job.spec;
      t.world = world;
      t.planner = o.planner;
      t.tracker = o.tracker;
      t.seed = static_cast<std::uint64_t>(seed);
      t.budget = budget;
      t.params = params;
      t.threads = threads;
      trials.push_back(std::move(job));
    }
  }
  Table table({"scene", "seed", "status", "coverage_%", "iou", "dist_to_90_m", "time_s",
               "distance_m", "curvature_rad", "collisions", "map_rmse_mm", "ate_m",
               "planner_median_ms", "planner_p95_ms", "wall_s", "real_time_x"});
  fs::create_directories(o.out);
  RunJobs(jobs, trials, o, interrupts);
  bool all_normal = true;
  std::vector<std::pair<std::string, SceneTally>> scenes;  // in the table's order
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    const nlohmann::json m = ReadMetrics(trials[k].out);
    const std::string status = m["status"].get<std::string>();
    const bool normal = status == trial::TrialStatusName(trial::TrialStatus::kCompleted) ||
                        status == trial::TrialStatusName(trial::TrialStatus::kBudget);
    all_normal = all_normal && normal;
    const nlohmann::json c = At(m, {"compute"});
    const double coverage = 100.0 * m["coverage"]["fraction"].get<double>();
    const long collisions = m["collisions"]["count"].get<long>();
    table.Add(
        {job.scene, std::to_string(job.seed), m["status"].get<std::string>(),
         Number(coverage, "%.1f"), Number(m["coverage"]["iou"], "%.3f"),
         Number(m["coverage"]["distance_to_90_m"], "%.0f"), Number(m["sim_time_s"], "%.0f"),
         Number(m["distance_m"], "%.0f"), Number(m["integrated_curvature_rad"], "%.1f"),
         std::to_string(collisions), Number(1e3 * m["accuracy"]["rmse_m"].get<double>(), "%.0f"),
         m.contains("localization") ? Number(m["localization"]["ate_rmse_m"], "%.2f") : "",
         Number(At(c, {"planner_ms", "total", "median"}), "%.0f"),
         Number(At(c, {"planner_ms", "total", "p95"}), "%.0f"),
         Number(At(c, {"wall_time_s"}), "%.0f"), Number(At(c, {"real_time_factor"}), "%.1f")});
    if (scenes.empty() || scenes.back().first != job.scene)
      scenes.emplace_back(job.scene, SceneTally{});
    SceneTally& t = scenes.back().second;
    ++t.seeds;
    t.normal += normal ? 1 : 0;
    t.collisions += collisions;
    t.coverage_min = std::min(t.coverage_min, coverage);
    if (coverage < kSuiteCoverageTarget) t.short_seeds.push_back(job.seed);
    t.real_time.push_back(At(c, {"real_time_factor"}).get<double>());
  }
  Table summary({"scene", "seeds", "ended_normally", "coverage_min_%", "collisions",
                 "real_time_x_median", "real_time_x_min", "targets"});
  for (const auto& [scene, tally] : scenes) summary.Add(SummaryCells(scene, tally));
  table.Write(o.out, "table");
  summary.Write(o.out, "summary");
  std::printf("%s\n%s", table.md.c_str(), summary.md.c_str());
  return all_normal ? kExitDone : kExitEndedEarly;
}

}  // namespace

void AddBenchTrialsCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchTrialsOptions>();
  CLI::App* cmd = Subcommand(
      bench, "trials",
      "The benchmark suite (worlds/bench) over seeds: one table of coverage, IoU, distance, "
      "curvature, collisions, planner ms and wall time, then a summary per scene against the "
      "suite's targets (90 % coverage and 0 collisions on every seed, a median of 5x real "
      "time), as CSV and Markdown");
  WithDefault(*cmd, "--seeds", o->seeds, "Seeds per scene (drawn spawns): 1..N");
  WithDefault(*cmd, "--first-seed", o->first_seed,
              "... or from this one on: --first-seed 4 --seeds 3 runs seeds 4-6");
  Repeated(*cmd, "--world", o->worlds, "Scenes to run instead of worlds/bench/*.yaml (repeatable)");
  WithDefault(*cmd, "--out", o->out,
              "Folder for the trial folders, table.csv/.md and summary.csv/.md");
  Flag(*cmd, "--force,--overwrite", o->force,
       "Replace earlier trial folders (--overwrite: the old name)");
  WithDefault(*cmd, "--planner", o->planner, "Scanning planner (autoscan run --help lists them)");
  WithDefault(*cmd, "--tracker", o->tracker, "Path tracker");
  Bounded(*cmd, "--jobs", o->jobs, "Trials at once, each in a process of its own", 1, 256);
  WithDefault(*cmd, "--threads", o->threads,
              "Ray-casting threads per trial (0: the cores shared out among the jobs)");
  Flag(*cmd, "--quiet", o->quiet, "No per-trial lines on stderr");
  o->budget.Add(*cmd);
  AddParamOption(*cmd, o->params);
  Footer(*cmd, TrialHelpFooter(o->planner, o->tracker));
  commands.push_back({cmd, [o](Interrupts& i) { return Run(*o, i); }});
}

}  // namespace autoscan::app

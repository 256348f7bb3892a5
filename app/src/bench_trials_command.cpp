#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/statistics.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_spec.h"
#include "bench_trials.h"
#include "trial_setup.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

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

std::string Number(const nlohmann::json& v, const char* format) {
  if (!v.is_number()) return "";
  char text[32];
  std::snprintf(text, sizeof text, format, v.get<double>());
  return text;
}

std::atomic<bool> g_bench_interrupted{false};
extern "C" void OnBenchInterrupt(int) { g_bench_interrupted = true; }

struct Job {
  std::string scene;
  int seed = 1;
  TrialOptions trial;
};

// Runs one trial in a child process: exit 0 once its folder is written, 2 on an input error
// (printed), 1 on anything else.
pid_t StartJob(const Job& job) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw core::InputError("bench trials: cannot start a worker process (fork failed)");
  if (pid > 0) return pid;
  int code = 0;
  try {
    RunTrial(job.trial);
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "autoscan: %s\n", e.what());
    code = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "autoscan: %s\n", e.what());
    code = 1;
  }
  std::fflush(nullptr);
  _exit(code);
}

// Every job, at most `jobs` at once; throws when one failed (after the others have ended).
void RunJobs(const std::vector<Job>& all, int jobs, bool quiet) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  std::string failed;
  // A Ctrl-C reaches the workers too (they end their trials "interrupted" and write them); no
  // new trial starts after it.
  g_bench_interrupted = false;
  std::signal(SIGINT, OnBenchInterrupt);
  std::signal(SIGTERM, OnBenchInterrupt);
  while ((next < all.size() && !g_bench_interrupted) || !running.empty()) {
    while (next < all.size() && !g_bench_interrupted && static_cast<int>(running.size()) < jobs) {
      if (!quiet) {
        std::fprintf(stderr, "bench trials: %s seed %d ...\n", all[next].scene.c_str(),
                     all[next].seed);
      }
      running[StartJob(all[next])] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0 && errno == EINTR) continue;
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& job = all[it->second];
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      failed += (failed.empty() ? "" : ", ") + job.scene + " seed " + std::to_string(job.seed);
    } else if (!quiet) {
      std::fprintf(stderr, "bench trials: %s seed %d done\n", job.scene.c_str(), job.seed);
    }
    running.erase(it);
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (next < all.size()) {
    throw core::InputError("bench trials: interrupted; " + std::to_string(all.size() - next) +
                           " trials not started");
  }
  if (!failed.empty()) {
    throw core::InputError("bench trials: these trials did not finish (see above): " + failed);
  }
}

// A table as CSV and as Markdown (an empty cell shown as "-" there).
struct Table {
  explicit Table(const std::vector<std::string>& header) {
    md = "|";
    for (std::size_t i = 0; i < header.size(); ++i) {
      csv += (i ? "," : "") + header[i];
      md += " " + header[i] + " |";
    }
    csv += "\n";
    md += "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) md += "---|";
    md += "\n";
  }
  void Add(const std::vector<std::string>& cells) {
    md += "|";
    for (std::size_t i = 0; i < cells.size(); ++i) {
      csv += (i ? "," : "") + cells[i];
      md += " " + (cells[i].empty() ? std::string("-") : cells[i]) + " |";
    }
    csv += "\n";
    md += "\n";
  }
  void Write(const fs::path& dir, const std::string& name) const {
    core::WriteFileAtomically((dir / (name + ".csv")).string(), csv);
    core::WriteFileAtomically((dir / (name + ".md")).string(), md);
  }
  std::string csv, md;
};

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

}  // namespace

int RunBenchTrials(const BenchTrialsOptions& o) {
  if (o.seeds < 1) throw core::InputError("--seeds must be >= 1");
  if (o.jobs < 1) throw core::InputError("--jobs must be >= 1");
  const std::vector<std::string> worlds = o.worlds.empty() ? SuiteWorlds() : o.worlds;
  // Refuse bad --out folders before any trial starts.
  for (const std::string& world : worlds) {
    for (int seed = 1; seed <= o.seeds; ++seed) {
      CheckTrialFolder(
          (fs::path(o.out) / (fs::path(world).stem().string() + "-seed" + std::to_string(seed)))
              .string(),
          o.force);
    }
  }
  // Ray-casting threads per trial: the cores shared out among the jobs unless given.
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / o.jobs);
  std::vector<Job> jobs;
  for (const std::string& world : worlds) {
    const std::string scene = fs::path(world).stem().string();
    for (int seed = 1; seed <= o.seeds; ++seed) {
      Job job{scene, seed, {}};
      TrialOptions& t = job.trial;
      t.world = world;
      t.seed = static_cast<std::uint64_t>(seed);
      t.budget = o.budget;
      t.params = o.params;
      t.threads = threads;
      t.quiet = true;
      t.force = o.force;
      t.out = (fs::path(o.out) / (scene + "-seed" + std::to_string(seed))).string();
      jobs.push_back(std::move(job));
    }
  }
  Table table({"scene", "seed", "status", "coverage_%", "iou", "dist_to_90_m", "time_s",
               "distance_m", "curvature_rad", "collisions", "planner_median_ms", "planner_p95_ms",
               "wall_s", "real_time_x"});
  fs::create_directories(o.out);
  RunJobs(jobs, o.jobs, o.quiet);
  bool all_normal = true;
  std::vector<std::pair<std::string, SceneTally>> scenes;  // in the table's order
  for (const Job& job : jobs) {
    const nlohmann::json m = ReadMetrics(job.trial.out);
    const bool normal = TrialEndedNormally(m["status"].get<std::string>());
    all_normal = all_normal && normal;
    const nlohmann::json& c = m["compute"];
    const double coverage = 100.0 * m["coverage"]["fraction"].get<double>();
    const long collisions = m["collisions"]["count"].get<long>();
    table.Add({job.scene, std::to_string(job.seed), m["status"].get<std::string>(),
               Number(coverage, "%.1f"), Number(m["coverage"]["iou"], "%.3f"),
               Number(m["coverage"]["distance_to_90_m"], "%.0f"), Number(m["sim_time_s"], "%.0f"),
               Number(m["distance_m"], "%.0f"), Number(m["integrated_curvature_rad"], "%.1f"),
               std::to_string(collisions), Number(c["planner_ms"]["total"]["median"], "%.0f"),
               Number(c["planner_ms"]["total"]["p95"], "%.0f"), Number(c["wall_time_s"], "%.0f"),
               Number(c["real_time_factor"], "%.1f")});
    if (scenes.empty() || scenes.back().first != job.scene)
      scenes.emplace_back(job.scene, SceneTally{});
    SceneTally& t = scenes.back().second;
    ++t.seeds;
    t.normal += normal ? 1 : 0;
    t.collisions += collisions;
    t.coverage_min = std::min(t.coverage_min, coverage);
    if (coverage < kSuiteCoverageTarget) t.short_seeds.push_back(job.seed);
    t.real_time.push_back(c["real_time_factor"].get<double>());
  }
  Table summary({"scene", "seeds", "ended_normally", "coverage_min_%", "collisions",
                 "real_time_x_median", "real_time_x_min", "targets"});
  for (const auto& [scene, tally] : scenes) summary.Add(SummaryCells(scene, tally));
  table.Write(o.out, "table");
  summary.Write(o.out, "summary");
  std::printf("%s\n%s", table.md.c_str(), summary.md.c_str());
  return all_normal ? 0 : 3;
}

}  // namespace autoscan::app

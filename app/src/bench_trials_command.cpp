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

#include "autoscan/sim/atomic_file.h"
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
  if (worlds.empty()) throw sim::InputError(dir.string() + ": no benchmark worlds (*.yaml) found");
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
  if (pid < 0) throw sim::InputError("bench trials: cannot start a worker process (fork failed)");
  if (pid > 0) return pid;
  int code = 0;
  try {
    RunTrial(job.trial);
  } catch (const sim::InputError& e) {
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
    throw sim::InputError("bench trials: interrupted; " + std::to_string(all.size() - next) +
                          " trials not started");
  }
  if (!failed.empty()) {
    throw sim::InputError("bench trials: these trials did not finish (see above): " + failed);
  }
}

nlohmann::json ReadMetrics(const std::string& folder) {
  const std::string file = (fs::path(folder) / "metrics.json").string();
  std::ifstream in(file);
  nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    throw sim::InputError(file + ": missing or not JSON after the trial ran");
  }
  return m;
}

}  // namespace

int RunBenchTrials(const BenchTrialsOptions& o) {
  if (o.seeds < 1) throw sim::InputError("--seeds must be >= 1");
  if (o.jobs < 1) throw sim::InputError("--jobs must be >= 1");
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
  const std::vector<std::string> header = {"scene",
                                           "seed",
                                           "status",
                                           "coverage_%",
                                           "iou",
                                           "dist_to_90_m",
                                           "time_s",
                                           "distance_m",
                                           "curvature_rad",
                                           "collisions",
                                           "planner_median_ms",
                                           "planner_p95_ms",
                                           "wall_s",
                                           "real_time_x"};
  std::string csv, md = "|";
  for (std::size_t i = 0; i < header.size(); ++i) {
    csv += (i ? "," : "") + header[i];
    md += " " + header[i] + " |";
  }
  csv += "\n";
  md += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) md += "---|";
  md += "\n";
  fs::create_directories(o.out);
  RunJobs(jobs, o.jobs, o.quiet);
  bool all_normal = true;
  for (const Job& job : jobs) {
    const std::string& scene = job.scene;
    const int seed = job.seed;
    {
      const nlohmann::json m = ReadMetrics(job.trial.out);
      all_normal = all_normal && TrialEndedNormally(m["status"].get<std::string>());
      const nlohmann::json& c = m["compute"];
      const std::vector<std::string> cells = {
          scene,
          std::to_string(seed),
          m["status"].get<std::string>(),
          Number(100.0 * m["coverage"]["fraction"].get<double>(), "%.1f"),
          Number(m["coverage"]["iou"], "%.3f"),
          Number(m["coverage"]["distance_to_90_m"], "%.0f"),
          Number(m["sim_time_s"], "%.0f"),
          Number(m["distance_m"], "%.0f"),
          Number(m["integrated_curvature_rad"], "%.1f"),
          std::to_string(m["collisions"]["count"].get<long>()),
          Number(c["planner_ms"]["total"]["median"], "%.0f"),
          Number(c["planner_ms"]["total"]["p95"], "%.0f"),
          Number(c["wall_time_s"], "%.0f"),
          Number(c["real_time_factor"], "%.1f")};
      std::string md_row = "|";
      for (std::size_t i = 0; i < cells.size(); ++i) {
        csv += (i ? "," : "") + cells[i];
        md_row += " " + (cells[i].empty() ? std::string("-") : cells[i]) + " |";
      }
      csv += "\n";
      md += md_row + "\n";
    }
  }
  sim::WriteFileAtomically((fs::path(o.out) / "table.csv").string(), csv);
  sim::WriteFileAtomically((fs::path(o.out) / "table.md").string(), md);
  std::printf("%s", md.c_str());
  return all_normal ? 0 : 3;
}

}  // namespace autoscan::app

// `autoscan bench soak`: one long trial with this process's resident memory sampled every
// simulated minute, to show that memory follows the map and not the time (docs/reliability.md).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/trial/trial_folder.h"
#include "cli_args.h"
#include "command.h"
#include "process_memory.h"
#include "report_script.h"
#include "trial_workers.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

constexpr double kMiB = 1024.0 * 1024.0;

struct BenchSoakOptions {
  trial::TrialSpec spec;
  std::vector<std::string> params;
  BudgetFlags budget;
  double every = 60.0;  // simulated seconds between samples
  std::string out = "runs/soak";
  bool force = false;
  bool quiet = false;
};

struct MemorySample {
  double t = 0.0, wall_s = 0.0;  // trial time and wall time [s]
  ProcessMemory memory;
  std::size_t map_points = 0;
  double coverage = 0.0;
};

// Least squares y = a + b x.
struct LineFit {
  double a = 0.0, b = 0.0, r2 = 0.0;
};

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  LineFit f;
  f.b = sxx > 0 ? sxy / sxx : 0.0;
  f.a = my - f.b * mx;
  f.r2 = sxx > 0 && syy > 0 ? sxy * sxy / (sxx * syy) : 0.0;
  return f;
}

// What the samples say: resident memory against the map's size, and what the map does not
// explain against time (a leak shows there).
nlohmann::json Analyse(const std::vector<MemorySample>& samples) {
  nlohmann::json j = {{"samples", samples.size()}};
  if (samples.empty()) return j;
  std::vector<double> t, points, rss;
  for (const MemorySample& s : samples) {
    t.push_back(s.t);
    points.push_back(static_cast<double>(s.map_points));
    rss.push_back(static_cast<double>(s.memory.resident_bytes));
  }
  const MemorySample& first = samples.front();
  const MemorySample& last = samples.back();
  j["resident_mib"] = {{"first", rss.front() / kMiB},
                       {"last", rss.back() / kMiB},
                       {"peak", static_cast<double>(last.memory.peak_bytes) / kMiB}};
  j["map_points"] = {{"first", first.map_points}, {"last", last.map_points}};
  if (samples.size() < 3) return j;
  const LineFit by_map = FitLine(points, rss);
  std::vector<double> unexplained;
  for (std::size_t i = 0; i < rss.size(); ++i) unexplained.push_back(rss[i] - by_map.b * points[i]);
  const LineFit by_time = FitLine(t, unexplained);
  const LineFit rss_by_time = FitLine(t, rss);
  j["fit"] = {{"bytes_per_map_point", by_map.b},
              {"base_mib", by_map.a / kMiB},
              {"r2", by_map.r2},
              {"resident_growth_mib_per_hour", rss_by_time.b * 3600 / kMiB},
              {"unexplained_growth_mib_per_hour", by_time.b * 3600 / kMiB}};
  return j;
}

std::string MemoryCsv(const std::vector<MemorySample>& samples) {
  std::string csv = "t,wall_s,resident_mib,peak_mib,map_points,coverage\n";
  for (const MemorySample& s : samples) {
    char row[192];
    std::snprintf(row, sizeof row, "%.1f,%.1f,%.2f,%.2f,%zu,%.6f\n", s.t, s.wall_s,
                  static_cast<double>(s.memory.resident_bytes) / kMiB,
                  static_cast<double>(s.memory.peak_bytes) / kMiB, s.map_points, s.coverage);
    csv += row;
  }
  return csv;
}

std::string SummaryMarkdown(const nlohmann::json& s) {
  std::string md = "# Soak: " + s["world"].get<std::string>() + "\n\n";
  char line[512];
  std::snprintf(
      line, sizeof line,
      "Trial: %s after %.0f s simulated (%.0f s wall), coverage %.1f %%; %zu samples "
      "of resident memory, one every %.0f simulated seconds (memory.csv, memory.png).\n\n",
      s["status"].get<std::string>().c_str(), s["sim_time_s"].get<double>(),
      s["wall_time_s"].get<double>(), 100 * s["coverage"].get<double>(),
      s["samples"].get<std::size_t>(), s["every_s"].get<double>());
  md += line;
  if (!s.contains("fit")) return md + "Too few samples (three are needed) for a fit.\n";
  const nlohmann::json& f = s["fit"];
  std::snprintf(
      line, sizeof line,
      "| figure | value |\n| --- | --- |\n| resident memory, first and last sample | %.0f -> "
      "%.0f MiB (peak %.0f) |\n| map points, first and last sample | %zu -> %zu |\n| resident "
      "memory per map point (least squares) | %.0f bytes, R^2 %.3f |\n| resident memory's growth "
      "| %.1f MiB per simulated hour |\n| growth the map does not explain | %.1f MiB per "
      "simulated hour |\n",
      s["resident_mib"]["first"].get<double>(), s["resident_mib"]["last"].get<double>(),
      s["resident_mib"]["peak"].get<double>(), s["map_points"]["first"].get<std::size_t>(),
      s["map_points"]["last"].get<std::size_t>(), f["bytes_per_map_point"].get<double>(),
      f["r2"].get<double>(), f["resident_growth_mib_per_hour"].get<double>(),
      f["unexplained_growth_mib_per_hour"].get<double>());
  return md + line;
}

int Run(const BenchSoakOptions& o, Interrupts& interrupts) {
  if (!(o.every > 0)) throw core::InputError("--every must be > 0 simulated seconds");
  trial::TrialSpec spec = o.spec;
  if (spec.world.empty())
    spec.world = (fs::path(sim::DataDir()) / "worlds" / "estate.yaml").string();
  spec.params = ParseParams(o.params);
  spec.budget = o.budget.Resolve();
  trial::ValidateSpec(spec);
  ReadProcessMemory();  // fails here, not an hour in, where there is no /proc
  core::StagedDir dir(o.out, o.force);
  std::vector<MemorySample> samples;
  trial::TrialHooks hooks;
  hooks.every = o.every;
  hooks.stop = interrupts.Token();
  hooks.progress = [&](const trial::TrialProgress& p) {
    samples.push_back({p.t, p.real_time_factor > 0 ? p.t / p.real_time_factor : 0.0,
                       ReadProcessMemory(), p.map_points, p.coverage});
    if (o.quiet) return;
    const MemorySample& s = samples.back();
    std::fprintf(stderr,
                 "bench soak: t %5.0f s  coverage %5.1f %%  map %.2f M points  resident %.0f MiB "
                 "(peak %.0f)  %.1fx real time\n",
                 p.t, 100 * p.coverage, static_cast<double>(p.map_points) / 1e6,
                 static_cast<double>(s.memory.resident_bytes) / kMiB,
                 static_cast<double>(s.memory.peak_bytes) / kMiB, p.real_time_factor);
  };
  const trial::TrialResult r = trial::RunTrialToFolder(spec, dir.File("trial"), false, hooks);
  PrintTimeCapWarning("bench soak", r);
  nlohmann::json summary = Analyse(samples);
  summary["world"] = spec.world;
  summary["status"] = trial::TrialStatusName(r.status);
  summary["sim_time_s"] = r.sim_time_s;
  summary["wall_time_s"] = r.compute.wall_time_s;
  summary["coverage"] = r.coverage;
  summary["every_s"] = o.every;
  core::WriteFileAtomically(dir.File("memory.csv"), MemoryCsv(samples));
  core::WriteFileAtomically(dir.File("summary.json"), summary.dump(2) + "\n");
  const std::string markdown = SummaryMarkdown(summary);
  core::WriteFileAtomically(dir.File("summary.md"), markdown);
  RunReportScript("soak_report.py", {dir.path()});
  dir.Commit();
  if (!o.quiet) std::fprintf(stderr, "%s-> %s\n", markdown.c_str(), o.out.c_str());
  return trial::EndedNormally(r.status) ? kExitDone : kExitEndedEarly;
}

}  // namespace

void AddBenchSoakCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchSoakOptions>();
  CLI::App* cmd = Subcommand(
      bench, "soak",
      "One long trial (default: worlds/estate.yaml, 300 x 300 m, for a simulated hour) with "
      "this process's resident memory sampled every simulated minute: memory.csv, a plot, and "
      "how much of the growth the map's size explains (docs/reliability.md#soak)");
  trial::TrialSpec& s = o->spec;
  Optional(*cmd, "world", s.world, "World YAML file (default: worlds/estate.yaml)");
  WithDefault(*cmd, "--planner", s.planner, "Scanning planner (autoscan run --help lists them)");
  WithDefault(*cmd, "--tracker", s.tracker, "Path tracker");
  WithDefault(*cmd, "--seed", s.seed, "As for autoscan run");
  WithDefault(*cmd, "--threads", s.threads, "Ray-casting and planner threads (0: every core)");
  WithDefault(*cmd, "--every", o->every, "Simulated seconds between memory samples");
  WithDefault(*cmd, "--out", o->out,
              "Folder: trial/ (the trial folder), memory.csv, summary.json/.md, memory.png/.svg");
  Flag(*cmd, "--force,--overwrite", o->force, "Replace an existing folder");
  Flag(*cmd, "--quiet", o->quiet, "No progress lines on stderr");
  o->budget.Add(*cmd, {trial::BudgetKind::kTime, 3600.0});
  AddParamOption(*cmd, o->params);
  commands.push_back({cmd, [o](Interrupts& i) { return Run(*o, i); }});
}

}  // namespace autoscan::app

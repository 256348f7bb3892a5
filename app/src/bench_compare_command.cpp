// `autoscan bench compare`: two runs of the benchmark suite, scene by scene, against the seeds'
// own range.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/trial/suite_compare.h"
#include "command.h"
#include "table_text.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

struct BenchCompareOptions {
  std::vector<std::string> before, after;  // bench trials' --out folders
  std::string out;                         // compare.csv and compare.md here, if given
};

std::string Format(double v, const char* format) { return Number(v, format); }

// "1-9", "1-3 7 9"
std::string Seeds(const std::vector<int>& seeds) {
  std::string text;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    text += (text.empty() ? "" : " ") + std::to_string(seeds[i]) +
            (j > i ? "-" + std::to_string(seeds[j]) : "");
    i = j + 1;
  }
  return text;
}

// "mean (min-max)"
std::string Ranged(const trial::SeedRange& r, const char* format) {
  return Format(r.mean, format) + " (" + Format(r.min, format) + "-" + Format(r.max, format) + ")";
}

std::string Verdict(const trial::SceneComparison& s) {
  std::string v;
  if (s.LosesCoverage()) v = "loses coverage";
  if (s.DrivesFarther()) v += (v.empty() ? "" : ", ") + std::string("drives farther");
  if (s.abnormal_after > s.abnormal_before) {
    v += (v.empty() ? "" : ", ") + std::to_string(s.abnormal_after) + " ended abnormally";
  }
  return v.empty() ? "within the seeds' range" : v;
}

int Run(const BenchCompareOptions& o) {
  if (o.before.empty() || o.after.empty()) {
    throw core::InputError(
        "bench compare: give --before and --after, each a bench trials --out folder");
  }
  const std::vector<trial::TrialFigures> before = trial::ReadSuiteTrials(o.before);
  const std::vector<trial::TrialFigures> after = trial::ReadSuiteTrials(o.after);
  const std::vector<trial::SceneComparison> scenes = trial::CompareSuites(before, after);
  Table shown({"scene", "seeds", "coverage % before", "after", "distance m before", "after",
               "curvature rad before", "after", "collisions", "ended abnormally", "verdict"});
  Table numbers({"scene",
                 "seeds",
                 "coverage_before_mean",
                 "coverage_before_min",
                 "coverage_before_max",
                 "coverage_after_mean",
                 "coverage_after_min",
                 "coverage_after_max",
                 "distance_before_mean",
                 "distance_before_min",
                 "distance_before_max",
                 "distance_after_mean",
                 "distance_after_min",
                 "distance_after_max",
                 "curvature_before",
                 "curvature_after",
                 "collisions_before",
                 "collisions_after",
                 "abnormal_before",
                 "abnormal_after",
                 "loses_coverage",
                 "drives_farther"});
  double distance[2] = {0, 0}, curvature[2] = {0, 0};
  std::string outside;
  for (const trial::SceneComparison& s : scenes) {
    const double n = static_cast<double>(s.seeds.size());
    distance[0] += n * s.distance_before.mean;
    distance[1] += n * s.distance_after.mean;
    curvature[0] += s.curvature_before;
    curvature[1] += s.curvature_after;
    if (s.LosesCoverage() || s.DrivesFarther()) outside += (outside.empty() ? "" : ", ") + s.scene;
    shown.Add({s.scene, Seeds(s.seeds), Ranged(s.coverage_before, "%.1f"),
               Ranged(s.coverage_after, "%.1f"), Ranged(s.distance_before, "%.0f"),
               Ranged(s.distance_after, "%.0f"), Format(s.curvature_before, "%.0f"),
               Format(s.curvature_after, "%.0f"),
               std::to_string(s.collisions_before) + " / " + std::to_string(s.collisions_after),
               std::to_string(s.abnormal_before) + " / " + std::to_string(s.abnormal_after),
               Verdict(s)});
    const auto r = [](const trial::SeedRange& x, const char* f) {
      return std::vector<std::string>{Format(x.mean, f), Format(x.min, f), Format(x.max, f)};
    };
    std::vector<std::string> row{s.scene, std::to_string(s.seeds.size())};
    for (const auto& part : {r(s.coverage_before, "%.3f"), r(s.coverage_after, "%.3f"),
                             r(s.distance_before, "%.2f"), r(s.distance_after, "%.2f")}) {
      row.insert(row.end(), part.begin(), part.end());
    }
    row.insert(row.end(), {Format(s.curvature_before, "%.2f"), Format(s.curvature_after, "%.2f"),
                           std::to_string(s.collisions_before), std::to_string(s.collisions_after),
                           std::to_string(s.abnormal_before), std::to_string(s.abnormal_after),
                           s.LosesCoverage() ? "1" : "0", s.DrivesFarther() ? "1" : "0"});
    numbers.Add(row);
  }
  const auto change = [](double a, double b) {
    return a > 0.0 ? Format(100.0 * (b - a) / a, "%+.1f %%") : std::string("0 before");
  };
  const std::string totals =
      "All scenes: distance " + Format(distance[0], "%.0f") + " -> " + Format(distance[1], "%.0f") +
      " m (" + change(distance[0], distance[1]) + "), driven curvature " +
      Format(curvature[0], "%.0f") + " -> " + Format(curvature[1], "%.0f") + " rad (" +
      change(curvature[0], curvature[1]) +
      ").\nOutside the before seeds' range: " + (outside.empty() ? std::string("none") : outside) +
      ".\n";
  if (!o.out.empty()) {
    fs::create_directories(o.out);
    core::WriteFileAtomically((fs::path(o.out) / "compare.csv").string(), numbers.csv);
    core::WriteFileAtomically((fs::path(o.out) / "compare.md").string(), shown.md + "\n" + totals);
  }
  std::printf("%s\n%s", shown.md.c_str(), totals.c_str());
  return kExitDone;
}

}  // namespace

void AddBenchCompareCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchCompareOptions>();
  CLI::App* cmd = Subcommand(
      bench, "compare",
      "Two runs of bench trials scene by scene over the seeds both ran: coverage and distance "
      "(mean, least and greatest), driven curvature and collisions, and whether the second "
      "loses coverage or drives farther than the first by more than the first's seeds vary");
  Repeated(*cmd, "--before", o->before,
           "A bench trials --out folder of the reference (repeatable: seeds run apart)");
  Repeated(*cmd, "--after", o->after, "A bench trials --out folder to judge (repeatable)");
  Optional(*cmd, "--out", o->out, "Also write compare.csv and compare.md in this folder");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app

// `autoscan bench compare`: two runs of the benchmark suite, scene by scene, against the seeds'
// own range.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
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
  return Number(r.mean, format) + " (" + Number(r.min, format) + "-" + Number(r.max, format) + ")";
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

const std::vector<std::string> kShownHeader = {"scene",
                                               "seeds",
                                               "coverage % before",
                                               "after",
                                               "cells missed",
                                               "distance m before",
                                               "after",
                                               "curvature rad before",
                                               "after",
                                               "collisions",
                                               "ended abnormally",
                                               "verdict"};
const std::vector<std::string> kNumberHeader = {"scene",
                                                "seeds",
                                                "coverage_before_mean",
                                                "coverage_before_min",
                                                "coverage_before_max",
                                                "coverage_after_mean",
                                                "coverage_after_min",
                                                "coverage_after_max",
                                                "missed_cells_before",
                                                "missed_cells_after",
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
                                                "drives_farther"};

// The Markdown row: ranges as "mean (min-max)", pairs as "before / after".
std::vector<std::string> ShownCells(const trial::SceneComparison& s) {
  const auto pair = [](long a, long b) { return std::to_string(a) + " / " + std::to_string(b); };
  return {s.scene,
          Seeds(s.seeds),
          Ranged(s.coverage_before, "%.1f"),
          Ranged(s.coverage_after, "%.1f"),
          pair(s.missed_before, s.missed_after),
          Ranged(s.distance_before, "%.0f"),
          Ranged(s.distance_after, "%.0f"),
          Number(s.curvature_before, "%.0f"),
          Number(s.curvature_after, "%.0f"),
          pair(s.collisions_before, s.collisions_after),
          pair(s.abnormal_before, s.abnormal_after),
          Verdict(s)};
}

// The CSV row: one number per cell.
std::vector<std::string> NumberCells(const trial::SceneComparison& s) {
  std::vector<std::string> row{Cell(s.scene), std::to_string(s.seeds.size())};
  const auto add_range = [&row](const trial::SeedRange& range, const char* format) {
    row.insert(row.end(),
               {Number(range.mean, format), Number(range.min, format), Number(range.max, format)});
  };
  add_range(s.coverage_before, "%.3f");
  add_range(s.coverage_after, "%.3f");
  row.insert(row.end(), {std::to_string(s.missed_before), std::to_string(s.missed_after)});
  add_range(s.distance_before, "%.2f");
  add_range(s.distance_after, "%.2f");
  row.insert(row.end(), {Number(s.curvature_before, "%.2f"), Number(s.curvature_after, "%.2f"),
                         std::to_string(s.collisions_before), std::to_string(s.collisions_after),
                         std::to_string(s.abnormal_before), std::to_string(s.abnormal_after),
                         s.LosesCoverage() ? "1" : "0", s.DrivesFarther() ? "1" : "0"});
  return row;
}

// The suite's distance and curvature before and after, and the scenes outside the range.
std::string Totals(const std::vector<trial::SceneComparison>& scenes) {
  double distance[2] = {0, 0}, curvature[2] = {0, 0};
  long missed[2] = {0, 0};
  std::string outside;
  for (const trial::SceneComparison& s : scenes) {
    const double n = static_cast<double>(s.seeds.size());
    missed[0] += s.missed_before;
    missed[1] += s.missed_after;
    distance[0] += n * s.distance_before.mean;
    distance[1] += n * s.distance_after.mean;
    curvature[0] += s.curvature_before;
    curvature[1] += s.curvature_after;
    if (s.LosesCoverage() || s.DrivesFarther()) outside += (outside.empty() ? "" : ", ") + s.scene;
  }
  const auto change = [](const double(&v)[2], const char* unit) {
    const std::string percent =
        v[0] > 0.0 ? Number(100.0 * (v[1] - v[0]) / v[0], "%+.1f %%") : std::string("0 before");
    return Number(v[0], "%.0f") + " -> " + Number(v[1], "%.0f") + unit + " (" + percent + ")";
  };
  return "All scenes: distance " + change(distance, " m") + ", driven curvature " +
         change(curvature, " rad") + ", coverage cells missed " + std::to_string(missed[0]) +
         " -> " + std::to_string(missed[1]) + ".\nOutside the before seeds' range: " +
         (outside.empty() ? std::string("none") : outside) + ".\n";
}

int Run(const BenchCompareOptions& o) {
  if (o.before.empty() || o.after.empty()) {
    throw core::InputError(
        "bench compare: give --before and --after, each a bench trials --out folder");
  }
  const std::vector<trial::TrialFigures> before = trial::ReadSuiteTrials(o.before);
  const std::vector<trial::TrialFigures> after = trial::ReadSuiteTrials(o.after);
  const std::vector<trial::SceneComparison> scenes = trial::CompareSuites(before, after);
  Table shown(kShownHeader), numbers(kNumberHeader);
  for (const trial::SceneComparison& s : scenes) {
    shown.Add(ShownCells(s));
    numbers.Add(NumberCells(s));
  }
  const std::string totals = Totals(scenes);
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

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "autoscan/sim/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_spec.h"
#include "bench_trials.h"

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

}  // namespace

int RunBenchTrials(const BenchTrialsOptions& o) {
  if (o.seeds < 1) throw sim::InputError("--seeds must be >= 1");
  const std::vector<std::string> worlds = o.worlds.empty() ? SuiteWorlds() : o.worlds;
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
  bool all_normal = true;
  for (const std::string& world : worlds) {
    const std::string scene = fs::path(world).stem().string();
    for (int seed = 1; seed <= o.seeds; ++seed) {
      TrialOptions t;
      t.world = world;
      t.seed = static_cast<std::uint64_t>(seed);
      t.budget = o.budget;
      t.params = o.params;
      t.threads = o.threads;
      t.quiet = true;
      t.force = o.force;
      t.out = (fs::path(o.out) / (scene + "-seed" + std::to_string(seed))).string();
      if (!o.quiet) std::fprintf(stderr, "bench trials: %s seed %d ...\n", scene.c_str(), seed);
      const nlohmann::json m = RunTrial(t);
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
      if (!o.quiet) std::fprintf(stderr, "%s\n", md_row.c_str());
    }
  }
  sim::WriteFileAtomically((fs::path(o.out) / "table.csv").string(), csv);
  sim::WriteFileAtomically((fs::path(o.out) / "table.md").string(), md);
  std::printf("%s", md.c_str());
  return all_normal ? 0 : 3;
}

}  // namespace autoscan::app

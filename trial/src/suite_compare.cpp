#include "autoscan/trial/suite_compare.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <utility>

#include "autoscan/core/errors.h"
#include "autoscan/trial/trial.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;

// The number at `path` in m, or an error naming the file and the key.
double Figure(const nlohmann::json& m, std::initializer_list<const char*> path,
              const std::string& file) {
  const nlohmann::json* at = &m;
  std::string key;
  for (const char* k : path) {
    if (!key.empty()) key += '.';
    key += k;
    if (!at->is_object() || !at->contains(k)) {
      throw core::InputError(file + ": no " + key + "; is this a trial folder of autoscan run?");
    }
    at = &(*at)[k];
  }
  if (!at->is_number()) throw core::InputError(file + ": " + key + " is not a number");
  return at->get<double>();
}

// A count at `path`: a whole number from 0 to 2^31 - 1.
int Count(const nlohmann::json& m, std::initializer_list<const char*> path,
          const std::string& file) {
  const double v = Figure(m, path, file);
  if (!(v >= 0.0 && v <= 2147483647.0) || v != std::floor(v)) {
    throw core::InputError(file + ": " + *(path.end() - 1) + " is not a whole number >= 0");
  }
  return static_cast<int>(v);
}

bool Abnormal(const TrialFigures& t) {
  return t.status != TrialStatusName(TrialStatus::kCompleted) &&
         t.status != TrialStatusName(TrialStatus::kBudget);
}

using Key = std::pair<std::string, int>;  // (scene, seed)

std::map<Key, const TrialFigures*> ByKey(const std::vector<TrialFigures>& trials) {
  std::map<Key, const TrialFigures*> by;
  for (const TrialFigures& t : trials) by[{t.scene, t.seed}] = &t;
  return by;
}

// One scene's row from its matched (before, after) trials.
SceneComparison CompareScene(
    const std::vector<std::pair<const TrialFigures*, const TrialFigures*>>& pairs) {
  SceneComparison s;
  s.scene = pairs.front().first->scene;
  std::vector<double> cov0, cov1, dist0, dist1;
  for (const auto& [t0, t1] : pairs) {
    s.seeds.push_back(t0->seed);
    cov0.push_back(t0->coverage_percent);
    cov1.push_back(t1->coverage_percent);
    s.missed_before += t0->missed_cells;
    s.missed_after += t1->missed_cells;
    dist0.push_back(t0->distance_m);
    dist1.push_back(t1->distance_m);
    s.curvature_before += t0->curvature_rad;
    s.curvature_after += t1->curvature_rad;
    s.collisions_before += t0->collisions;
    s.collisions_after += t1->collisions;
    s.abnormal_before += Abnormal(*t0) ? 1 : 0;
    s.abnormal_after += Abnormal(*t1) ? 1 : 0;
  }
  s.coverage_before = RangeOf(cov0);
  s.coverage_after = RangeOf(cov1);
  s.distance_before = RangeOf(dist0);
  s.distance_after = RangeOf(dist1);
  return s;
}

}  // namespace

TrialFigures ReadTrialFigures(const std::string& file) {
  std::ifstream in(file);
  const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object()) {
    throw core::InputError(file + ": not JSON; a trial folder's metrics.json was expected");
  }
  if (!m.contains("world") || !m["world"].is_string() || !m.contains("status") ||
      !m["status"].is_string()) {
    throw core::InputError(file + ": no world or status; is this a trial folder of autoscan run?");
  }
  if (m.contains("kind") && m["kind"] != "autoscan trial") {
    throw core::InputError(file + ": a " + m["kind"].dump() +
                           " folder, not a trial's; give the --out folder of bench trials");
  }
  TrialFigures t;
  t.scene = fs::path(m["world"].get<std::string>()).stem().string();
  t.seed = Count(m, {"seed"}, file);
  t.status = m["status"].get<std::string>();
  const double fraction = Figure(m, {"coverage", "fraction"}, file);
  if (!(fraction >= 0.0 && fraction <= 1.0)) {
    throw core::InputError(file + ": coverage.fraction is not in [0, 1]");
  }
  t.coverage_percent = 100.0 * fraction;
  t.distance_m = Figure(m, {"distance_m"}, file);
  t.curvature_rad = Figure(m, {"integrated_curvature_rad"}, file);
  t.collisions = Count(m, {"collisions", "count"}, file);
  // fraction = scanned drivable cells / drivable cells, so the cells missed are whole.
  const int drivable = Count(m, {"coverage", "drivable_cells"}, file);
  t.missed_cells = drivable - std::lround(fraction * drivable);
  return t;
}

std::vector<TrialFigures> ReadSuiteTrials(const std::vector<std::string>& dirs) {
  std::vector<TrialFigures> trials;
  std::map<Key, std::string> seen;  // -> the folder it came from
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw core::InputError(dir + ": not a folder; give the --out folder of bench trials");
    }
    std::vector<fs::path> folders;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      if (e.is_directory() && fs::exists(e.path() / "metrics.json")) folders.push_back(e.path());
    }
    if (folders.empty()) {
      throw core::InputError(dir +
                             ": no trial folder (SCENE-seedN/metrics.json) inside; give the "
                             "--out folder of bench trials");
    }
    std::sort(folders.begin(), folders.end());
    for (const fs::path& folder : folders) {
      TrialFigures t = ReadTrialFigures((folder / "metrics.json").string());
      const auto [it, added] = seen.emplace(Key{t.scene, t.seed}, folder.string());
      if (!added) {
        throw core::InputError(folder.string() + ": " + t.scene + " seed " +
                               std::to_string(t.seed) + " is also in " + it->second +
                               "; give each trial once");
      }
      trials.push_back(std::move(t));
    }
  }
  std::sort(trials.begin(), trials.end(), [](const TrialFigures& a, const TrialFigures& b) {
    return std::tie(a.scene, a.seed) < std::tie(b.scene, b.seed);
  });
  return trials;
}

SeedRange RangeOf(const std::vector<double>& values) {
  SeedRange r;
  if (values.empty()) return r;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  r.min = *lo;
  r.max = *hi;
  double sum = 0.0;
  for (const double v : values) sum += v;
  r.mean = sum / static_cast<double>(values.size());
  return r;
}

bool SceneComparison::LosesCoverage() const {
  return coverage_before.mean - coverage_after.mean > coverage_before.range();
}

bool SceneComparison::DrivesFarther() const {
  return distance_after.mean - distance_before.mean > distance_before.range();
}

std::vector<SceneComparison> CompareSuites(const std::vector<TrialFigures>& before,
                                           const std::vector<TrialFigures>& after) {
  const std::map<Key, const TrialFigures*> a = ByKey(before), b = ByKey(after);
  // The trials of each scene that both runs hold, pair by pair in seed order.
  std::vector<std::vector<std::pair<const TrialFigures*, const TrialFigures*>>> pairs;
  for (const auto& [key, t0] : a) {
    const auto match = b.find(key);
    if (match == b.end()) continue;
    if (pairs.empty() || pairs.back().front().first->scene != key.first) pairs.emplace_back();
    pairs.back().emplace_back(t0, match->second);
  }
  if (pairs.empty()) {
    throw core::InputError("bench compare: no scene and seed is in both runs; nothing to compare");
  }
  std::vector<SceneComparison> scenes;
  for (const auto& scene : pairs) scenes.push_back(CompareScene(scene));
  return scenes;
}

}  // namespace autoscan::trial

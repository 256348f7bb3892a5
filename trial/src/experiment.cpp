#include "autoscan/trial/experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "autoscan/core/errors.h"
#include "autoscan/sim/lidar_spec.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/sim/yaml_fields.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/plan_files.h"
#include "file_hash.h"
#include "spec_paths.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;
using sim::detail::Fields;
using sim::detail::LocateNode;

const std::vector<std::string> kKeys = {
    "video_fps", "paths",   "rate",  "timeout", "kind",    "name",   "worlds",       "planners",
    "trackers",  "sensors", "seeds", "budget",  "budgets", "params", "combinations", "threads"};
constexpr std::size_t kMaxTrials = 100000;  // a grid beyond this is a typo, not an experiment

[[noreturn]] void FailAt(const YAML::Node& node, const std::string& file,
                         const std::string& message) {
  throw core::InputError(LocateNode(node, file) + ": " + message);
}

// A value as a list of scalars: one scalar, or a sequence of them (`where` names it).
std::vector<YAML::Node> Scalars(const YAML::Node& n, const std::string& file,
                                const std::string& where) {
  std::vector<YAML::Node> out;
  if (n.IsScalar()) out.push_back(n);
  if (n.IsSequence()) {
    for (const YAML::Node& item : n) {
      if (!item.IsScalar()) FailAt(item, file, where + " lists a value that is not a single value");
      out.push_back(item);
    }
    if (out.empty()) FailAt(n, file, where + " is an empty list: give at least one value");
  }
  if (!n.IsScalar() && !n.IsSequence()) FailAt(n, file, where + " must be a value or a list");
  return out;
}

std::vector<YAML::Node> Scalars(const Fields& f, const std::string& key) {
  return Scalars(f.Child(key), f.file(), key);
}

std::vector<std::string> Strings(const Fields& f, const std::string& key,
                                 const std::vector<std::string>& fallback) {
  if (!f.Has(key)) return fallback;
  std::vector<std::string> out;
  for (const YAML::Node& n : Scalars(f, key)) out.push_back(n.as<std::string>());
  return out;
}

// `seeds`: a list of whole numbers >= 0, or {first: A, last: B}.
std::vector<std::uint64_t> Seeds(const Fields& f) {
  if (!f.Has("seeds")) return {1};
  const YAML::Node n = f.Child("seeds");
  std::vector<std::uint64_t> seeds;
  const auto whole = [&](const YAML::Node& v) {
    double d = 0;
    try {
      d = v.as<double>();
    } catch (const YAML::Exception&) {
      FailAt(v, f.file(), "seeds: '" + v.as<std::string>() + "' is not a whole number");
    }
    if (!(d >= 0) || d != std::floor(d) || d > 1e15) {
      FailAt(v, f.file(), "seeds: " + v.as<std::string>() + " is not a whole number >= 0");
    }
    return static_cast<std::uint64_t>(d);
  };
  if (n.IsMap()) {
    const Fields range(n, f.file(), "seeds", {"first", "last"});
    const int first = range.Integer("first", 1, core::Range::AtLeast(0));
    const int last = range.Integer("last", first, core::Range::AtLeast(0));
    if (last < first) range.Fail("last", " is below first: nothing to run");
    for (int s = first; s <= last; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
    return seeds;
  }
  for (const YAML::Node& v : Scalars(f, "seeds")) seeds.push_back(whole(v));
  return seeds;
}

// A budget mapping with one key: time_s, distance_m or energy_wh.
Budget BudgetOf(const YAML::Node& n, const std::string& file, const std::string& where) {
  const Fields b(n, file, where, {"time_s", "distance_m", "energy_wh"});
  const std::vector<std::pair<std::string, BudgetKind>> kinds = {
      {"time_s", BudgetKind::kTime},
      {"distance_m", BudgetKind::kDistance},
      {"energy_wh", BudgetKind::kEnergy}};
  std::vector<Budget> given;
  for (const auto& [key, kind] : kinds) {
    if (b.Has(key)) given.push_back({kind, b.RequiredNumber(key, core::Range::Positive())});
  }
  if (given.size() != 1) b.Fail("", " must give exactly one of time_s, distance_m, energy_wh");
  return given.front();
}

std::vector<Budget> Budgets(const Fields& f) {
  if (f.Has("budget") && f.Has("budgets")) f.Fail("budgets", ": give budget or budgets, not both");
  if (f.Has("budget")) return {BudgetOf(f.Child("budget"), f.file(), "budget")};
  if (!f.Has("budgets")) return {Budget{}};
  const YAML::Node n = f.Child("budgets");
  if (!n.IsSequence() || n.size() == 0) f.Fail("budgets", " must be a non-empty list of budgets");
  std::vector<Budget> out;
  for (const YAML::Node& item : n) out.push_back(BudgetOf(item, f.file(), "budgets"));
  return out;
}

// One parameter setting: key -> value, parsed as `--param key=value` is.
using Setting = std::vector<std::pair<std::string, double>>;

std::pair<std::string, double> Assignment(const std::string& key, const YAML::Node& value,
                                          const std::string& file,
                                          const std::vector<core::ParamDoc>& docs) {
  try {
    return core::ParseAssignment(key + "=" + value.as<std::string>(), "params", docs);
  } catch (const core::InputError& e) {
    FailAt(value, file, e.what());
  }
}

// `params`: each key's values (one, a list, or {from, to, step}); their cross product, the
// first key varying slowest.
std::vector<Setting> Grid(const Fields& f, const std::vector<core::ParamDoc>& docs) {
  std::vector<Setting> grid = {{}};
  if (!f.Has("params")) return grid;
  const YAML::Node n = f.Child("params");
  if (!n.IsMap()) f.Fail("params", " must map parameter keys to values, lists or ranges");
  for (const auto& entry : n) {
    const std::string key = entry.first.as<std::string>();
    std::vector<std::pair<std::string, double>> values;
    if (entry.second.IsMap()) {
      const Fields r(entry.second, f.file(), "params." + key, {"from", "to", "step"});
      const double from = r.RequiredNumber("from"), to = r.RequiredNumber("to");
      const double step = r.RequiredNumber("step", core::Range::Positive());
      if (to < from) r.Fail("to", " is below from: an empty range");
      const auto count = static_cast<long>(std::floor((to - from) / step + 1e-9)) + 1;
      if (count > static_cast<long>(kMaxTrials)) r.Fail("step", " makes too many values");
      for (long k = 0; k < count; ++k) {
        YAML::Node v(from + static_cast<double>(k) * step);
        values.push_back(Assignment(key, v, f.file(), docs));
      }
    } else {
      for (const YAML::Node& v : Scalars(entry.second, f.file(), "params." + key)) {
        values.push_back(Assignment(key, v, f.file(), docs));
      }
    }
    std::vector<Setting> next;
    for (const Setting& s : grid) {
      for (const auto& v : values) {
        Setting more = s;
        more.push_back(v);
        next.push_back(std::move(more));
      }
    }
    grid = std::move(next);
    if (grid.size() > kMaxTrials) f.Fail("params", " makes too many combinations");
  }
  return grid;
}

// One listed setting: the parameters, and the planner it runs instead of `planners` (empty:
// every planner of the list).
struct Listed {
  std::string planner;
  Setting params;
};

// `combinations`: a list of settings, each key -> one value, crossed with the grid; an entry's
// `planner` key names the planner it runs (settings that belong to one planner beside others).
std::vector<Listed> Combinations(const Fields& f, const std::vector<core::ParamDoc>& docs) {
  if (!f.Has("combinations")) return {{}};
  const YAML::Node n = f.Child("combinations");
  if (!n.IsSequence() || n.size() == 0) {
    f.Fail("combinations", " must be a non-empty list of settings (key: value mappings)");
  }
  std::vector<Listed> out;
  for (const YAML::Node& item : n) {
    if (!item.IsMap()) FailAt(item, f.file(), "combinations: each entry maps keys to one value");
    Listed l;
    for (const auto& entry : item) {
      if (!entry.second.IsScalar()) {
        FailAt(entry.second, f.file(), "combinations: one value per key in an entry");
      }
      const std::string key = entry.first.as<std::string>();
      if (key == "planner") {
        l.planner = entry.second.as<std::string>();
        try {
          FindPlanner(l.planner);
        } catch (const core::InputError& e) {
          FailAt(entry.second, f.file(), std::string("combinations: planner: ") + e.what());
        }
        continue;
      }
      l.params.push_back(Assignment(key, entry.second, f.file(), docs));
    }
    out.push_back(std::move(l));
  }
  return out;
}

// "key=value;...": a choice by its name, a number in full precision.
std::string SettingText(const Setting& s, const std::vector<core::ParamDoc>& docs) {
  std::string text;
  for (const auto& [key, value] : s) {
    const core::ParamDoc* doc = core::FindDoc(docs, key);
    const auto index = static_cast<std::size_t>(value);
    std::string shown;
    if (doc != nullptr && index < doc->choices.size() && value == static_cast<double>(index)) {
      shown = doc->choices[index];
    } else {
      shown = core::FormatExact(value);
    }
    text.append(text.empty() ? "" : ";").append(key).append("=").append(shown);
  }
  return text;
}

// The world's (and a sensor's or path's file) contents go into the id, not their paths: each
// file read and hashed once however many trials name it.
class ContentHashes {
 public:
  const std::string& operator()(const std::string& path) {
    const auto [it, added] = hashes_.try_emplace(path);
    if (added) {
      std::error_code ec;
      it->second = fs::is_regular_file(path, ec) ? FileSha256(path) : path;
    }
    return it->second;
  }

 private:
  std::map<std::string, std::string> hashes_;
};

std::string TrialIdOf(const ExperimentTrial& t, const std::string& kind, ContentHashes& hashes) {
  nlohmann::json settings = {{"kind", kind}, {"params", t.settings}};
  std::string name;
  if (kind == "track") {
    const TrackingSpec& s = t.tracking;
    settings["world"] = hashes(s.world);
    settings["path"] = hashes(s.path_file);
    settings["tracker"] = s.tracker;
    settings["rate"] = s.rate;
    settings["timeout"] = s.timeout;
    name = t.world_name + "-" + t.path_name + "-" + s.tracker;
  } else {
    const TrialSpec& s = t.spec;
    settings["world"] = hashes(s.world);
    settings["sensor"] = s.sensor.empty() ? "" : hashes(s.sensor);
    settings["planner"] = s.planner;
    settings["tracker"] = s.tracker;
    settings["seed"] = s.seed;
    settings["budget"] = {BudgetKindName(s.budget.kind), s.budget.value};
    name = t.world_name + "-" + s.planner + "-seed" + std::to_string(s.seed);
  }
  return name + "-" + TextSha256(settings.dump()).substr(0, 8);
}

void CheckNames(const Fields& f, const std::vector<std::string>& planners,
                const std::vector<std::string>& trackers) {
  for (const std::string& p : planners) {
    try {
      FindPlanner(p);
    } catch (const core::InputError& e) {
      f.Fail("planners", std::string(": ") + e.what());
    }
  }
  for (const std::string& t : trackers) {
    try {
      FindTracker(t);
    } catch (const core::InputError& e) {
      f.Fail("trackers", std::string(": ") + e.what());
    }
  }
}

void CheckWorlds(const Fields& f, const std::vector<std::string>& worlds,
                 const std::vector<std::string>& sensors) {
  for (const std::string& w : worlds) {
    std::error_code ec;
    if (!fs::is_regular_file(w, ec)) {
      f.Fail("worlds", ": " + w +
                           ": not found beside the spec, in autoscan's data folder (worlds/...) or "
                           "from the current directory");
    }
    try {
      const sim::WorldSpec world = sim::LoadWorldSpec(w);
      for (const std::string& s : sensors) sim::SensorFor(world, s);
    } catch (const core::InputError& e) {
      f.Fail("worlds", std::string(": ") + e.what());
    }
  }
}

}  // namespace

namespace {

// What both kinds read: the worlds, the trackers, the settings (listed x grid).
struct Common {
  std::vector<std::string> worlds, trackers;
  std::vector<Listed> settings;  // each listed setting crossed with the grid
  std::vector<core::ParamDoc> docs;
  ContentHashes hashes;
};

// Runs a trial's check; its error is the settings' (params, or combinations alone).
template <class Check>
void SettingsChecked(const Fields& f, const Check& check) {
  try {
    check();
  } catch (const core::InputError& err) {
    f.Fail(f.Has("params") || !f.Has("combinations") ? "params" : "combinations",
           std::string(": ") + err.what());
  }
}

void ExpandRuns(const Fields& f, Common& c, Experiment& e) {
  const fs::path dir = fs::path(f.file()).parent_path();
  std::vector<std::string> sensors;
  for (const std::string& s : Strings(f, "sensors", {""})) {
    sensors.push_back(s.empty() ? s : ResolveSpecPath(s, dir));
  }
  const std::vector<std::string> listed = Strings(f, "planners", {"paper"});
  CheckNames(f, listed, {});
  // The list's planners, then those only a combination names, each once.
  std::vector<std::string> planners = listed;
  for (const Listed& l : c.settings) {
    if (!l.planner.empty() &&
        std::find(planners.begin(), planners.end(), l.planner) == planners.end()) {
      planners.push_back(l.planner);
    }
  }
  // Whether the planner runs the setting: the one it names, else every planner of the list.
  const auto runs = [&](const std::string& planner, const Listed& l) {
    return l.planner.empty() ? std::find(listed.begin(), listed.end(), planner) != listed.end()
                             : l.planner == planner;
  };
  const std::vector<std::uint64_t> seeds = Seeds(f);
  const std::vector<Budget> budgets = Budgets(f);
  CheckWorlds(f, c.worlds, sensors);
  const std::size_t total = c.worlds.size() * sensors.size() * planners.size() * c.trackers.size() *
                            budgets.size() * c.settings.size() * seeds.size();
  if (total > kMaxTrials) f.Fail("", ": " + std::to_string(total) + " trials is too many");
  for (const std::string& world : c.worlds) {
    for (const std::string& sensor : sensors) {
      for (const std::string& planner : planners) {
        for (const std::string& tracker : c.trackers) {
          for (const Budget& budget : budgets) {
            for (const Listed& l : c.settings) {
              if (!runs(planner, l)) continue;
              const Setting& setting = l.params;
              for (const std::uint64_t seed : seeds) {
                ExperimentTrial t;
                t.world_name = fs::path(world).stem().string();
                t.spec.world = world;
                t.spec.sensor = sensor;
                t.spec.planner = planner;
                t.spec.tracker = tracker;
                t.spec.budget = budget;
                t.spec.params = setting;
                t.spec.seed = seed;
                t.settings = SettingText(setting, c.docs);
                SettingsChecked(f, [&] { ValidateSpec(t.spec); });
                t.id = TrialIdOf(t, e.kind, c.hashes);
                e.trials.push_back(std::move(t));
              }
            }
          }
        }
      }
    }
  }
}

// A tracking run's settings: the tracker's keys, and localization.* for its belief.
void ApplyTrackingSetting(const Setting& setting, TrackingSpec& spec) {
  static const std::string kLocalization = "localization.";
  for (const auto& [key, value] : setting) {
    if (key.rfind(kLocalization, 0) == 0) {
      LocalizationParamTable().Set(spec.localization, key.substr(kLocalization.size()), value);
    } else {
      spec.params.emplace_back(key, value);
    }
  }
}

void ExpandTracks(const Fields& f, Common& c, Experiment& e) {
  for (const char* key : {"planners", "sensors", "seeds", "budget", "budgets", "video_fps"}) {
    if (f.Has(key)) f.Fail(key, ": a track experiment drives given paths; leave it out");
  }
  for (const Listed& l : c.settings) {
    if (!l.planner.empty())
      f.Fail("combinations", ": planner: a track experiment plans nothing; leave it out");
  }
  if (!f.Has("paths")) f.Fail("", ": no paths: give paths: [PATH.csv, ...]");
  const fs::path dir = fs::path(f.file()).parent_path();
  std::vector<std::pair<std::string, std::vector<Eigen::Vector2d>>> paths;
  for (const std::string& p : Strings(f, "paths", {})) {
    const std::string file = ResolveSpecPath(p, dir);
    std::vector<Eigen::Vector2d> points;
    try {
      for (const Eigen::Vector3d& q : ReadPathCsv(file)) points.push_back(q.head<2>());
    } catch (const core::InputError& err) {
      f.Fail("paths", std::string(": ") + err.what());
    }
    paths.emplace_back(file, std::move(points));
  }
  const TrackingSpec defaults;
  const double rate = f.Number("rate", defaults.rate, core::Range::Positive());
  const double timeout = f.Number("timeout", defaults.timeout, core::Range::Positive());
  CheckWorlds(f, c.worlds, {""});
  for (const std::string& world : c.worlds) {
    for (const auto& [path_file, path] : paths) {
      for (const std::string& tracker : c.trackers) {
        for (const Listed& l : c.settings) {
          const Setting& setting = l.params;
          ExperimentTrial t;
          t.world_name = fs::path(world).stem().string();
          t.path_name = fs::path(path_file).stem().string();
          t.tracking.world = world;
          t.tracking.path_file = path_file;
          t.tracking.path = path;
          t.tracking.tracker = tracker;
          t.tracking.rate = rate;
          t.tracking.timeout = timeout;
          t.settings = SettingText(setting, c.docs);
          SettingsChecked(f, [&] {
            ApplyTrackingSetting(setting, t.tracking);
            ValidateTrackingSpec(t.tracking);
          });
          t.id = TrialIdOf(t, e.kind, c.hashes);
          e.trials.push_back(std::move(t));
        }
      }
    }
  }
}

}  // namespace

static Experiment LoadExperimentUnguarded(const std::string& file) {
  const YAML::Node root = sim::detail::LoadYamlFile(file);
  const Fields f(root, file, "experiment", kKeys);
  Experiment e;
  e.file = file;
  e.kind = f.RequiredString("kind");
  if (e.kind != "run" && e.kind != "track") {
    f.Fail("kind", ": '" + e.kind + "' is not a kind this version runs; use run or track");
  }
  e.name = f.String("name", fs::path(file).stem().string());
  e.threads = f.Integer("threads", 0, core::Range::AtLeast(0));
  e.video_fps = f.Integer("video_fps", 0, core::Range::Closed(0, 240));
  const fs::path dir = fs::path(file).parent_path();
  if (!f.Has("worlds")) f.Fail("", ": no worlds: give worlds: [FILE, ...]");
  Common c;
  for (const std::string& w : Strings(f, "worlds", {})) c.worlds.push_back(ResolveSpecPath(w, dir));
  c.trackers = Strings(f, "trackers", {"pure-pursuit"});
  CheckNames(f, {}, c.trackers);
  c.docs = AllParamDocs();
  const std::vector<Setting> grid = Grid(f, c.docs);
  for (const Listed& l : Combinations(f, c.docs)) {
    for (const Setting& g : grid) {
      Listed crossed = l;
      crossed.params.insert(crossed.params.end(), g.begin(), g.end());
      c.settings.push_back(std::move(crossed));
    }
  }
  if (e.kind == "run") {
    ExpandRuns(f, c, e);
  } else {
    ExpandTracks(f, c, e);
  }
  // Two entries with the same settings (a world listed twice) would share a folder.
  std::map<std::string, std::size_t> seen;
  for (const ExperimentTrial& t : e.trials) {
    if (++seen[t.id] > 1) f.Fail("", ": two trials have the same settings (" + t.id + ")");
  }
  return e;
}

Experiment LoadExperiment(const std::string& file) {
  return sim::detail::ReadingYaml(file, [&] { return LoadExperimentUnguarded(file); });
}

std::string ExperimentTrialDir(const std::string& out, const ExperimentTrial& trial) {
  return (fs::path(out) / "trials" / trial.id).string();
}

}  // namespace autoscan::trial

#include "autoscan/trial/tracker_settings.h"

#include <algorithm>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/errors.h"
#include "autoscan/sim/yaml_fields.h"
#include "autoscan/trial/path_tracker.h"
#include "tracker_keys.h"

namespace autoscan::trial {
namespace {

using sim::detail::Fields;

}  // namespace

static TrackerSettings ReadTrackerSettingsUnguarded(const std::string& file) {
  const YAML::Node root = sim::detail::LoadYamlFile(file);
  const Fields f(root, file, "settings", {"tracker", "params"});
  TrackerSettings s;
  s.tracker = f.RequiredString("tracker");
  const TrackerEntry* entry = nullptr;
  std::vector<std::string> names;
  for (const TrackerEntry* t : Trackers()) {
    if (t->name == s.tracker) entry = t;
    names.push_back(t->name);
  }
  if (entry == nullptr) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    f.Fail("tracker", " = '" + s.tracker + "': unknown tracker" +
                          core::DidYouMeanSuffix(s.tracker, names) + " (one of " + list + ")");
  }
  if (!f.Has("params")) return s;
  const YAML::Node map = f.Child("params");
  if (!map.IsMap()) f.Fail("params", ": must map parameter keys to numbers");
  std::vector<std::string> keys;
  for (const auto& item : map) keys.push_back(item.first.as<std::string>());
  const Fields params(map, file, "params", keys);
  const std::vector<core::ParamDoc> docs = entry->docs();
  for (const std::string& key : keys) {
    const core::ParamDoc& doc = TrackerKeyDoc(params, key, docs, entry->name);
    const double v = TrackerKeyValue(params, key, doc);
    s.params.emplace_back(key, v);
  }
  try {
    entry->resolve(s.params);  // the rules between keys (e.g. min <= max)
  } catch (const core::InputError& e) {
    f.Fail("params", std::string(": ") + e.what());
  }
  return s;
}

TrackerSettings ReadTrackerSettings(const std::string& file) {
  return sim::detail::ReadingYaml(file, [&] { return ReadTrackerSettingsUnguarded(file); });
}

std::string TrackerSettingsYaml(const TrackerSettings& settings, const std::string& comment) {
  std::string text;
  std::size_t at = 0;
  while (!comment.empty() && at <= comment.size()) {
    const std::size_t end = std::min(comment.find('\n', at), comment.size());
    text += "# " + comment.substr(at, end - at) + "\n";
    at = end + 1;
  }
  text += "tracker: " + settings.tracker + "\n";
  if (settings.params.empty()) return text + "params: {}\n";
  text += "params:\n";
  const std::vector<core::ParamDoc> docs = FindTracker(settings.tracker).docs();
  for (const auto& [key, value] : settings.params) {
    const core::ParamDoc* doc = core::FindDoc(docs, key);
    const bool choice = doc != nullptr && doc->type == core::ParamType::kChoice;
    text += "  " + key + ": " +
            (choice ? core::FormatValue(*doc, value) : core::FormatExact(value)) + "\n";
  }
  return text;
}

void ApplyTrackerSettings(const std::string& file, bool tracker_given, std::string& tracker,
                          ParamOverrides& params) {
  const TrackerSettings s = ReadTrackerSettings(file);
  if (tracker_given && tracker != s.tracker) {
    throw core::InputError("--tracker " + tracker + ": " + file + " holds the params of tracker '" +
                           s.tracker + "'; leave --tracker out or give that one");
  }
  tracker = s.tracker;
  ParamOverrides merged = s.params;
  merged.insert(merged.end(), params.begin(), params.end());
  params = std::move(merged);
}

}  // namespace autoscan::trial

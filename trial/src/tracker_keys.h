#pragma once
// A tracker's parameter named in a YAML file (tracker settings, a tuning spec).

#include <string>
#include <vector>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/params.h"
#include "autoscan/sim/yaml_fields.h"

namespace autoscan::trial {

/// The doc of `key` among tracker `tracker`'s `docs`; else fails on `f`'s field `key` with the
/// closest key.
inline const core::ParamDoc& TrackerKeyDoc(const sim::detail::Fields& f, const std::string& key,
                                           const std::vector<core::ParamDoc>& docs,
                                           const std::string& tracker) {
  const core::ParamDoc* doc = core::FindDoc(docs, key);
  if (doc == nullptr) {
    std::vector<std::string> keys;
    for (const core::ParamDoc& d : docs) keys.push_back(d.key);
    f.Fail(key, ": not a parameter of tracker '" + tracker + "'" +
                    core::DidYouMeanSuffix(key, keys) + "; `autoscan params` lists its keys");
  }
  return *doc;
}

/// The value `f` gives `key` (described by `doc`): one finite number, or a choice's name, within
/// the key's range; else fails naming the file, line and key.
inline double TrackerKeyValue(const sim::detail::Fields& f, const std::string& key,
                              const core::ParamDoc& doc) {
  const YAML::Node value = f.Child(key);
  if (!value.IsScalar()) f.Fail(key, ": must be one number");
  double v = 0.0;
  try {
    v = core::ParseValue(doc, value.as<std::string>(), f.where() + "." + key);
  } catch (const core::InputError& e) {
    throw core::InputError(sim::detail::LocateNode(value, f.file()) + ": " + e.what());
  }
  if (!doc.range.Accepts(v)) {
    f.Fail(key, " = " + value.as<std::string>() + ": must be " + doc.range.Describe());
  }
  return v;
}

}  // namespace autoscan::trial

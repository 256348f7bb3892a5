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

}  // namespace autoscan::trial

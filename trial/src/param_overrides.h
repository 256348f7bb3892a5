#pragma once
// Applying parameter overrides to one params struct through its table.

#include <string>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/params.h"
#include "autoscan/trial/scanning_planner.h"

namespace autoscan::trial {

/// Whether `key` starts with `prefix`.
inline bool HasPrefix(const std::string& key, const std::string& prefix) {
  return key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0;
}

/// `params` with every override under `prefix` applied in order, then validated. Throws
/// core::InputError for an unknown key under the prefix (with the closest key) or a bad value,
/// naming it as a --param.
template <class P>
P ApplyOverrides(const core::ParamTable<P>& table, const std::string& prefix,
                 const ParamOverrides& overrides, P params = {}) {
  for (const auto& [key, value] : overrides) {
    if (!prefix.empty() && !HasPrefix(key, prefix)) continue;
    const std::string own = key.substr(prefix.size());
    if (!table.Has(own)) {
      if (prefix.empty()) continue;  // a table of several prefixes: the caller checks the rest
      throw core::InputError("--param " + key + ": unknown key" +
                             core::DidYouMeanSuffix(key, table.Keys(prefix)) +
                             "; `autoscan params` lists the keys");
    }
    try {
      table.Set(params, own, value, prefix);
    } catch (const core::InputError& e) {
      throw core::InputError(std::string("--param ") + e.what());
    }
  }
  try {
    table.Validate(params, prefix);
  } catch (const core::InputError& e) {
    throw core::InputError(std::string("--param ") + e.what());
  }
  return params;
}

}  // namespace autoscan::trial

#pragma once
// Where a file named in a spec (an experiment's, a tuning run's) is.

#include <filesystem>
#include <string>

#include "autoscan/sim/world_spec.h"

namespace autoscan::trial {

/// A relative path: against the spec's folder where the file is there, else against autoscan's
/// data folder (worlds/..., robots/...), else as given (the current directory).
inline std::string ResolveSpecPath(const std::string& path, const std::filesystem::path& spec_dir) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute()) return path;
  for (const fs::path& base : {spec_dir, fs::path(sim::DataDir())}) {
    std::error_code ec;
    if (fs::is_regular_file(base / p, ec)) return (base / p).lexically_normal().string();
  }
  return path;
}

}  // namespace autoscan::trial

#pragma once
// The report scripts under tools/ (matplotlib plots of an experiment or a tuning run).

#include <string>
#include <vector>

namespace autoscan::app {

/// Runs tools/SCRIPT from autoscan's data folder with `args` through Debian's python3 (where
/// python3-matplotlib installs), else the python3 on PATH; returns what it printed. A script's
/// one-line "autoscan: error: ..." becomes a core::InputError, any other failure a core::Error.
std::string RunReportScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace autoscan::app

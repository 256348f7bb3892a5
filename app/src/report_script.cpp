#include "report_script.h"

#include <filesystem>

#include "autoscan/core/errors.h"
#include "autoscan/sim/world_spec.h"
#include "subprocess.h"

namespace autoscan::app {

namespace fs = std::filesystem;

std::string RunReportScript(const std::string& script, const std::vector<std::string>& args) {
  const fs::path file = fs::path(sim::DataDir()) / "tools" / script;
  if (!fs::is_regular_file(file)) {
    throw core::InputError(file.string() + ": the report's script is missing (reinstall)");
  }
  std::error_code ec;
  const std::string python = fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
  std::vector<std::string> argv = {python, file.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandOutput r = RunProgram(argv);
  if (r.code == 0) return r.output;
  std::string message = r.output;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  const std::string prefix = "autoscan: error: ";
  if (message.rfind(prefix, 0) == 0 && message.find('\n') == std::string::npos) {
    throw core::InputError(message.substr(prefix.size()));
  }
  throw core::Error(script + " failed: " + message);
}

}  // namespace autoscan::app

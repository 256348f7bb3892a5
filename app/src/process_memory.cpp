#include "process_memory.h"

#include <fstream>
#include <sstream>
#include <string>

#include "autoscan/core/errors.h"

namespace autoscan::app {

ProcessMemory ReadProcessMemory() {
  std::ifstream status("/proc/self/status");
  if (!status) throw core::Error("/proc/self/status: cannot be read (memory figures need Linux)");
  ProcessMemory m;
  bool rss = false, peak = false;
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream fields(line);
    std::string key;
    std::size_t kib = 0;
    if (!(fields >> key >> kib)) continue;
    if (key == "VmRSS:") m.resident_bytes = kib * 1024, rss = true;
    if (key == "VmHWM:") m.peak_bytes = kib * 1024, peak = true;
  }
  if (!rss || !peak) throw core::Error("/proc/self/status: no VmRSS or VmHWM line");
  return m;
}

}  // namespace autoscan::app

#pragma once
// This process's memory as the kernel counts it (Linux /proc/self/status).

#include <cstddef>

namespace autoscan::app {

struct ProcessMemory {
  std::size_t resident_bytes = 0;  // VmRSS: pages in memory now
  std::size_t peak_bytes = 0;      // VmHWM: the most resident so far
};

/// Reads /proc/self/status; throws core::Error where it cannot be read (not Linux).
ProcessMemory ReadProcessMemory();

}  // namespace autoscan::app

#pragma once
/// Atomic output files: write to a temporary sibling, then rename over the target.

#include <string>
#include <string_view>

namespace autoscan::sim {

/// Writes `content` to `path` so that readers see either the old file or the complete new
/// one, never a partial file. Throws InputError when the path cannot be written, SimError when
/// the write itself fails (disk full).
void WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace autoscan::sim

#pragma once
/// Atomic output files: write to a temporary sibling, then rename over the target.

#include <string>
#include <string_view>

namespace autoscan::sim {

/// Writes `content` to `path` so that readers see either the old file or the complete new
/// one, never a partial file. Throws SimError when the directory is not writable.
void WriteFileAtomically(const std::string& path, std::string_view content);

}  // namespace autoscan::sim

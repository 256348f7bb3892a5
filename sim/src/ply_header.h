#pragma once
// What autoscan checks in a PLY file before PCL reads it: that every element's count fits the
// bytes the file holds, so that a lying header is one line instead of an allocation of its count
// (PCL's reader sizes its cloud by the header first).

#include <string>

namespace autoscan::sim::detail {

// Throws core::InputError naming the file, the element and the fix.
void CheckPlyFile(const std::string& path);

}  // namespace autoscan::sim::detail

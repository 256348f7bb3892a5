#pragma once
/// The version autoscan was built as.

#include <string>

namespace autoscan::core {

/// "autoscan 0.1.0".
std::string VersionString();

}  // namespace autoscan::core

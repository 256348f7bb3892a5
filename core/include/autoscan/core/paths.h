#pragma once
/// File paths as the inputs name them.

#include <filesystem>
#include <string>

namespace autoscan::core {

/// `p` without its `.` and `..` parts where that still names the same file, else (a `..` after
/// a symbolic link to a folder, where the lexical form would name another place) its canonical
/// form.
std::string TidyPath(const std::filesystem::path& p);

}  // namespace autoscan::core

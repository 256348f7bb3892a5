// Where the shipped worlds, robots and sensor presets are: found from the library's own place,
// so that an installed tree works wherever it is moved, and the source tree serves only a build
// that has not been installed.

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "autoscan/sim/world_spec.h"

#ifndef AUTOSCAN_LIB_TO_DATA_DIR
#define AUTOSCAN_LIB_TO_DATA_DIR "../share/autoscan"
#endif
#ifndef AUTOSCAN_BUILD_DIR
#define AUTOSCAN_BUILD_DIR ""
#endif
#ifndef AUTOSCAN_SOURCE_DATA_DIR
#define AUTOSCAN_SOURCE_DATA_DIR ""
#endif

namespace autoscan::sim {
namespace {

namespace fs = std::filesystem;

// This library's file, as the dynamic linker loaded it.
fs::path LibraryFile() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&DataDir), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : file;
}

bool HoldsData(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "robots", ec) && fs::is_directory(dir / "worlds", ec);
}

// Whether `file` lies inside `dir`.
bool Inside(const fs::path& file, const fs::path& dir) {
  const fs::path relative = file.lexically_relative(dir);
  return !dir.empty() && !relative.empty() && *relative.begin() != "..";
}

}  // namespace

std::string DataDir() {
  if (const char* env = std::getenv("AUTOSCAN_DATA_DIR"); env != nullptr && *env != '\0') {
    return env;
  }
  const fs::path library = LibraryFile();
  if (!library.empty()) {
    const fs::path installed =
        (library.parent_path() / AUTOSCAN_LIB_TO_DATA_DIR).lexically_normal();
    if (HoldsData(installed)) return installed.string();
    std::error_code ec;
    const fs::path build = fs::weakly_canonical(AUTOSCAN_BUILD_DIR, ec);
    if (Inside(library, build) && HoldsData(AUTOSCAN_SOURCE_DATA_DIR)) {
      return AUTOSCAN_SOURCE_DATA_DIR;
    }
  }
  return ".";
}

}  // namespace autoscan::sim

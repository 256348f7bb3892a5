#include "autoscan/core/version.h"

#ifndef AUTOSCAN_VERSION
#define AUTOSCAN_VERSION "unknown"
#endif

namespace autoscan::core {

std::string VersionString() { return std::string("autoscan ") + AUTOSCAN_VERSION; }

}  // namespace autoscan::core

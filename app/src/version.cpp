#include "commands.h"

#ifndef AUTOSCAN_VERSION
#define AUTOSCAN_VERSION "unknown"
#endif

namespace autoscan::app {

std::string VersionString() { return std::string("autoscan ") + AUTOSCAN_VERSION; }

}  // namespace autoscan::app

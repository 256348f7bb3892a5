// The libFuzzer executable of the fuzz preset: AUTOSCAN_FUZZ_TARGET=NAME says which parser it
// fuzzes (tools/fuzz.sh runs one per fuzz/corpus/NAME/).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const autoscan::fuzz::Target& target = []() -> const autoscan::fuzz::Target& {
    const char* name = std::getenv("AUTOSCAN_FUZZ_TARGET");
    if (name == nullptr) {
      std::fprintf(stderr, "autoscan fuzz: set AUTOSCAN_FUZZ_TARGET to a target's name\n");
      std::abort();
    }
    return autoscan::fuzz::FindTarget(name);
  }();
  autoscan::fuzz::RunOne(target, data, size);
  return 0;
}

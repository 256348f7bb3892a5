#pragma once
// The parsers of the files a user brings, one fuzz target each (docs/reliability.md): the fuzz
// preset's libFuzzer executables and the ordinary build's replay test run the same functions.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace autoscan::fuzz {

struct Target {
  const char* name;       // AUTOSCAN_FUZZ_TARGET, fuzz/corpus/NAME/
  const char* extension;  // of the scratch file the bytes are written to (".yaml", ".pcd")
  void (*parse)(const std::string& path);
};

/// Every target.
const std::vector<Target>& Targets();
/// The target called `name`; aborts on an unknown one (a build mistake).
const Target& FindTarget(const std::string& name);

/// Writes the bytes to this process's scratch file for `target` and parses it. A
/// core::InputError is the expected answer to a bad file and is swallowed; anything else (another
/// exception, a crash, a sanitizer report) is a finding and escapes.
void RunOne(const Target& target, const std::uint8_t* data, std::size_t size);

}  // namespace autoscan::fuzz

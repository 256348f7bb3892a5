#pragma once
// SHA-256 of a file's bytes, in hex: spec.json records the inputs a trial read this way.

#include <string>

namespace autoscan::trial {

/// Lower-case hex SHA-256 of the file's contents. Throws core::InputError when it cannot be read.
std::string FileSha256(const std::string& path);

}  // namespace autoscan::trial

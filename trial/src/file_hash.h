#pragma once
// SHA-256 in hex: of a file's bytes (spec.json records the inputs a trial read this way) and of
// a text (an experiment's trial ids).

#include <string>

namespace autoscan::trial {

/// Lower-case hex SHA-256 of the file's contents. Throws core::InputError when it cannot be read.
std::string FileSha256(const std::string& path);
/// Lower-case hex SHA-256 of `text`'s bytes.
std::string TextSha256(const std::string& text);

}  // namespace autoscan::trial

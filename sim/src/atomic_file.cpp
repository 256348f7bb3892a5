#include "autoscan/sim/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "autoscan/sim/errors.h"

namespace autoscan::sim {

void WriteFileAtomically(const std::string& path, std::string_view content) {
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    // A path the user cannot write to is bad input (exit code 2), not an internal failure.
    throw InputError(path + ": cannot write (" + std::strerror(errno) +
                     "); check that the folder exists and is writable");
  }
  const bool written = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  const bool closed = std::fclose(file) == 0;
  if (!written || !flushed || !closed) {
    std::remove(temp.c_str());
    throw SimError(path + ": write failed (" + std::strerror(errno) + "); is the disk full?");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw SimError(path + ": cannot move the finished file into place (" + ec.message() + ")");
  }
}

}  // namespace autoscan::sim

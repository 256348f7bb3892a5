#include "autoscan/core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "autoscan/core/errors.h"

namespace autoscan::core {

namespace fs = std::filesystem;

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
    throw Error(path + ": write failed (" + std::strerror(errno) + "); is the disk full?");
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw Error(path + ": cannot move the finished file into place (" + ec.message() + ")");
  }
}

StagedDir::StagedDir(std::string final_dir, bool replace) : final_dir_(std::move(final_dir)) {
  while (final_dir_.size() > 1 && final_dir_.back() == '/') final_dir_.pop_back();
  if (fs::exists(final_dir_) && !(fs::is_directory(final_dir_) && fs::is_empty(final_dir_)) &&
      !replace) {
    throw InputError("--out " + final_dir_ +
                     ": already exists and is not empty; choose another folder or pass --force");
  }
  const fs::path parent = fs::absolute(final_dir_).parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  // Hidden sibling ".NAME.partial.PID" (built by appends: GCC 12 warns wrongly on "." + str).
  std::string staging_name(".");
  staging_name.append(fs::path(final_dir_).filename().string()).append(".partial.");
  staging_name.append(std::to_string(::getpid()));
  staging_dir_ = (parent / staging_name).string();
  fs::remove_all(staging_dir_, ec);
  if (!fs::create_directory(staging_dir_, ec)) {
    throw Error("--out " + final_dir_ + ": cannot create a folder in " + parent.string() + " (" +
                ec.message() + ")");
  }
}

StagedDir::~StagedDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_dir_, ec);
  }
}

std::string StagedDir::File(const std::string& name) const {
  return (fs::path(staging_dir_) / name).string();
}

void StagedDir::Commit() {
  std::error_code ec;
  if (fs::exists(final_dir_)) fs::remove_all(final_dir_, ec);
  fs::rename(staging_dir_, final_dir_, ec);
  if (ec) {
    throw Error("--out " + final_dir_ + ": cannot move the results into place (" + ec.message() +
                ")");
  }
  committed_ = true;
}

}  // namespace autoscan::core

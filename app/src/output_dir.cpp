#include "output_dir.h"

#include <unistd.h>

#include <filesystem>

#include "autoscan/sim/errors.h"

namespace autoscan::app {

namespace fs = std::filesystem;

StagedOutputDir::StagedOutputDir(std::string final_dir, bool overwrite)
    : final_dir_(std::move(final_dir)) {
  while (final_dir_.size() > 1 && final_dir_.back() == '/') final_dir_.pop_back();
  if (fs::exists(final_dir_) && !(fs::is_directory(final_dir_) && fs::is_empty(final_dir_)) &&
      !overwrite) {
    throw sim::InputError(
        "--out " + final_dir_ +
        ": already exists and is not empty; choose another folder or pass --overwrite");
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
    throw sim::SimError("--out " + final_dir_ + ": cannot create a folder in " + parent.string() +
                        " (" + ec.message() + ")");
  }
}

StagedOutputDir::~StagedOutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_dir_, ec);
  }
}

std::string StagedOutputDir::File(const std::string& name) const {
  return (fs::path(staging_dir_) / name).string();
}

void StagedOutputDir::Commit() {
  std::error_code ec;
  if (fs::exists(final_dir_)) fs::remove_all(final_dir_, ec);
  fs::rename(staging_dir_, final_dir_, ec);
  if (ec)
    throw sim::SimError("--out " + final_dir_ + ": cannot move the results into place (" +
                        ec.message() + ")");
  committed_ = true;
}

}  // namespace autoscan::app

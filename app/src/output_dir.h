#pragma once
// A trial's output folder, built next to its final place and moved there when complete, so
// that a failed run leaves no folder behind.

#include <string>

namespace autoscan::app {

class StagedOutputDir {
 public:
  /// Refuses a non-empty existing `final_dir` unless `overwrite`. Creates the staging folder.
  /// Throws sim::InputError on refusal, sim::SimError when the parent is not writable.
  StagedOutputDir(std::string final_dir, bool overwrite);
  /// Removes the staging folder unless Commit() ran.
  ~StagedOutputDir();
  StagedOutputDir(const StagedOutputDir&) = delete;
  StagedOutputDir& operator=(const StagedOutputDir&) = delete;

  /// Path of a file inside the staging folder.
  std::string File(const std::string& name) const;
  /// Moves the staging folder to the final place (replacing an old one when allowed).
  void Commit();

 private:
  std::string final_dir_;
  std::string staging_dir_;
  bool committed_ = false;
};

}  // namespace autoscan::app

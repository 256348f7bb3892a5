#pragma once
/// Output that is never seen half-written: single files written to a temporary sibling and
/// renamed over the target, and output folders built beside their final place and moved there
/// when complete.

#include <string>
#include <string_view>

namespace autoscan::core {

/// Writes `content` to `path` so that readers see either the old file or the complete new one,
/// never a partial file. Throws InputError when the path cannot be written, Error when the write
/// itself fails (disk full).
void WriteFileAtomically(const std::string& path, std::string_view content);

/// An output folder built as a hidden sibling (".NAME.partial.PID") and renamed into place by
/// Commit(), so that a run that fails leaves no folder behind.
class StagedDir {
 public:
  /// Refuses an existing non-empty `final_dir` unless `replace` (InputError naming --force).
  /// Creates the staging folder; throws Error when the parent is not writable.
  StagedDir(std::string final_dir, bool replace);
  /// Removes the staging folder unless Commit() ran.
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  /// Path of a file inside the staging folder.
  std::string File(const std::string& name) const;
  /// The staging folder itself.
  const std::string& path() const { return staging_dir_; }
  /// Moves the staging folder to the final place (replacing an old one when allowed).
  void Commit();

 private:
  std::string final_dir_;
  std::string staging_dir_;
  bool committed_ = false;
};

}  // namespace autoscan::core

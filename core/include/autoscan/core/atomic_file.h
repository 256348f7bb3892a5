#pragma once
/// Output that is never seen half-written: single files written to a temporary sibling and
/// renamed over the target, and output folders built beside their final place and moved there
/// when complete.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace autoscan::core {

/// Writes `content` to `path` so that readers see either the old file or the complete new one,
/// never a partial file. Throws InputError when the path cannot be written, Error when the write
/// itself fails (disk full).
void WriteFileAtomically(const std::string& path, std::string_view content);

/// Who builds a staging folder: host, boot and process, so that the folder's owner can be known
/// where several machines share the output folder (a cluster) and after a reboot.
struct StagingOwner {
  std::string host;  // gethostname, anything but [A-Za-z0-9-] made '-'
  std::string boot;  // the kernel's boot id, its first 8 hex digits
  long pid = 0;

  static StagingOwner Here();
  /// "HOST.BOOT.PID", the end of a staging folder's name.
  std::string Suffix() const;
  /// The owner a Suffix() names; nullopt for any other text (an older ".NAME.partial.PID").
  static std::optional<StagingOwner> Parse(const std::string& suffix);
};

/// Removes the staging folders of `final_dir` (".NAME.partial.HOST.BOOT.PID" beside it) left by
/// runs of this host that are gone (another boot, or no such process); returns their paths.
/// Other hosts' folders and names of any other form are left alone.
std::vector<std::string> RemoveStaleStaging(const std::string& final_dir,
                                            const StagingOwner& here = StagingOwner::Here());

/// An output folder built as a hidden sibling (".NAME.partial.HOST.BOOT.PID") and renamed into
/// place by Commit(), so that a run that fails leaves no folder behind. A run killed outright
/// (SIGKILL) cannot clean up: the next StagedDir for the same folder on the same host removes
/// its staging folder and says so on stderr.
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

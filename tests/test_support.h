#pragma once
// Paths and scratch files for the tests.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace autoscan::test {

inline std::string SourcePath(const std::string& relative) {
  return (std::filesystem::path(AUTOSCAN_TEST_SOURCE_DIR) / relative).string();
}

inline std::string ReferencePath(const std::string& relative) {
  return (std::filesystem::path(AUTOSCAN_TEST_REFERENCE_DIR) / relative).string();
}

/// Whether the third-party reference files (Clearpath's Husky and worlds) are beside the project:
/// on the team's machines and in CI, not in a user's clone.
inline bool HaveReferenceFiles() {
  return std::filesystem::is_directory(AUTOSCAN_TEST_REFERENCE_DIR);
}

/// Skips a test of the third-party reference files, with a one-line reason, where they are absent.
#define AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES()                                               \
  if (!::autoscan::test::HaveReferenceFiles())                                                \
  GTEST_SKIP() << "the third-party reference files (../shared/reference beside the project) " \
                  "are not here; the tests of the project's own files cover the same loaders"

/// A fresh folder under the system temp dir, removed with the object.
class ScratchDir {
 public:
  ScratchDir() {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("autoscan_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string Path(const std::string& name) const { return (path_ / name).string(); }
  std::string Write(const std::string& name, const std::string& content) const {
    const std::string p = Path(name);
    std::filesystem::create_directories(std::filesystem::path(p).parent_path());
    std::ofstream(p) << content;
    return p;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Runs `body` and returns the message of the exception of type E it throws ("" if none).
template <typename E, typename F>
std::string ErrorOf(F&& body) {
  try {
    body();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace autoscan::test

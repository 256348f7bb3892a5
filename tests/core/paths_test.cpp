#include "autoscan/core/paths.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"

namespace autoscan::core {
namespace {

namespace fs = std::filesystem;

TEST(TidyPath, DropsDotPartsWhereThatNamesTheSameFile) {
  test::ScratchDir dir;
  dir.Write("a/b/file.txt", "x");
  EXPECT_EQ(TidyPath(dir.path() / "a/./b/../b/file.txt"), (dir.path() / "a/b/file.txt").string());
  // A path that does not exist (yet) is tidied lexically.
  EXPECT_EQ(TidyPath(dir.path() / "a/./missing/../new.txt"), (dir.path() / "a/new.txt").string());
}

TEST(TidyPath, FollowsALinkWhereDotDotWouldLeaveItsTarget) {
  test::ScratchDir dir;
  dir.Write("real/inner/data/file.txt", "x");
  fs::create_directory_symlink(dir.path() / "real/inner", dir.path() / "link");
  // "link/../data" is "real/data" to the kernel; the lexical "data" beside "link" does not exist.
  const fs::path through_link = dir.path() / "link/../inner/data/file.txt";
  ASSERT_TRUE(fs::is_regular_file(through_link));
  const std::string tidy = TidyPath(through_link);
  EXPECT_TRUE(fs::is_regular_file(tidy)) << tidy;
  EXPECT_TRUE(fs::equivalent(tidy, dir.path() / "real/inner/data/file.txt"));
  EXPECT_EQ(tidy.find(".."), std::string::npos) << tidy;
}

}  // namespace
}  // namespace autoscan::core

// Staging folders: their owner (host, boot, pid) is in their name, and the stale ones of this
// host (a run killed outright) are removed by the next run for the same output folder.

#include "autoscan/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "test_support.h"

namespace autoscan::core {
namespace {

namespace fs = std::filesystem;

// The pid of a process that has ended (a child, waited for).
long DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return static_cast<long>(child);
}

TEST(StagingOwner, NamesHostBootAndPid) {
  const StagingOwner here = StagingOwner::Here();
  EXPECT_EQ(here.pid, static_cast<long>(::getpid()));
  EXPECT_FALSE(here.host.empty());
  EXPECT_EQ(here.host.find('.'), std::string::npos);  // a dot would split the name wrongly
  const std::optional<StagingOwner> back = StagingOwner::Parse(here.Suffix());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->host, here.host);
  EXPECT_EQ(back->boot, here.boot);
  EXPECT_EQ(back->pid, here.pid);
  EXPECT_FALSE(StagingOwner::Parse("1234").has_value());  // the older ".NAME.partial.PID"
  EXPECT_FALSE(StagingOwner::Parse("host.boot.12x").has_value());
}

TEST(StagedDir, RemovesOnlyThisHostsStaleStagingFolders) {
  test::ScratchDir dir;
  const std::string out = dir.Path("out");
  const StagingOwner here = StagingOwner::Here();
  const long dead = DeadPid();
  const auto staging = [&](const std::string& name, const StagingOwner& owner) {
    const std::string path = dir.Path("." + name + ".partial." + owner.Suffix());
    fs::create_directory(path);
    std::ofstream(path + "/metrics.json") << "{}";
    return path;
  };
  const std::string killed = staging("out", {here.host, here.boot, dead});
  const std::string before_reboot = staging("out", {here.host, "0ther000", here.pid});
  const std::string elsewhere = staging("out", {"another-host", here.boot, dead});
  const std::string running = staging("out", {here.host, here.boot, here.pid});
  const std::string other_output = staging("other", {here.host, here.boot, dead});
  const std::string older_form = dir.Path(".out.partial.1234");
  fs::create_directory(older_form);

  const std::vector<std::string> removed = RemoveStaleStaging(out);
  EXPECT_EQ(removed.size(), 2u);
  EXPECT_FALSE(fs::exists(killed));
  EXPECT_FALSE(fs::exists(before_reboot));
  EXPECT_TRUE(fs::exists(elsewhere));  // another machine may still be writing it
  EXPECT_TRUE(fs::exists(running));
  EXPECT_TRUE(fs::exists(other_output));
  EXPECT_TRUE(fs::exists(older_form));

  // A StagedDir for the folder does the same, then builds and commits its own.
  staging("out", {here.host, here.boot, dead});
  {
    StagedDir staged(out, false);
    std::ofstream(staged.File("a.txt")) << "a";
    staged.Commit();
  }
  EXPECT_TRUE(fs::exists(out + "/a.txt"));
  EXPECT_FALSE(fs::exists(killed));
}

// A killed run's workers can stay zombies (dead, not reaped: process 1 in many containers does
// not reap orphans). Their staging folders are stale all the same.
TEST(StagedDir, AZombieOwnerCountsAsGone) {
  test::ScratchDir dir;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  // Not reaped yet: a zombie until waitpid below. Wait for it to have exited.
  siginfo_t info{};
  ASSERT_EQ(::waitid(P_PID, static_cast<id_t>(child), &info, WEXITED | WNOWAIT), 0);
  const StagingOwner here = StagingOwner::Here();
  const std::string path =
      dir.Path(".out.partial." + StagingOwner{here.host, here.boot, child}.Suffix());
  fs::create_directory(path);
  const std::vector<std::string> removed = RemoveStaleStaging(dir.Path("out"));
  ::waitpid(child, nullptr, 0);
  EXPECT_EQ(removed.size(), 1u);
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace autoscan::core

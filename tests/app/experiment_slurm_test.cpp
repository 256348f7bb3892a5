// `autoscan experiment run --slurm` on a real one-node Slurm cluster the test starts itself
// (munged, slurmctld and slurmd, every file under a scratch folder: tools/slurm-local.sh) and
// stops by their process ids: the same trial folders and index as a run here.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli_support.h"
#include "test_support.h"

namespace autoscan {
namespace {

namespace fs = std::filesystem;

class LocalSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string start = "bash " + test::SourcePath("tools/slurm-local.sh") + " start " +
                              cluster_.string() + " 2 > " +
                              (scratch_.path() / "start.log").string() + " 2>&1";
    ASSERT_EQ(std::system(start.c_str()), 0) << ReadFile(scratch_.path() / "start.log");
    setenv("SLURM_CONF", (cluster_ / "slurm.conf").c_str(), 1);
  }

  // Each daemon by the pid it wrote: SIGTERM, then SIGKILL after 5 s; then the script's stop.
  void TearDown() override {
    unsetenv("SLURM_CONF");
    for (const char* name : {"slurmd", "slurmctld", "munged"}) {
      std::ifstream in(cluster_ / (std::string(name) + ".pid"));
      long pid = 0;
      if (!(in >> pid) || pid <= 0) continue;
      kill(static_cast<pid_t>(pid), SIGTERM);
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (kill(static_cast<pid_t>(pid), 0) == 0 && std::chrono::steady_clock::now() < until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      kill(static_cast<pid_t>(pid), SIGKILL);
    }
    // What else the script set up (cgroup mounts where there were none) goes with its stop.
    const std::string stop = "bash " + test::SourcePath("tools/slurm-local.sh") + " stop " +
                             cluster_.string() + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(stop.c_str()), 0);
  }

  test::ScratchDir scratch_;
  fs::path cluster_ = scratch_.path() / "slurm";
};

std::vector<std::string> IndexRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    // Up to the status and its reason: the metrics after them hold the wall time.
    std::size_t cut = 0;
    for (int comma = 0; comma < 14 && cut != std::string::npos; ++comma) {
      cut = line.find(',', cut + (comma ? 1 : 0));
    }
    rows.push_back(line.substr(0, cut));
  }
  return rows;
}

TEST_F(LocalSlurm, AnArrayGivesTheTrialFoldersOfARunHere) {
  const fs::path spec = scratch_.path() / "small.yaml";
  std::ofstream(spec) << "kind: run\nname: small\n"
                      << "worlds: [" << test::SourcePath("tests/data/trial_yard.yaml") << ", "
                      << test::SourcePath("tests/data/box_room.yaml") << "]\n"
                      << "planners: [paper, random-walk]\nseeds: [1]\nbudget: {time_s: 4}\n";
  const fs::path here = scratch_.path() / "here", there = scratch_.path() / "slurm-out";
  const Result local = RunAutoscan("experiment run " + spec.string() + " --out " + here.string() +
                                   " --jobs 2 --quiet");
  ASSERT_EQ(local.code, 0) << local.output;
  // Submitted without waiting; the next call, the array still queued, follows it instead of
  // submitting again.
  const Result submitted = RunAutoscan("experiment run " + spec.string() + " --out " +
                                       there.string() + " --slurm --throttle 2 --no-wait");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  EXPECT_NE(submitted.output.find("submitted 4 trials as Slurm job"), std::string::npos)
      << submitted.output;
  const Result r = RunAutoscan("experiment run " + spec.string() + " --out " + there.string() +
                               " --slurm --throttle 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("from an earlier submission is still in the queue"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("submitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4/4 done, 0 failed"), std::string::npos) << r.output;
  const std::string script = ReadFile(there / "slurm" / "array.sh");
  EXPECT_NE(script.find("#SBATCH --array=0-3%2"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=1"), std::string::npos) << script;

  const std::vector<std::string> rows = IndexRows(there / "index.csv");
  EXPECT_EQ(rows, IndexRows(here / "index.csv"));
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::string id = rows[k].substr(0, rows[k].find(','));
    for (const char* file :
         {"timeline.csv", "trajectory.tum", "plan.csv", "sites.csv", "progress.csv"}) {
      EXPECT_EQ(ReadFile(there / "trials" / id / file), ReadFile(here / "trials" / id / file))
          << id << " " << file;
    }
  }
  // The reports agree: the summary and every plot (only trials.csv holds wall times).
  ASSERT_EQ(RunAutoscan("experiment report " + here.string()).code, 0);
  const Result report = RunAutoscan("experiment report " + there.string());
  ASSERT_EQ(report.code, 0) << report.output;
  EXPECT_EQ(ReadFile(there / "report" / "summary.csv"), ReadFile(here / "report" / "summary.csv"));
  int plots = 0;
  for (const auto& f : fs::directory_iterator(here / "report" / "plots")) {
    ++plots;
    EXPECT_EQ(ReadFile(there / "report" / "plots" / f.path().filename()), ReadFile(f.path()))
        << f.path().filename();
  }
  EXPECT_EQ(plots, 2 * 2 * 5);  // two worlds, five curves, PNG and SVG
  // Submitted again, nothing is left to run: no job.
  const Result again =
      RunAutoscan("experiment run " + spec.string() + " --out " + there.string() + " --slurm");
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(again.output.find("submitted"), std::string::npos) << again.output;
}

}  // namespace
}  // namespace autoscan

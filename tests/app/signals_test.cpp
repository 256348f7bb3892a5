// SIGINT and SIGTERM during each long command: it ends with its outputs whole, the status
// `interrupted` in them, and exit code 3 (docs/cli.md).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "test_support.h"

namespace autoscan {
namespace {

namespace fs = std::filesystem;

struct LongCommand {
  const char* name;
  // The arguments after `autoscan`, given the scratch folder; the run takes well over 3 s.
  std::string (*args)(const test::ScratchDir& dir);
  // Whether the outputs under `dir` are whole and say `interrupted`.
  void (*check)(const test::ScratchDir& dir);
};

nlohmann::json Json(const std::string& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  return in.good() ? nlohmann::json::parse(in) : nlohmann::json();
}

std::string Source(const std::string& path) { return test::SourcePath(path); }

// 100 laps of a 5 m circle: over 3000 s of tracking.
std::string Laps(const test::ScratchDir& dir) {
  std::ofstream out(dir.Path("laps.csv"));
  out << "x,y\n";
  for (int k = 0; k <= 100 * 100; ++k) {
    const double a = 2.0 * 3.14159265358979 * k / 100.0;
    out << 5.0 * std::sin(a) << "," << 5.0 - 5.0 * std::cos(a) << "\n";
  }
  return dir.Path("laps.csv");
}

const LongCommand kCommands[] = {
    {"run",
     [](const test::ScratchDir& d) {
       return "run " + Source("worlds/bench/courtyard.yaml") + " --quiet --out " + d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_EQ(Json(d.Path("o/metrics.json"))["status"], "interrupted");
     }},
    {"drive",
     [](const test::ScratchDir& d) {
       return "drive " + Source("worlds/flat.yaml") + " --cmd 0,1,3600 --quiet --out " +
              d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_EQ(Json(d.Path("o/metrics.json"))["status"], "interrupted");
     }},
    {"track",
     [](const test::ScratchDir& d) {
       return "track " + Source("worlds/flat.yaml") + " --path " + Laps(d) +
              " --timeout 20000 --quiet --out " + d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_EQ(Json(d.Path("o/summary.json"))["status"], "interrupted");
     }},
    {"bench_trials",
     [](const test::ScratchDir& d) {
       return "bench trials --seeds 1 --world " + Source("worlds/bench/courtyard.yaml") +
              " --quiet --out " + d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_EQ(Json(d.Path("o/courtyard-seed1/metrics.json"))["status"], "interrupted");
       EXPECT_NE(ReadFile(d.Path("o/table.csv")).find("interrupted"), std::string::npos);
     }},
    {"bench_soak",
     [](const test::ScratchDir& d) {
       return "bench soak " + Source("worlds/bench/courtyard.yaml") + " --every 1 --quiet --out " +
              d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_EQ(Json(d.Path("o/summary.json"))["status"], "interrupted");
       EXPECT_EQ(Json(d.Path("o/trial/metrics.json"))["status"], "interrupted");
       EXPECT_TRUE(fs::exists(d.Path("o/memory.png")));
     }},
    {"experiment_run",
     [](const test::ScratchDir& d) {
       return "experiment run " + Source("experiments/example.yaml") + " --quiet --out " +
              d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_NE(ReadFile(d.Path("o/index.csv")).find(",interrupted,"), std::string::npos);
     }},
    {"tune",
     [](const test::ScratchDir& d) {
       std::ofstream(d.Path("t.yaml"))
           << "training:\n  - {world: " << Source("worlds/flat.yaml")
           << ", path: " << Source("worlds/paths/dogleg.csv") << "}\nparams:\n"
           << "  tracker.lookahead-time: {min: 0.2, max: 2}\nevaluations: 100000\ntolerance: 0\n";
       return "tune " + d.Path("t.yaml") + " --quiet --out " + d.Path("o");
     },
     [](const test::ScratchDir& d) {
       EXPECT_EQ(Json(d.Path("o/summary.json"))["status"], "interrupted");
     }},
};

class Signals : public ::testing::TestWithParam<std::tuple<LongCommand, const char*>> {};

TEST_P(Signals, EndTheCommandWithWholeOutputsAndExitThree) {
  const auto& [command, signal] = GetParam();
  test::ScratchDir dir;
  const std::string line = std::string("timeout --preserve-status -s ") + signal + " 3 " +
                           AUTOSCAN_TEST_BINARY + " " + command.args(dir);
  const int status = std::system(line.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << line;
  EXPECT_EQ(WEXITSTATUS(status), 3) << line;
  command.check(dir);
  // Nothing half-built is left beside the outputs.
  for (const auto& entry : fs::recursive_directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

INSTANTIATE_TEST_SUITE_P(LongCommands, Signals,
                         ::testing::Combine(::testing::ValuesIn(kCommands),
                                            ::testing::Values("INT", "TERM")),
                         [](const auto& test_info) {
                           return std::string(std::get<0>(test_info.param).name) + "_" +
                                  std::get<1>(test_info.param);
                         });

}  // namespace
}  // namespace autoscan

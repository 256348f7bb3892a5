// `autoscan bench compare`: two suite runs side by side, through the program.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.h"
#include "test_support.h"

namespace autoscan {
namespace {

// metrics.json of a trial of `scene` as autoscan run writes it (the figures compare reads).
std::string Metrics(const std::string& scene, int seed, double fraction, double distance) {
  return R"({"kind": "autoscan trial", "world": "worlds/bench/)" + scene + R"(.yaml", "seed": )" +
         std::to_string(seed) + R"(, "status": "completed", "coverage": {"fraction": )" +
         std::to_string(fraction) + R"(, "drivable_cells": 200}, "distance_m": )" +
         std::to_string(distance) +
         R"(, "integrated_curvature_rad": 10.0, "collisions": {"count": 0}})";
}

TEST(BenchCompare, TablesBothRunsAndNamesTheScenesOutsideTheSeedsRange) {
  test::ScratchDir dir;
  for (int seed = 1; seed <= 2; ++seed) {
    const std::string trial = "-seed" + std::to_string(seed) + "/metrics.json";
    std::filesystem::create_directories(dir.Path("a/yard-seed" + std::to_string(seed)));
    std::filesystem::create_directories(dir.Path("b/yard-seed" + std::to_string(seed)));
    std::filesystem::create_directories(dir.Path("a/lane-seed" + std::to_string(seed)));
    std::filesystem::create_directories(dir.Path("b/lane-seed" + std::to_string(seed)));
    dir.Write("a/yard" + trial,
              Metrics("yard", seed, seed == 1 ? 0.98 : 0.99, seed == 1 ? 100 : 160));
    dir.Write("b/yard" + trial, Metrics("yard", seed, 0.99, 150));
    dir.Write("a/lane" + trial, Metrics("lane", seed, 1.0, 50));
    dir.Write("b/lane" + trial, Metrics("lane", seed, 1.0, 70));
  }
  const Result r = RunAutoscan("bench compare --before " + dir.Path("a") + " --after " +
                               dir.Path("b") + " --out " + dir.Path("cmp"));
  ASSERT_EQ(r.code, 0) << r.output;
  // Of 200 drivable cells: 98 % and 99 % miss 4 and 2.
  EXPECT_NE(r.output.find("| yard | 1-2 | 98.5 (98.0-99.0) | 99.0 (99.0-99.0) | 6 / 4 | "
                          "130 (100-160) | 150 (150-150) |"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("within the seeds' range"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| lane | 1-2 |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("drives farther"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("All scenes: distance 360 -> 440 m (+22.2 %)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("coverage cells missed 6 -> 4."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Outside the before seeds' range: lane."), std::string::npos) << r.output;
  const std::string csv = ReadFile(dir.Path("cmp/compare.csv"));
  EXPECT_NE(csv.find("lane,2,100.000,100.000,100.000,100.000,100.000,100.000,0,0,50.00,50.00,"
                     "50.00,70.00,70.00,70.00,20.00,20.00,0,0,0,0,0,1"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("yard,2,98.500,98.000,99.000,99.000,99.000,99.000,6,4,"), std::string::npos)
      << csv;
  EXPECT_EQ(ReadFile(dir.Path("cmp/compare.md")).rfind("| scene |", 0), 0u);
}

TEST(BenchCompare, BadInputIsOneLineAndExitCode2AndWritesNothing) {
  test::ScratchDir dir;
  const std::string out = " --out " + dir.Path("cmp");
  for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--before " + dir.Path(""), "give --before and --after"},
           {"--before " + dir.Path("nope") + " --after " + dir.Path(""),
            dir.Path("nope") + ": not a folder"},
           {"--before " + dir.Path("") + " --after " + dir.Path(""), "no trial folder"}}) {
    const Result r = RunAutoscan("bench compare " + args + out);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.Path("cmp"))) << args;
  }
}

}  // namespace
}  // namespace autoscan

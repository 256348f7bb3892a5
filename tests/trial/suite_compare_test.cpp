#include "autoscan/trial/suite_compare.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "autoscan/core/errors.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;

class SuiteCompare : public ::testing::Test {
 protected:
  // A trial folder as autoscan run writes it, with only the figures a comparison reads.
  void AddTrial(const std::string& run, const std::string& scene, int seed, double coverage,
                double distance, const std::string& status = "completed", long collisions = 0) {
    const fs::path dir = root_ / run / (scene + "-seed" + std::to_string(seed));
    fs::create_directories(dir);
    nlohmann::json m;
    m["kind"] = "autoscan trial";
    m["world"] = "worlds/bench/" + scene + ".yaml";
    m["seed"] = seed;
    m["status"] = status;
    m["coverage"]["fraction"] = coverage / 100.0;
    m["coverage"]["drivable_cells"] = 1000;
    m["distance_m"] = distance;
    m["integrated_curvature_rad"] = 0.25 * distance;
    m["collisions"]["count"] = collisions;
    std::ofstream(dir / "metrics.json") << m.dump(2);
  }
  std::string Run(const std::string& run) const { return dir_.Path(run); }

  test::ScratchDir dir_;
  const fs::path root_{dir_.Path("")};
};

TEST_F(SuiteCompare, ReadsEveryTrialFolderSortedBySceneAndSeed) {
  AddTrial("a", "yard", 2, 99.0, 120.0, "budget", 1);
  AddTrial("a", "alley", 1, 100.0, 80.0);
  AddTrial("a", "yard", 1, 98.0, 100.0);
  fs::create_directories(root_ / "a" / "not-a-trial");  // no metrics.json: not counted
  const std::vector<TrialFigures> t = ReadSuiteTrials({Run("a")});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].scene, "alley");
  EXPECT_EQ(t[1].scene, "yard");
  EXPECT_EQ(t[1].seed, 1);
  EXPECT_EQ(t[2].seed, 2);
  EXPECT_DOUBLE_EQ(t[2].coverage_percent, 99.0);
  EXPECT_DOUBLE_EQ(t[2].distance_m, 120.0);
  EXPECT_DOUBLE_EQ(t[2].curvature_rad, 30.0);
  EXPECT_EQ(t[2].status, "budget");
  EXPECT_EQ(t[2].collisions, 1);
  EXPECT_EQ(t[2].missed_cells, 10);  // 99 % of 1000 drivable cells
}

TEST_F(SuiteCompare, SeedsRunApartJoinButATrialGivenTwiceIsRefused) {
  AddTrial("a", "yard", 1, 98.0, 100.0);
  AddTrial("b", "yard", 2, 98.0, 100.0);
  EXPECT_EQ(ReadSuiteTrials({Run("a"), Run("b")}).size(), 2u);
  AddTrial("c", "yard", 1, 97.0, 90.0);
  try {
    ReadSuiteTrials({Run("a"), Run("c")});
    FAIL() << "a trial given twice was taken";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("yard seed 1 is also in"), std::string::npos) << e.what();
  }
}

// `json` written to `metrics` is refused with an error that contains `expected`.
void ExpectRefused(const fs::path& metrics, const std::string& json, const std::string& expected) {
  std::ofstream(metrics) << json;
  try {
    ReadTrialFigures(metrics.string());
    ADD_FAILURE() << "taken: " << json;
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST_F(SuiteCompare, RefusesFoldersThatHoldNoTrialAndMetricsThatLackAFigure) {
  fs::create_directories(root_ / "empty");
  EXPECT_THROW(ReadSuiteTrials({Run("empty")}), core::InputError);
  EXPECT_THROW(ReadSuiteTrials({Run("missing")}), core::InputError);
  AddTrial("a", "yard", 1, 98.0, 100.0);
  const fs::path metrics = root_ / "a" / "yard-seed1" / "metrics.json";
  std::ofstream(metrics) << R"({"kind": "autoscan trial", "world": "y.yaml", "status": "completed",
                               "seed": 1, "coverage": {"fraction": 0.9}})";
  try {
    ReadSuiteTrials({Run("a")});
    FAIL() << "a metrics.json without distance_m was taken";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(metrics.string() + ": no distance_m"), std::string::npos)
        << e.what();
  }
  std::ofstream(metrics) << R"({"kind": "autoscan drive", "world": "y.yaml", "status": "done"})";
  EXPECT_THROW(ReadSuiteTrials({Run("a")}), core::InputError);
  // A coverage fraction outside [0, 1] (the cells missed would be negative or overflow).
  for (const char* fraction : {"-0.1", "1.5", "1e300"}) {
    ExpectRefused(metrics,
                  std::string(R"({"kind": "autoscan trial", "world": "y.yaml", "status": "done",
        "seed": 1, "distance_m": 1, "integrated_curvature_rad": 1, "collisions": {"count": 0},
        "coverage": {"drivable_cells": 100, "fraction": )") +
                      fraction + "}}",
                  "coverage.fraction is not in [0, 1]");
  }
  // A seed or a count that is not a whole number in range (a cast would overflow).
  for (const char* seed : {"-1", "2.5", "1e300"}) {
    ExpectRefused(metrics,
                  std::string(R"({"kind": "autoscan trial", "world": "y.yaml", "status": "done",
        "coverage": {"fraction": 1}, "distance_m": 1, "integrated_curvature_rad": 1,
        "collisions": {"count": 0}, "seed": )") +
                      seed + "}",
                  "seed is not a whole number");
  }
}

TEST_F(SuiteCompare, JudgesTheMeansAgainstTheReferenceSeedsRange) {
  // Reference: yard 100 and 140 m (range 40), coverage 99-100 (range 1).
  AddTrial("before", "yard", 1, 99.0, 100.0);
  AddTrial("before", "yard", 2, 100.0, 140.0);
  AddTrial("before", "yard", 3, 99.5, 500.0);  // a seed the other run lacks: left out
  AddTrial("before", "lane", 1, 100.0, 50.0);
  AddTrial("before", "lane", 2, 100.0, 50.0);
  // yard: 30 m farther on the mean (within 40), 0.9 points less coverage (within 1).
  AddTrial("after", "yard", 1, 98.6, 150.0);
  AddTrial("after", "yard", 2, 98.6, 150.0, "flipped");
  // lane: the reference's seeds agree, so 1 m farther and 0.2 points less are outside.
  AddTrial("after", "lane", 1, 99.8, 51.0, "completed", 2);
  AddTrial("after", "lane", 2, 99.8, 51.0);
  const std::vector<SceneComparison> c =
      CompareSuites(ReadSuiteTrials({Run("before")}), ReadSuiteTrials({Run("after")}));
  ASSERT_EQ(c.size(), 2u);
  const SceneComparison& lane = c[0];
  const SceneComparison& yard = c[1];
  EXPECT_EQ(lane.scene, "lane");
  EXPECT_EQ(yard.seeds, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(yard.distance_before.mean, 120.0);
  EXPECT_DOUBLE_EQ(yard.distance_before.range(), 40.0);
  EXPECT_DOUBLE_EQ(yard.distance_after.mean, 150.0);
  EXPECT_DOUBLE_EQ(yard.coverage_before.min, 99.0);
  EXPECT_EQ(yard.missed_before, 10);  // of 1000 cells: 99 % and 100 % (seed 3 left out)
  EXPECT_EQ(yard.missed_after, 28);   // 98.6 % twice
  EXPECT_DOUBLE_EQ(yard.curvature_after, 75.0);
  EXPECT_EQ(yard.abnormal_before, 0);
  EXPECT_EQ(yard.abnormal_after, 1);
  EXPECT_FALSE(yard.DrivesFarther());
  EXPECT_FALSE(yard.LosesCoverage());
  EXPECT_TRUE(lane.DrivesFarther());
  EXPECT_TRUE(lane.LosesCoverage());
  EXPECT_EQ(lane.collisions_after, 2);
}

TEST_F(SuiteCompare, RefusesRunsWithNoSceneAndSeedInCommon) {
  AddTrial("before", "yard", 1, 99.0, 100.0);
  AddTrial("after", "yard", 2, 99.0, 100.0);
  EXPECT_THROW(CompareSuites(ReadSuiteTrials({Run("before")}), ReadSuiteTrials({Run("after")})),
               core::InputError);
}

}  // namespace
}  // namespace autoscan::trial

// Experiment specs: the cross product in the spec's order, stable ids from the settings, and one
// error naming the file, line and key for every kind of bad spec.

#include "autoscan/trial/experiment.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "autoscan/core/errors.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;

std::string Yard() { return test::SourcePath("tests/data/trial_yard.yaml"); }

std::string WriteSpec(const test::ScratchDir& dir, const std::string& name,
                      const std::string& text) {
  const std::string file = (dir.path() / name).string();
  std::ofstream(file) << text;
  return file;
}

TEST(Experiment, ExpandsTheCrossProductInTheSpecsOrderWithStableIds) {
  test::ScratchDir dir;
  const std::string text =
      "kind: run\n"
      "worlds: [" +
      Yard() +
      "]\n"
      "planners: [paper, random-walk]\n"
      "seeds: {first: 1, last: 2}\n"
      "budget: {distance_m: 30}\n"
      "params:\n"
      "  planner.sigma: {from: 8, to: 12, step: 2}\n"
      "  localization.mode: [truth, lidar]\n";
  const Experiment e = LoadExperiment(WriteSpec(dir, "grid.yaml", text));
  EXPECT_EQ(e.name, "grid");
  ASSERT_EQ(e.trials.size(), 2u * 3u * 2u * 2u);
  // Planners vary slowest, then the grid (its first key first), seeds fastest.
  EXPECT_EQ(e.trials[0].spec.planner, "paper");
  EXPECT_EQ(e.trials[0].settings, "planner.sigma=8;localization.mode=truth");
  EXPECT_EQ(e.trials[1].spec.seed, 2u);
  EXPECT_EQ(e.trials[2].settings, "planner.sigma=8;localization.mode=lidar");
  EXPECT_EQ(e.trials[4].settings, "planner.sigma=10;localization.mode=truth");
  EXPECT_EQ(e.trials[12].spec.planner, "random-walk");
  EXPECT_EQ(e.trials[0].spec.budget.kind, BudgetKind::kDistance);
  EXPECT_EQ(e.trials[0].spec.budget.value, 30.0);
  const std::vector<std::pair<std::string, double>> expected = {{"planner.sigma", 8.0},
                                                                {"localization.mode", 0.0}};
  EXPECT_EQ(e.trials[0].spec.params, expected);
  std::set<std::string> ids;
  for (const ExperimentTrial& t : e.trials) ids.insert(t.id);
  EXPECT_EQ(ids.size(), e.trials.size());
  EXPECT_EQ(e.trials[0].id.rfind("trial_yard-paper-seed1-", 0), 0u) << e.trials[0].id;

  // The same settings give the same ids from another spec file; a changed setting another id.
  const Experiment again = LoadExperiment(WriteSpec(dir, "copy.yaml", text));
  EXPECT_EQ(again.trials[5].id, e.trials[5].id);
  std::string other = text;
  other.replace(other.find("distance_m: 30"), 14, "distance_m: 31");
  EXPECT_NE(LoadExperiment(WriteSpec(dir, "other.yaml", other)).trials[5].id, e.trials[5].id);
}

TEST(Experiment, CombinationsAreCrossedWithTheGrid) {
  test::ScratchDir dir;
  const Experiment e = LoadExperiment(
      WriteSpec(dir, "c.yaml",
                "kind: run\nworlds: [" + Yard() +
                    "]\ncombinations:\n  - {planner.sigma: 9, planner.nms-radius: 4.5}\n"
                    "  - {planner.sigma: 12, planner.nms-radius: 6}\n"
                    "params: {planner.ghpr-alpha: [200, 300]}\n"));
  ASSERT_EQ(e.trials.size(), 4u);
  EXPECT_EQ(e.trials[0].settings, "planner.sigma=9;planner.nms-radius=4.5;planner.ghpr-alpha=200");
  EXPECT_EQ(e.trials[3].settings, "planner.sigma=12;planner.nms-radius=6;planner.ghpr-alpha=300");
  EXPECT_EQ(e.trials[0].spec.seed, 1u);  // the default seed
}

// A combination that names its planner runs that planner alone: a planner's own settings beside
// other planners in one spec. The same settings give the same id as through `planners`.
TEST(Experiment, ACombinationCanNameItsPlanner) {
  test::ScratchDir dir;
  const std::string head = "kind: run\nworlds: [" + Yard() + "]\nseeds: [1, 2]\n";
  const Experiment e =
      LoadExperiment(WriteSpec(dir, "p.yaml",
                               head + "planners: [paper]\ncombinations:\n"
                                      "  - {planner: paper, planner.visibility: ghpr}\n"
                                      "  - {}\n"
                                      "  - {planner: frontier}\n"
                                      "  - {planner: fermat-spiral, planner.fermat-range: 10}\n"));
  ASSERT_EQ(e.trials.size(), 4u * 2u);
  EXPECT_EQ(e.trials[0].spec.planner, "paper");
  EXPECT_EQ(e.trials[0].settings, "planner.visibility=ghpr");
  EXPECT_EQ(e.trials[2].spec.planner, "paper");  // {} runs the list's planners
  EXPECT_EQ(e.trials[2].settings, "");
  EXPECT_EQ(e.trials[4].spec.planner, "frontier");
  EXPECT_EQ(e.trials[6].spec.planner, "fermat-spiral");
  EXPECT_EQ(e.trials[7].settings, "planner.fermat-range=10");
  const Experiment listed =
      LoadExperiment(WriteSpec(dir, "l.yaml", head + "planners: [frontier]\n"));
  EXPECT_EQ(listed.trials[0].id, e.trials[4].id);
  // The entry's keys are checked against its planner; a planner that does not exist is named.
  EXPECT_NE(test::ErrorOf<core::InputError>([&] {
              LoadExperiment(WriteSpec(dir, "bad.yaml",
                                       head + "combinations: [{planner: frontier, "
                                              "planner.sigmaa: 3}]\n"));
            }).find("planner.sigmaa"),
            std::string::npos);
  EXPECT_NE(
      test::ErrorOf<core::InputError>([&] {
        LoadExperiment(WriteSpec(dir, "bad.yaml", head + "combinations: [{planner: frontire}]\n"));
      }).find("frontire"),
      std::string::npos);
}

// kind track: worlds x paths x trackers x settings, each a tracking run with its tracker's keys
// and localization.* for its belief.
TEST(Experiment, TrackSweepsExpandToTrackingRuns) {
  test::ScratchDir dir;
  const std::string text =
      "kind: track\nworlds: [worlds/flat.yaml, worlds/hills.yaml]\n"
      "paths: [worlds/paths/dogleg.csv]\ntimeout: 40\n"
      "params: {tracker.lookahead-time: [0.6, 1.2]}\n"
      "combinations: [{localization.mode: truth}, {localization.mode: odometry}]\n";
  const Experiment e = LoadExperiment(WriteSpec(dir, "track.yaml", text));
  EXPECT_EQ(e.kind, "track");
  ASSERT_EQ(e.trials.size(), 2u * 2u * 2u);
  const ExperimentTrial& t = e.trials[1];
  EXPECT_EQ(t.path_name, "dogleg");
  EXPECT_EQ(t.id.rfind("flat-dogleg-pure-pursuit-", 0), 0u) << t.id;
  EXPECT_EQ(t.settings, "localization.mode=truth;tracker.lookahead-time=1.2");
  EXPECT_EQ(t.tracking.timeout, 40.0);
  EXPECT_GE(t.tracking.path.size(), 2u);
  const std::vector<std::pair<std::string, double>> params = {{"tracker.lookahead-time", 1.2}};
  EXPECT_EQ(t.tracking.params, params);
  EXPECT_EQ(e.trials[2].tracking.localization.mode, LocalizationMode::kOdometry);
  EXPECT_EQ(e.trials[4].world_name, "hills");

  for (const auto& [bad, expected] : std::vector<std::pair<std::string, std::string>>{
           {"kind: track\nworlds: [worlds/flat.yaml]\n", "no paths"},
           {"kind: track\nworlds: [worlds/flat.yaml]\npaths: [worlds/paths/dogleg.csv]\n"
            "planners: [paper]\n",
            "a track experiment drives given paths"},
           {"kind: track\nworlds: [worlds/flat.yaml]\npaths: [none.csv]\n", "none.csv"},
           {"kind: track\nworlds: [worlds/flat.yaml]\npaths: [worlds/paths/dogleg.csv]\n"
            "params: {planner.sigma: [9]}\n",
            "not a parameter of tracker"}}) {
    EXPECT_NE(test::ErrorOf<core::InputError>([&] {
                LoadExperiment(WriteSpec(dir, "bad.yaml", bad));
              }).find(expected),
              std::string::npos)
        << bad;
  }
}

// Each bad spec: one InputError naming the spec file and line, and what to fix.
TEST(Experiment, RefusesABadSpecNamingFileLineAndKey) {
  test::ScratchDir dir;
  const std::string worlds = "worlds: [" + Yard() + "]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"kind: run\n" + worlds + "planers: [paper]\n", ":3: unknown key 'planers'"},
      {"kind: run\n" + worlds + "seeds: []\n", "seeds is an empty list"},
      {"kind: run\n" + worlds + "seeds: [1, 2.5]\n", "2.5 is not a whole number"},
      {"kind: run\n" + worlds + "planners: [papr]\n", ":3: experiment.planners"},
      {"kind: run\n" + worlds + "params: {planner.sigmaa: [6]}\n", "planner.sigmaa"},
      {"kind: run\n" + worlds + "params: {planner.sigma: [-1]}\n", "planner.sigma"},
      {"kind: run\n" + worlds + "params: {localization.mode: [gps]}\n", "gps"},
      {"kind: run\n" + worlds + "budget: {time_s: 10, distance_m: 5}\n", "exactly one of"},
      {"kind: run\nworlds: [no/such/world.yaml]\n", "no/such/world.yaml"},
      // Found by fuzzing (fuzz/corpus/experiment/finding-sequence-as-a-key.yaml): a key that is
      // not a scalar escaped as yaml-cpp's exception (exit 1).
      {"kind: run\n" + worlds + "combinations:\n  - ? - a\n      - b\n    : 1\n",
       ":4:7: a key or value here is not of the kind its field takes"},
      {"kind: run\n" + worlds + "params: {planner.sigma: {from: 9, to: 6, step: 1}}\n",
       "below from"},
      {"kind: tune\n" + worlds, "'tune' is not a kind"},
      {"kind: run\n", "no worlds"},
      {"kind: run\nworlds: [" + Yard() + ", " + Yard() + "]\n", "the same settings"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string file = WriteSpec(dir, "bad.yaml", text);
    try {
      LoadExperiment(file);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const core::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file), std::string::npos) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << text << "\n" << message;
    }
  }
}

// Every spec the project ships (experiments/) is valid, and names the worlds from any folder.
TEST(Experiment, TheShippedSpecsLoad) {
  int specs = 0;
  for (const auto& entry : fs::recursive_directory_iterator(test::SourcePath("experiments"))) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().parent_path().filename() == "tuning") continue;  // tuning specs: tune's
    ++specs;
    const Experiment e = LoadExperiment(entry.path().string());
    EXPECT_FALSE(e.trials.empty()) << entry.path();
    for (const ExperimentTrial& t : e.trials) {
      EXPECT_TRUE(fs::is_regular_file(e.kind == "track" ? t.tracking.world : t.spec.world));
    }
  }
  EXPECT_GE(specs, 1);
}

}  // namespace
}  // namespace autoscan::trial

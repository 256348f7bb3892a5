// The baselines through the whole trial loop: registered by name, their keys their own, a random
// walk that the seed decides and that keeps off the walls of a closed room.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/scanning_planner.h"
#include "autoscan/trial/trial.h"
#include "autoscan/trial/trial_folder.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

namespace fs = std::filesystem;

TrialSpec RoomTrial(const std::string& planner, std::uint64_t seed) {
  TrialSpec spec;
  spec.world = test::SourcePath("tests/data/box_room.yaml");
  spec.planner = planner;
  spec.seed = seed;
  spec.budget = {BudgetKind::kTime, 40.0};
  spec.threads = 1;
  return spec;
}

// The robot's (x, y) through trajectory.tum (t x y z qx qy qz qw per line).
std::vector<Eigen::Vector2d> TrajectoryXY(const fs::path& folder) {
  std::ifstream in(folder / "trajectory.tum");
  std::vector<Eigen::Vector2d> xy;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double t = 0, x = 0, y = 0;
    row >> t >> x >> y;
    xy.emplace_back(x, y);
  }
  return xy;
}

TEST(Baselines, AreRegisteredWithThePapersCycleKeys) {
  for (const char* name : {"greedy", "random-walk", "nbv", "frontier", "fermat-spiral"}) {
    const PlannerEntry& e = FindPlanner(name);
    EXPECT_EQ(e.prefix, "planner.") << name;
    EXPECT_FALSE(e.description.empty()) << name;
  }
  // The walk's own keys belong to it alone, and say so to a trial of another planner.
  TrialSpec spec = RoomTrial("paper", 1);
  spec.params = {{"planner.walk-radius", 5.0}};
  const std::string e = test::ErrorOf<core::InputError>([&] { ValidateSpec(spec); });
  EXPECT_NE(e.find("--param planner.walk-radius: a parameter of planner 'random-walk'; this "
                   "trial runs planner 'paper' (choose it with --planner random-walk)"),
            std::string::npos)
      << e;
  spec.planner = "random-walk";
  EXPECT_NO_THROW(ValidateSpec(spec));
  spec.params = {{"planner.walk-radius", 5.0}, {"planner.walk-min-distance", 6.0}};
  const std::string rule = test::ErrorOf<core::InputError>([&] { ValidateSpec(spec); });
  EXPECT_NE(rule.find("planner.walk-min-distance = 6: must be < planner.walk-radius (5)"),
            std::string::npos)
      << rule;
  spec.params = {{"planner.phi-d", 0.0}, {"planner.phi-m", 0.0}};
  const std::string terms = test::ErrorOf<core::InputError>([&] { ValidateSpec(spec); });
  EXPECT_NE(terms.find("planner.phi-d = 0: must be 1"), std::string::npos) << terms;
}

TEST(Baselines, ARandomWalkIsTheSeedsAndNeverDrivesIntoAWall) {
  test::ScratchDir dir;
  const fs::path folder = dir.path() / "walk";
  const TrialResult a = RunTrialToFolder(RoomTrial("random-walk", 1), folder.string(), false);
  EXPECT_EQ(a.planner, "random-walk");
  EXPECT_TRUE(EndedNormally(a.status)) << a.reason;
  EXPECT_EQ(a.collisions, 0);
  EXPECT_GT(a.distance_m, 10.0);
  EXPECT_GE(a.plans_adopted, 3);
  // Inside the walls (16 x 16 m inside, 0.3 m thick), the Husky's half width and more away.
  const std::vector<Eigen::Vector2d> xy = TrajectoryXY(folder);
  ASSERT_GT(xy.size(), 100u);
  for (const Eigen::Vector2d& p : xy) {
    EXPECT_LT(p.cwiseAbs().maxCoeff(), 8.0 - 0.35) << p.transpose();
  }
  const TrialResult again = RunTrial(RoomTrial("random-walk", 1));
  EXPECT_EQ(again.distance_m, a.distance_m);
  EXPECT_EQ(again.end_position, a.end_position);
  const TrialResult other = RunTrial(RoomTrial("random-walk", 2));
  EXPECT_EQ(other.collisions, 0);
  EXPECT_NE(other.end_position, a.end_position);
}

TEST(Baselines, GreedyNextBestViewAndFrontierScanTheRoomThroughTheSameLoop) {
  for (const char* planner : {"greedy", "nbv", "frontier"}) {
    const TrialResult r = RunTrial(RoomTrial(planner, 1));
    EXPECT_EQ(r.planner, planner);
    EXPECT_TRUE(EndedNormally(r.status)) << planner << ": " << r.reason;
    EXPECT_EQ(r.collisions, 0) << planner;
    EXPECT_GT(r.coverage, 0.8) << planner;
    // The next-best-view and frontier rules end the trial themselves once the room holds
    // nothing unknown; the frontier explorer reports its octree.
    if (std::string(planner) != "greedy") {
      EXPECT_EQ(r.status, TrialStatus::kCompleted) << r.reason;
    }
    if (std::string(planner) == "frontier") {
      EXPECT_GT(r.planner_counters.at("octree_bytes"), 0);
      EXPECT_GT(r.planner_counters.at("octree_leaves"), 0);
    }
  }
}

TEST(Baselines, TheFermatSpiralDrivesItsRouteOverTheKnownRoomAndSaysItKnewIt) {
  test::ScratchDir dir;
  const fs::path folder = dir.path() / "spiral";
  TrialSpec spec = RoomTrial("fermat-spiral", 1);
  spec.budget = {BudgetKind::kTime, 150.0};
  const TrialResult r = RunTrialToFolder(spec, folder.string(), false);
  EXPECT_EQ(r.status, TrialStatus::kCompleted) << r.reason;
  EXPECT_NE(r.reason.find("route is driven to its end"), std::string::npos) << r.reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.coverage, 0.9);
  EXPECT_TRUE(r.planner_knows_scene);
  // One contour 1.5 m inside the walls (13 x 13 m round), the crate driven round.
  EXPECT_EQ(r.planner_counters.at("route_levels"), 1);
  EXPECT_GT(r.planner_counters.at("route_length_m"), 45);
  EXPECT_EQ(r.planner_counters.at("route_legs_driven"), r.planner_counters.at("route_legs"));
  std::ifstream metrics(folder / "metrics.json");
  const std::string text((std::istreambuf_iterator<char>(metrics)), {});
  EXPECT_NE(text.find("\"planner_knows_scene\": true"), std::string::npos);
  // It drove round the room along its walls, never into them nor into the crate.
  const std::vector<Eigen::Vector2d> xy = TrajectoryXY(folder);
  ASSERT_GT(xy.size(), 100u);
  double widest = 0.0;
  for (const Eigen::Vector2d& p : xy) {
    EXPECT_LT(p.cwiseAbs().maxCoeff(), 8.0 - 0.35) << p.transpose();
    EXPECT_GT((p - Eigen::Vector2d(3, -2)).cwiseAbs().maxCoeff(), 0.75 + 0.3) << p.transpose();
    widest = std::max(widest, p.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(widest, 5.5);  // out along the walls, not round the middle
  // The route it planned is in the folder, in the walls; a trial that replaces it takes it away.
  const std::vector<Eigen::Vector3d> route = ReadPathCsv((folder / "route.csv").string());
  EXPECT_EQ(route.size(), r.route.size());
  ASSERT_GT(route.size(), 50u);
  for (const Eigen::Vector3d& q : route) {
    EXPECT_LT(q.head<2>().cwiseAbs().maxCoeff(), 8.0 - 1.0) << q.transpose();
  }
  TrialSpec greedy = RoomTrial("greedy", 1);
  greedy.budget = {BudgetKind::kTime, 3.0};
  RunTrialToFolder(greedy, folder.string(), true);
  EXPECT_FALSE(fs::exists(folder / "route.csv"));
  // Without the world the planner refuses to start.
  PlannerSetup blind;
  EXPECT_THROW(FindPlanner("fermat-spiral").make(blind, {}), core::InputError);
  // The planners that explore do not read the world.
  for (const char* name : {"paper", "greedy", "random-walk", "nbv", "frontier"}) {
    EXPECT_FALSE(FindPlanner(name).needs_known_scene) << name;
  }
}

}  // namespace
}  // namespace autoscan::trial

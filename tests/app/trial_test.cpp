// A whole closed-loop trial on a small world: the trial folder, and one seed giving the same
// results bit for bit whatever the ray-casting thread count.

#include "trial.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "autoscan/sim/point_cloud_io.h"
#include "plan_files.h"
#include "test_support.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<double>> Columns(const fs::path& csv,
                                         const std::vector<std::string>& names) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  std::vector<std::size_t> index;
  for (const std::string& n : names) {
    index.push_back(
        static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin()));
    EXPECT_LT(index.back(), header.size()) << n;
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream r(line);
    for (std::string c; std::getline(r, c, ',');) cells.push_back(c);
    for (std::size_t k = 0; k < names.size(); ++k) out[k].push_back(std::stod(cells.at(index[k])));
  }
  return out;
}

TrialOptions ShortTrial(const fs::path& out, int threads) {
  TrialOptions o;
  o.world = test::SourcePath("tests/data/trial_yard.yaml");
  o.seed = 2;
  o.budget = {BudgetKind::kTime, 60.0};
  o.out = out.string();
  o.threads = threads;
  o.quiet = true;
  return o;
}

TEST(Trial, WritesACompleteTrialFolderAndIsDeterministic) {
  test::ScratchDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  const nlohmann::json m = RunTrial(ShortTrial(a, 2));

  // Every file is there and parses.
  for (const char* f :
       {"metrics.json", "timeline.csv", "trajectory.tum", "map.pcd", "plan.csv", "sites.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(a / f)) << f;
  }
  const nlohmann::json from_file = nlohmann::json::parse(Read(a / "metrics.json"));
  EXPECT_EQ(from_file, m);
  EXPECT_EQ(m["kind"], "autoscan trial");
  EXPECT_FALSE(m["status"].get<std::string>().empty());
  EXPECT_FALSE(m["reason"].get<std::string>().empty());
  EXPECT_TRUE(TrialEndedNormally(m["status"])) << m["status"] << ": " << m["reason"];
  EXPECT_EQ(m["collisions"]["count"], 0);
  EXPECT_GT(m["plans"]["adopted"].get<int>(), 0);
  EXPECT_GT(m["distance_m"].get<double>(), 2.0);  // the robot moved
  EXPECT_GT(m["coverage"]["fraction"].get<double>(), 0.3);
  EXPECT_LE(m["coverage"]["iou"].get<double>(), m["coverage"]["fraction"].get<double>() + 1e-12);
  EXPECT_LT(m["accuracy"]["rmse_m"].get<double>(), 0.05);  // 2 cm range noise, 0.1 m voxels
  // Idle power alone gives 60 W x the trial's time; the motors add to it.
  EXPECT_GT(m["energy"]["total_wh"].get<double>(), 60.0 * m["sim_time_s"].get<double>() / 3600.0);

  // Where the wall time went: every stage, none negative. The main loop's stages together lie
  // within the whole run; the map's, on a thread of its own alongside the ray casting, too.
  const nlohmann::json& stages = m["compute"]["stage_wall_s"];
  const double wall = m["compute"]["wall_time_s"].get<double>();
  double staged = 0;
  for (const char* stage : {"physics", "lidar", "map", "coverage", "planner", "video"}) {
    ASSERT_TRUE(stages.contains(stage)) << stage;
    EXPECT_GE(stages[stage].get<double>(), 0.0) << stage;
    if (std::string(stage) != "map") staged += stages[stage].get<double>();
  }
  EXPECT_GT(stages["lidar"].get<double>(), 0.0);
  EXPECT_GT(stages["planner"].get<double>(), 0.0);
  EXPECT_GT(stages["map"].get<double>(), 0.0);
  EXPECT_LE(staged, wall);
  EXPECT_LE(stages["map"].get<double>(), wall);

  // Coverage never falls and rises from its first value; the robot's odometer grows.
  const auto series = Columns(a / "timeline.csv", {"t", "coverage", "distance", "mode"});
  ASSERT_GT(series[0].size(), 30u);
  for (std::size_t i = 1; i < series[0].size(); ++i) {
    EXPECT_GE(series[1][i], series[1][i - 1]);
    EXPECT_GE(series[2][i], series[2][i - 1]);
  }
  EXPECT_GT(series[1].back(), series[1][5]);
  EXPECT_NEAR(series[1].back(), m["coverage"]["fraction"].get<double>(), 1e-6);

  // The plans and sites read back with the project's own readers; the map has its fields.
  EXPECT_GE(ReadPathCsv((a / "plan.csv").string()).size(), 2u);
  EXPECT_FALSE(ReadSitesCsv((a / "sites.csv").string()).empty());
  const sim::PcdCloud map = sim::ReadPcd((a / "map.pcd").string());
  EXPECT_EQ(map.points_W.size(), m["map_points"].get<std::size_t>());
  for (const char* field : {"label", "confidence", "ground", "hits", "scans"}) {
    EXPECT_EQ(map.Field(field).size(), map.points_W.size()) << field;
  }
  for (const float c : map.Field("confidence")) {
    EXPECT_GE(c, 0.0f);
    EXPECT_LE(c, 1.0f);
  }
  std::size_t tum_lines = 0;
  std::ifstream tum(a / "trajectory.tum");
  for (std::string line; std::getline(tum, line);) tum_lines += line[0] != '#';
  EXPECT_EQ(tum_lines, series[0].size());

  // One seed, one thread instead of two: the same trial.
  nlohmann::json again = RunTrial(ShortTrial(b, 1));
  nlohmann::json first = m;
  first.erase("compute");
  again.erase("compute");
  EXPECT_EQ(first, again);
  for (const char* f : {"timeline.csv", "trajectory.tum", "map.pcd", "plan.csv", "sites.csv"}) {
    EXPECT_TRUE(Read(a / f) == Read(b / f)) << f;
  }
}

}  // namespace
}  // namespace autoscan::app

// `autoscan bench soak`: memory samples at the trial's own times, beside its map's size.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "test_support.h"

namespace autoscan {
namespace {

namespace fs = std::filesystem;

std::vector<std::vector<std::string>> CsvRows(const std::string& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(BenchSoak, SamplesMemoryAtTheTrialsTimesBesideItsMapAndFitsOneToTheOther) {
  test::ScratchDir dir;
  const std::string out = dir.Path("soak");
  const std::string yard = test::SourcePath("tests/data/trial_yard.yaml");
  const Result r =
      RunAutoscan("bench soak " + yard +
                  " --budget-s 40 --every 5 --param metrics.progress-every=5 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto samples = CsvRows(out + "/memory.csv");
  ASSERT_GE(samples.size(), 5u) << "a header and at least four samples";
  EXPECT_EQ(samples[0], (std::vector<std::string>{"t", "wall_s", "resident_mib", "peak_mib",
                                                  "map_points", "coverage"}));
  // progress.csv, the trial's own record, gives the map's size at each sample's time.
  std::map<std::string, std::vector<std::string>> progress;
  for (const auto& row : CsvRows(out + "/trial/progress.csv")) {
    std::ostringstream t;
    t.precision(1);
    if (row[0] != "t") t << std::fixed << std::stod(row[0]);
    progress[t.str()] = row;
  }
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const auto& s = samples[i];
    EXPECT_DOUBLE_EQ(std::stod(s[0]), 5.0 * static_cast<double>(i)) << "every 5 simulated s";
    EXPECT_GT(std::stod(s[2]), 10.0) << "resident MiB of a process that has loaded a world";
    EXPECT_GE(std::stod(s[3]), std::stod(s[2])) << "the peak is at least what is resident";
    ASSERT_TRUE(progress.count(s[0])) << s[0];
    EXPECT_EQ(s[4], progress[s[0]][4]) << "map points at t " << s[0];
    EXPECT_NEAR(std::stod(s[5]), std::stod(progress[s[0]][2]), 1e-6) << "coverage at " << s[0];
    if (i > 1) {
      EXPECT_GT(std::stol(s[4]), std::stol(samples[i - 1][4])) << "the map grows";
    }
  }
  const auto summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  EXPECT_EQ(summary["samples"], samples.size() - 1);
  EXPECT_EQ(summary["status"], "budget");
  EXPECT_EQ(summary["map_points"]["last"], std::stol(samples.back()[4]));
  EXPECT_NEAR(summary["resident_mib"]["last"].get<double>(), std::stod(samples.back()[2]), 0.01);
  const auto& fit = summary["fit"];
  EXPECT_TRUE(std::isfinite(fit["bytes_per_map_point"].get<double>()));
  EXPECT_GE(fit["r2"].get<double>(), 0.0);
  EXPECT_LE(fit["r2"].get<double>(), 1.0);
  EXPECT_NE(ReadFile(out + "/summary.md").find("resident memory per map point"), std::string::npos);
  EXPECT_EQ(ReadFile(out + "/memory.png").substr(1, 3), "PNG");
  EXPECT_TRUE(fs::exists(out + "/trial/metrics.json"));
  // An existing folder is refused, as is a sample period that is not positive: nothing written.
  const Result again = RunAutoscan("bench soak " + yard + " --budget-s 5 --out " + out);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("--force"), std::string::npos) << again.output;
  const Result zero = RunAutoscan("bench soak " + yard + " --every 0 --out " + dir.Path("z"));
  EXPECT_EQ(zero.code, 2) << zero.output;
  EXPECT_NE(zero.output.find("--every"), std::string::npos) << zero.output;
  EXPECT_FALSE(fs::exists(dir.Path("z")));
}

}  // namespace
}  // namespace autoscan

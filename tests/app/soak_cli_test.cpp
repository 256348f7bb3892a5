// `autoscan bench soak`: memory samples at the trial's own times, beside its map's size.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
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
  // The fit, done again here from the samples (rounded to 0.01 MiB in the file).
  std::vector<double> t, points, resident;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    t.push_back(std::stod(samples[i][0]));
    points.push_back(std::stod(samples[i][4]));
    resident.push_back(std::stod(samples[i][2]) * 1024 * 1024);
  }
  const auto slope = [](const std::vector<double>& x, const std::vector<double>& y) {
    double mx = 0, my = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / x.size();
    for (std::size_t i = 0; i < x.size(); ++i) {
      sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
    }
    return sxy / sxx;
  };
  const auto& fit = summary["fit"];
  const double per_point = fit["bytes_per_map_point"].get<double>();
  EXPECT_NEAR(per_point, slope(points, resident), 0.01 * std::abs(per_point) + 1.0);
  // Per hour from half a minute: the file's rounding, 0.005 MiB, is worth up to 0.005 * 2 / 25 s,
  // about 1.5 MiB an hour.
  const double per_hour = 3600.0 / (1024 * 1024);
  EXPECT_NEAR(fit["resident_growth_mib_per_hour"].get<double>(), slope(t, resident) * per_hour,
              5.0);
  std::vector<double> unexplained;
  for (std::size_t i = 0; i < t.size(); ++i) {
    unexplained.push_back(resident[i] - per_point * points[i]);
  }
  EXPECT_NEAR(fit["unexplained_growth_mib_per_hour"].get<double>(),
              slope(t, unexplained) * per_hour, 5.0);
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

// The soak's world is what its generator writes, and a world every object of which stands on
// the ground.
TEST(BenchSoak, TheEstateIsWhatItsSourceWritesAndChecksWithoutAWarning) {
  test::ScratchDir dir;
  const std::string written = dir.Path("estate.yaml");
  const std::string make =
      "python3 " + test::SourcePath("worlds/sources/estate.py") + " " + written;
  ASSERT_EQ(std::system(make.c_str()), 0) << make;
  const std::string shipped = test::SourcePath("worlds/estate.yaml");
  EXPECT_EQ(ReadFile(written), ReadFile(shipped))
      << "regenerate it: python3 worlds/sources/estate.py worlds/estate.yaml";
  const Result check = RunAutoscan("world check " + shipped);
  ASSERT_EQ(check.code, 0) << check.output;
  EXPECT_EQ(check.output.find("warning"), std::string::npos) << check.output;
  EXPECT_NE(check.output.find("area 90000.0 m^2"), std::string::npos) << check.output;
}

}  // namespace
}  // namespace autoscan

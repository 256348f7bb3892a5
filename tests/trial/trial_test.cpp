// A whole closed-loop trial on a small world: the trial folder, one seed giving the same
// results bit for bit whatever the thread count, and a replay from the folder's spec.json.

#include "autoscan/trial/trial.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stop_token>
#include <string>

#include "autoscan/core/errors.h"
#include "autoscan/sim/field_cloud.h"
#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/trial_folder.h"
#include "test_support.h"

namespace autoscan::trial {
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

TrialSpec ShortTrial(int threads) {
  TrialSpec spec;
  spec.world = test::SourcePath("tests/data/trial_yard.yaml");
  spec.seed = 2;
  spec.budget = {BudgetKind::kTime, 60.0};
  spec.threads = threads;
  return spec;
}

// sites.csv's path_m: each site's path length over the path graph from the robot that cycle
// ("unreachable" where no path reaches it, empty for the visited ones). The site each plan drove
// to has one at least as long as the straight line from the plan's start and at most a quarter
// longer than the plan (its shortcuts straighten the graph's path, whose edges join each node,
// one per 0.7 m voxel, to its 8 nearest), less or more 4 m for attaching both ends to the graph.
void ExpectPathLengthsOfTheSites(const fs::path& dir) {
  // The project's reader: every row has the header's 8 cells, a visited one's last one empty.
  const CsvTable sites = ReadCsv((dir / "sites.csv").string());
  ASSERT_EQ(sites.header,
            (std::vector<std::string>{"t", "site", "x", "y", "z", "tau", "kind", "path_m"}));
  const auto at = [&](std::size_t r) {
    return Eigen::Vector2d(sites.Number(r, 2), sites.Number(r, 3));
  };
  for (std::size_t r = 0; r < sites.rows.size(); ++r) {
    const std::string& path = sites.rows[r][7];
    if (sites.rows[r][6] == "visited") {
      EXPECT_TRUE(path.empty()) << r;
    } else if (path != "unreachable") {
      EXPECT_GE(sites.Number(r, 7), 0.0) << r;
    }
  }
  const CsvTable plans = ReadCsv((dir / "plan.csv").string());  // t,plan,x,y,z
  const auto vertex = [&](std::size_t r) {
    return Eigen::Vector2d(plans.Number(r, 2), plans.Number(r, 3));
  };
  int checked = 0;
  for (std::size_t first = 0; first < plans.rows.size();) {
    std::size_t last = first;
    while (last + 1 < plans.rows.size() && plans.rows[last + 1][1] == plans.rows[first][1]) ++last;
    const Eigen::Vector2d start = vertex(first), end = vertex(last);
    double length = 0.0;
    for (std::size_t r = first + 1; r <= last; ++r) length += (vertex(r) - vertex(r - 1)).norm();
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t target = 0;
    for (std::size_t r = 0; r < sites.rows.size(); ++r) {
      if (sites.rows[r][0] != plans.rows[first][0] || sites.rows[r][6] == "visited") continue;
      if ((at(r) - end).norm() < nearest) {
        nearest = (at(r) - end).norm();
        target = r;
      }
    }
    if (nearest < 1.0) {
      const std::string plan = "plan " + plans.rows[first][1];
      ASSERT_NE(sites.rows[target][7], "unreachable") << plan;
      const double path = sites.Number(target, 7);
      EXPECT_GE(path, (end - start).norm() - 4.0) << plan;
      EXPECT_LE(path, 1.25 * length + 4.0) << plan;
      checked += (end - start).norm() > 6.0;
    }
    first = last + 1;
  }
  EXPECT_GT(checked, 0);
}

nlohmann::json MetricsOf(const fs::path& dir) {
  return nlohmann::json::parse(Read(dir / "metrics.json"));
}

// The files that must be the same, bit for bit, when a trial is run again.
constexpr const char* kDataFiles[] = {"timeline.csv", "trajectory.tum", "trajectory_estimated.tum",
                                      "map.pcd",      "plan.csv",       "sites.csv",
                                      "progress.csv"};

TEST(Trial, WritesACompleteTrialFolderAndIsDeterministic) {
  test::ScratchDir dir;
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  const TrialResult result = RunTrialToFolder(ShortTrial(2), a.string(), false);

  // Every file is there and parses.
  for (const char* f : {"metrics.json", "timeline.csv", "trajectory.tum", "map.pcd", "plan.csv",
                        "sites.csv", "progress.csv", "spec.json"}) {
    EXPECT_TRUE(fs::is_regular_file(a / f)) << f;
  }
  const nlohmann::json m = MetricsOf(a);
  EXPECT_EQ(m["kind"], "autoscan trial");
  EXPECT_EQ(m["schema_version"], kTrialSchemaVersion);
  EXPECT_EQ(m["planner"], "paper");
  EXPECT_EQ(m["tracker"], "pure-pursuit");
  EXPECT_EQ(m["status"], TrialStatusName(result.status));
  EXPECT_FALSE(m["reason"].get<std::string>().empty());
  EXPECT_TRUE(EndedNormally(result.status)) << m["status"] << ": " << m["reason"];
  // The typed result and the file agree.
  EXPECT_EQ(m["coverage"]["fraction"].get<double>(), result.coverage);
  EXPECT_EQ(m["collisions"]["count"].get<long>(), result.collisions);
  // Every parameter is recorded, the loop's, the planner's and the tracker's.
  for (const char* key : {"trial.plan-period", "planner.sigma", "tracker.speed"}) {
    EXPECT_TRUE(m["params"].contains(key)) << key;
  }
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
  ExpectPathLengthsOfTheSites(a);
  const sim::FieldCloud map = sim::ReadCloudFile((a / "map.pcd").string());
  EXPECT_EQ(map.points.size(), m["map_points"].get<std::size_t>());
  for (const char* field : {"label", "confidence", "ground", "hits", "scans"}) {
    EXPECT_EQ(map.Floats(field).size(), map.points.size()) << field;
  }
  for (const float c : map.Floats("confidence")) {
    EXPECT_GE(c, 0.0f);
    EXPECT_LE(c, 1.0f);
  }
  // The trajectory has a row per timeline row, and its times strictly grow (evo refuses repeats).
  std::ifstream tum(a / "trajectory.tum");
  std::vector<double> times;
  for (std::string line; std::getline(tum, line);) {
    if (line[0] != '#') times.push_back(std::stod(line));
  }
  EXPECT_EQ(times.size(), series[0].size());
  for (std::size_t i = 1; i < times.size(); ++i) ASSERT_LT(times[i - 1], times[i]) << i;

  // One seed, one thread instead of two: the same trial.
  RunTrialToFolder(ShortTrial(1), b.string(), false);
  nlohmann::json first = m, again = MetricsOf(b);
  first.erase("compute");
  again.erase("compute");
  EXPECT_EQ(first, again);
  for (const char* f : kDataFiles) EXPECT_TRUE(Read(a / f) == Read(b / f)) << f;
}

// With the truth the belief is the truth. With dead reckoning whose gyro carries a large bias the
// belief drifts: the planner, the tracker and the map go by it, so the map's points stand off
// the true surfaces, while the metrics (the trajectory, collisions, coverage) stay the truth's.
// progress.csv: a row every metrics.progress-every simulated seconds with what a report plots,
// the last at the trial's end with metrics.json's figures (its accuracy on a sample of the map
// there too: near metrics.json's, taken on every point).
TEST(Trial, ProgressRowsFollowTheTrialToItsMetrics) {
  test::ScratchDir dir;
  TrialSpec spec = ShortTrial(2);
  spec.params = {{"metrics.progress-every", 5.0}, {"metrics.progress-points", 500.0}};
  const TrialResult r = RunTrialToFolder(spec, (dir.path() / "t").string(), false);
  const std::vector<std::vector<double>> c =
      Columns(dir.path() / "t" / "progress.csv",
              {"t", "distance_m", "coverage", "map_points", "accuracy_points", "rmse_m",
               "hausdorff_m", "integrated_curvature_rad"});
  const std::size_t n = c[0].size();
  ASSERT_GE(n, 3u);
  ASSERT_EQ(n, r.progress.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (k + 1 < n) {
      EXPECT_NEAR(c[0][k], 5.0 * static_cast<double>(k + 1), 0.01) << k;
    }
    EXPECT_LE(c[4][k], 500.0) << k;  // a sample
    EXPECT_GT(c[4][k], 250.0) << k;
    EXPECT_GT(c[5][k], 0.0) << k;
  }
  for (std::size_t k = 1; k < n; ++k) {
    EXPECT_GE(c[1][k], c[1][k - 1]);  // distance, coverage and curvature only grow
    EXPECT_GE(c[2][k], c[2][k - 1]);
    EXPECT_GE(c[7][k], c[7][k - 1]);
  }
  const nlohmann::json m = MetricsOf(dir.path() / "t");
  EXPECT_NEAR(c[0][n - 1], m["sim_time_s"].get<double>(), 1e-3);
  EXPECT_NEAR(c[2][n - 1], m["coverage"]["fraction"].get<double>(), 1e-6);
  EXPECT_EQ(c[3][n - 1], m["accuracy"]["points"].get<double>());
  EXPECT_NEAR(c[5][n - 1], m["accuracy"]["rmse_m"].get<double>(),
              0.25 * m["accuracy"]["rmse_m"].get<double>());
  EXPECT_LE(c[6][n - 1], m["accuracy"]["hausdorff_m"].get<double>());  // a lower bound
  EXPECT_NEAR(c[7][n - 1], m["integrated_curvature_rad"].get<double>(), 1e-4);
}

TEST(Trial, OdometryDriftShowsInTheMapAndTheLocalizationMetrics) {
  test::ScratchDir dir;
  const fs::path truth = dir.path() / "truth", odometry = dir.path() / "odometry";
  RunTrialToFolder(ShortTrial(2), truth.string(), false);
  const nlohmann::json t = MetricsOf(truth);
  EXPECT_EQ(t["localization"]["mode"], "truth");
  EXPECT_EQ(t["localization"]["ate_max_m"].get<double>(), 0.0);
  const auto poses = [](const fs::path& file) {  // past the comment line
    const std::string text = Read(file);
    return text.substr(text.find('\n'));
  };
  EXPECT_EQ(poses(truth / "trajectory_estimated.tum"), poses(truth / "trajectory.tum"));

  TrialSpec spec = ShortTrial(2);
  spec.params = {{"localization.mode", 1.0}, {"localization.gyro-turn-on-bias", 0.02}};
  const TrialResult r = RunTrialToFolder(spec, odometry.string(), false);
  const nlohmann::json o = MetricsOf(odometry);
  EXPECT_EQ(o["localization"]["mode"], "odometry");
  EXPECT_EQ(o["params"]["localization.mode"], 1.0);
  const double ate = o["localization"]["ate_rmse_m"].get<double>();
  EXPECT_GT(ate, 0.05);
  EXPECT_EQ(ate, r.localization_error.ate_rmse_m);
  EXPECT_GE(o["localization"]["ate_max_m"].get<double>(), ate);
  EXPECT_GT(o["localization"]["drift_percent"].get<double>(), 0.0);
  // The believed trajectory is the one that drifted; the true one is what the physics drove.
  const std::vector<TumPose> believed =
      ReadTumTrajectory((odometry / "trajectory_estimated.tum").string());
  const std::vector<TumPose> driven = ReadTumTrajectory((odometry / "trajectory.tum").string());
  ASSERT_EQ(believed.size(), driven.size());
  EXPECT_NEAR(
      (believed.back().p - driven.back().p).norm(),
      o["localization"]["drift_percent"].get<double>() / 100.0 * o["distance_m"].get<double>(),
      0.2 * ate + 0.01);
  // The map carries the drift: its points lie farther from the true surfaces.
  EXPECT_GT(o["accuracy"]["rmse_m"].get<double>(), 2.0 * t["accuracy"]["rmse_m"].get<double>());

  // LiDAR odometry on the same biased gyro: registrations pull the belief back.
  spec.params[0].second = static_cast<double>(LocalizationMode::kLidar);
  const fs::path lidar = dir.path() / "lidar";
  const TrialResult l = RunTrialToFolder(spec, lidar.string(), false);
  EXPECT_TRUE(EndedNormally(l.status)) << TrialStatusName(l.status) << ": " << l.reason;
  EXPECT_GT(l.registrations.tried, 20);
  EXPECT_LT(l.registrations.refused, l.registrations.tried / 4);
  EXPECT_LT(l.localization_error.ate_rmse_m, 0.5 * ate);
  EXPECT_LT(MetricsOf(lidar)["accuracy"]["rmse_m"].get<double>(),
            o["accuracy"]["rmse_m"].get<double>());
  EXPECT_GT(MetricsOf(lidar)["compute"]["registration_ms"]["median"].get<double>(), 0.0);
}

// The farthest horizontal distance from a map point to the nearest pose of the driven path.
double FarthestFromPath(const fs::path& dir) {
  const sim::FieldCloud map = sim::ReadCloudFile((dir / "map.pcd").string());
  const std::vector<TumPose> path = ReadTumTrajectory((dir / "trajectory.tum").string());
  double farthest = 0.0;
  for (const Eigen::Vector3f& q : map.points) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const TumPose& pose : path) {
      nearest = std::min(nearest, (q.cast<double>() - pose.p).head<2>().norm());
    }
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

// `sensor.max-range` replaces the sensor file's range: no map point lies farther from the path
// than it (and the file's 200 m reach well past it); one not beyond min_range is refused.
TEST(Trial, SensorMaxRangeBoundsWhatTheMapHolds) {
  test::ScratchDir dir;
  TrialSpec spec = ShortTrial(2);
  spec.budget = {BudgetKind::kTime, 8.0};
  RunTrialToFolder(spec, (dir.path() / "file").string(), false);
  spec.params = {{"sensor.max-range", 5.0}};
  RunTrialToFolder(spec, (dir.path() / "short").string(), false);
  EXPECT_GT(FarthestFromPath(dir.path() / "file"), 10.0);
  EXPECT_LT(FarthestFromPath(dir.path() / "short"), 5.0 + 0.5);  // the mount's offset, noise
  EXPECT_EQ(MetricsOf(dir.path() / "short")["params"]["sensor.max-range"], 5.0);

  spec.params = {{"sensor.max-range", 0.2}};
  try {
    RunTrial(spec);
    FAIL() << "a range inside min_range was taken";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor.max-range=0.2: not beyond the sensor's "
                                         "min_range (0.3 m"),
              std::string::npos)
        << e.what();
  }
}

// The online tour's heuristic on every tour (no exact solve) and a limit no pass keeps within: the
// plans it stopped are counted in compute, and only there; with room to finish, none is.
TEST(Trial, ToursATimeLimitStoppedAreCountedInCompute) {
  test::ScratchDir dir;
  TrialSpec spec = ShortTrial(1);
  spec.budget = {BudgetKind::kTime, 50.0};  // its first tour comes after 40 s
  spec.params = {{"planner.tour-exact-max-nodes", 0.0}, {"planner.tour-time-limit", 1e-9}};
  const TrialResult capped = RunTrialToFolder(spec, (dir.path() / "capped").string(), false);
  EXPECT_GT(capped.compute.time_capped_plans, 0);
  EXPECT_LT(capped.compute.time_capped_plans, capped.plan_cycles);  // OA sites need no tour
  EXPECT_EQ(MetricsOf(dir.path() / "capped")["compute"]["time_capped_plans"],
            capped.compute.time_capped_plans);
  EXPECT_NE(TimeCapWarning(capped), "");
  spec.params = {{"planner.tour-exact-max-nodes", 0.0}, {"planner.tour-time-limit", 1e3}};
  EXPECT_EQ(RunTrial(spec).compute.time_capped_plans, 0);
}

// Registration that never passes its checks leaves the robot lost: the run ends with status
// `lost`, its folder written whole.
TEST(Trial, LiDAROdometryThatKeepsFailingEndsTheRunLost) {
  test::ScratchDir dir;
  TrialSpec spec = ShortTrial(2);
  spec.params = {{"localization.mode", static_cast<double>(LocalizationMode::kLidar)},
                 {"localization.max-fitness", 1e-9},
                 {"localization.lost-after", 3}};
  const TrialResult r = RunTrialToFolder(spec, (dir.path() / "lost").string(), false);
  EXPECT_EQ(r.status, TrialStatus::kLost);
  EXPECT_FALSE(EndedNormally(r.status));
  EXPECT_EQ(r.registrations.refused, 3);
  EXPECT_EQ(r.registrations.diverged, 3);
  const nlohmann::json m = MetricsOf(dir.path() / "lost");
  EXPECT_EQ(m["status"], "lost");
  EXPECT_EQ(m["localization"]["registrations"]["refused"], 3);
  for (const char* f : kDataFiles) EXPECT_TRUE(fs::is_regular_file(dir.path() / "lost" / f)) << f;
}

TEST(Trial, ReplaysFromItsFolderBitForBit) {
  test::ScratchDir dir;
  const fs::path a = dir.path() / "a", replay = dir.path() / "replay";
  TrialSpec spec = ShortTrial(2);
  // Named relative to the working folder, as a user types it: the replay records the same name.
  spec.world = fs::relative(spec.world).string();
  spec.params = {{"planner.nms-radius", 5.0}, {"tracker.speed", 0.9}};
  spec.budget = {BudgetKind::kDistance, 10.0};
  RunTrialToFolder(spec, a.string(), false);
  const TrialSpec stored = ReadTrialSpec(a.string());
  EXPECT_EQ(stored.world, spec.world);
  EXPECT_EQ(stored.seed, spec.seed);
  EXPECT_EQ(stored.budget.kind, BudgetKind::kDistance);
  EXPECT_EQ(stored.budget.value, 10.0);
  RunTrialToFolder(stored, replay.string(), false);
  nlohmann::json first = MetricsOf(a), again = MetricsOf(replay);
  EXPECT_EQ(first["params"]["planner.nms-radius"], 5.0);
  EXPECT_EQ(first["params"]["tracker.speed"], 0.9);
  first.erase("compute");
  again.erase("compute");
  EXPECT_EQ(first, again);
  for (const char* f : kDataFiles) EXPECT_TRUE(Read(a / f) == Read(replay / f)) << f;
}

TEST(Trial, ReplayRefusesAChangedOrMissingInput) {
  test::ScratchDir dir;
  fs::copy_file(test::SourcePath("tests/data/trial_yard.yaml"), dir.Path("yard.yaml"));
  TrialSpec spec = ShortTrial(1);
  spec.world = dir.Path("yard.yaml");
  spec.budget = {BudgetKind::kTime, 2.0};
  RunTrialToFolder(spec, dir.Path("t"), false);
  EXPECT_NO_THROW(ReadTrialSpec(dir.Path("t")));
  std::ofstream(dir.Path("yard.yaml"), std::ios::app) << "# edited\n";
  const std::string changed =
      test::ErrorOf<core::InputError>([&] { ReadTrialSpec(dir.Path("t")); });
  EXPECT_NE(changed.find("yard.yaml has changed since it ran"), std::string::npos) << changed;
  fs::remove(dir.Path("yard.yaml"));
  const std::string gone = test::ErrorOf<core::InputError>([&] { ReadTrialSpec(dir.Path("t")); });
  EXPECT_NE(gone.find("yard.yaml is gone"), std::string::npos) << gone;
  const std::string none = test::ErrorOf<core::InputError>([&] { ReadTrialSpec(dir.Path("x")); });
  EXPECT_NE(none.find("spec.json: not found"), std::string::npos) << none;
}

TEST(Trial, StopTokenEndsItInterruptedWithAWholeResult) {
  std::stop_source stop;
  stop.request_stop();
  TrialHooks hooks;
  hooks.stop = stop.get_token();
  const TrialResult r = RunTrial(ShortTrial(1), hooks);
  EXPECT_EQ(r.status, TrialStatus::kInterrupted);
  EXPECT_FALSE(EndedNormally(r.status));
  EXPECT_GE(r.timeline.size(), 2u);  // the start and the end
  EXPECT_LT(r.sim_time_s, 0.1);      // the first step
}

TEST(Trial, ReportsProgressThroughTheCallback) {
  TrialSpec spec = ShortTrial(1);
  spec.budget = {BudgetKind::kDistance, 8.0};
  std::vector<TrialProgress> reports;
  TrialHooks hooks;
  hooks.every = 1.0;
  hooks.progress = [&](const TrialProgress& p) { reports.push_back(p); };
  const TrialResult r = RunTrial(spec, hooks);
  ASSERT_GE(reports.size(), 2u) << r.reason;  // every simulated second until it ends
  EXPECT_NEAR(reports[0].t, 1.0, 0.01);
  EXPECT_NEAR(reports[1].t, 2.0, 0.01);
  EXPECT_STREQ(reports[0].budget_unit, "m");
  EXPECT_EQ(reports[0].budget_limit, 8.0);
  EXPECT_LE(reports.size(), static_cast<std::size_t>(r.sim_time_s / 1.0));
  for (std::size_t i = 1; i < reports.size(); ++i) {
    EXPECT_GE(reports[i].coverage, reports[i - 1].coverage);
  }
  EXPECT_LE(reports.back().coverage, r.coverage);
}

}  // namespace
}  // namespace autoscan::trial

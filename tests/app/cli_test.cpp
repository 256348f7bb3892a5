// The autoscan command as a user runs it: exit codes, messages, output folders.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "autoscan/render/image.h"
#include "autoscan/sim/field_cloud.h"
#include "cli_support.h"
#include "test_support.h"

namespace autoscan {
namespace {

namespace fs = std::filesystem;

std::string World(const std::string& name) { return test::SourcePath("worlds/" + name + ".yaml"); }

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::size_t CountLines(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Each (arguments, expected message) case exits 2 with one line holding the message, and leaves
// no `out` behind.
void ExpectRefused(const std::vector<std::pair<std::string, std::string>>& cases,
                   const std::string& out) {
  for (const auto& [args, expected] : cases) {
    const Result r = RunAutoscan(args + " --out " + out);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
  }
}

TEST(Cli, VersionAndHelp) {
  const Result v = RunAutoscan("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.output.find("autoscan 0."), std::string::npos) << v.output;
  for (const char* sub : {"run",
                          "drive",
                          "track",
                          "world check",
                          "bench physics",
                          "bench lidar",
                          "bench render",
                          "bench planner",
                          "bench trials",
                          "bench compare",
                          "bench soak",
                          "scan",
                          "render",
                          "cloud ground",
                          "cloud visibility",
                          "cloud fractal",
                          "cloud guidance",
                          "params",
                          "calibrate",
                          "mesh terrain",
                          "mesh husky",
                          "experiment run",
                          "experiment report",
                          "experiment task"}) {
    const Result h = RunAutoscan(std::string(sub) + " --help");
    EXPECT_EQ(h.code, 0) << sub;
    EXPECT_NE(h.output.find("Usage"), std::string::npos) << sub << ": " << h.output;
  }
  const Result drive = RunAutoscan("drive --help");
  EXPECT_NE(drive.output.find("--log-hz FLOAT=50"), std::string::npos)
      << "defaults are shown: " << drive.output;
  // run --help lists the registered planners and trackers, and every key with its default.
  const Result run = RunAutoscan("run --help");
  for (const char* text : {"Planners (--planner):", "  paper: ", "Trackers (--tracker):",
                           "  pure-pursuit: ", "planner.nms-radius", "6 m", "tracker.speed",
                           "trial.commit-seconds", "metrics.coverage-cell"}) {
    EXPECT_NE(run.output.find(text), std::string::npos) << text << ": " << run.output;
  }
  // The flags of `cloud` are the planner's keys, from the same tables.
  const Result cloud = RunAutoscan("cloud guidance --help");
  for (const char* flag : {"--ground-max-slope", "--sigma", "--ghpr-alpha", "--site-graph-k"}) {
    EXPECT_NE(cloud.output.find(flag), std::string::npos) << flag << ": " << cloud.output;
  }
}

TEST(Cli, TheParametersPageIsMadeFromTheTables) {
  // docs/parameters.md is `autoscan params --doc`: a parameter added, changed or documented in
  // its table must be regenerated there (build/ci/app/autoscan params --doc > docs/parameters.md).
  const Result doc = RunAutoscan("params --doc");
  ASSERT_EQ(doc.code, 0) << doc.output;
  std::ifstream in(test::SourcePath("docs/parameters.md"));
  std::stringstream page;
  page << in.rdbuf();
  EXPECT_TRUE(doc.output == page.str())
      << "docs/parameters.md is stale: regenerate it with `autoscan params --doc`";
  for (const char* text : {"## Planner `paper` (`planner.*`)", "| `planner.sigma` | 12 | m |",
                           "## World files: `robot.drive`", "| `effective_track` | 0.91 | m |"}) {
    EXPECT_NE(doc.output.find(text), std::string::npos) << text;
  }
}

TEST(Cli, DriveWritesItsOutputs) {
  test::ScratchDir dir;
  const std::string out = dir.Path("run");
  const Result r = RunAutoscan("drive " + World("flat") + " --cmd \"0.5,0,4;0,0.5,2\" --out " +
                               out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"trajectory.tum", "timeline.csv", "metrics.json"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  const nlohmann::json m = ReadJson(fs::path(out) / "metrics.json");
  EXPECT_EQ(m["status"], "completed");
  EXPECT_NEAR(m["distance_m"].get<double>(), 0.5 * 4,
              0.3);  // 0.5 m/s for 4 s, minus spin-up and stop
  EXPECT_GT(m["energy_j"].get<double>(), 0.0);
  // 50 rows per second over the 6 s course, plus the spawn row, the last row and the header.
  const double course_time = m["sim_time_s"].get<double>() - m["settle_time_s"].get<double>();
  EXPECT_NEAR(course_time, 6.0, 1e-6);
  EXPECT_NEAR(static_cast<double>(CountLines((fs::path(out) / "timeline.csv").string())),
              50 * course_time + 3, 1);
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "run")
        << "no staging folder or temp file left: " << entry.path();
  }
}

// On hills with slip the wheels alone, integrated flat (the drive's odometry_error_m), lose
// the robot by far more than dead reckoning with a gyro and the AHRS's tilt does.
TEST(Cli, DriveLogsTheBeliefOfDeadReckoningBesideTheTruth) {
  test::ScratchDir dir;
  const std::string out = dir.Path("hills");
  const Result r = RunAutoscan("drive " + World("hills") +
                               " --cmd \"0.8,0.3,20;0.8,-0.3,20\" --localization odometry --out " +
                               out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = ReadJson(fs::path(out) / "metrics.json");
  const nlohmann::json& l = m["localization"];
  EXPECT_EQ(l["mode"], "odometry");
  const double believed_error =
      l["drift_percent"].get<double>() / 100 * m["distance_m"].get<double>();
  EXPECT_GT(believed_error, 0.0);
  EXPECT_LT(believed_error, 0.5 * m["odometry_error_m"].get<double>());
  EXPECT_LE(l["ate_rmse_m"].get<double>(), l["ate_max_m"].get<double>());
  EXPECT_TRUE(l["rpe_10m_m"].is_number());
  EXPECT_NE(ReadFile(fs::path(out) / "trajectory_estimated.tum"),
            ReadFile(fs::path(out) / "trajectory.tum"));
  // A slip-heavy turn course among walls: LiDAR odometry keeps the belief far closer than dead
  // reckoning does, and writes no scan files unless asked.
  double ate[2] = {0, 0};
  const char* modes[2] = {"odometry", "lidar"};
  for (int k = 0; k < 2; ++k) {
    const std::string folder = dir.Path(std::string("court-") + modes[k]);
    const Result court = RunAutoscan("drive " + World("bench/courtyard") +
                                     " --cmd \"0.8,0.3,20;0.8,-0.3,20\" --localization " +
                                     modes[k] + " --quiet --out " + folder);
    ASSERT_EQ(court.code, 0) << court.output;
    const nlohmann::json c = ReadJson(fs::path(folder) / "metrics.json");
    EXPECT_EQ(c["localization"]["mode"], modes[k]);
    EXPECT_FALSE(c.contains("lidar"));
    ate[k] = c["localization"]["ate_rmse_m"].get<double>();
    if (k == 1) {
      EXPECT_GT(c["localization"]["registrations"]["tried"].get<long>(), 20);
    }
  }
  EXPECT_LT(ate[1], 0.5 * ate[0]);
  const Result bad = RunAutoscan("drive " + World("flat") + " --cmd \"1,0,1\" --localization gps" +
                                 " --out " + dir.Path("x"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--localization 'gps': use truth, odometry, lidar"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(dir.Path("x")));
}

TEST(Cli, BadInputIsOneLineExitTwoAndNoOutput) {
  test::ScratchDir dir;
  const std::string bad_world =
      dir.Write("bad.yaml", "terrain:\n  plane: {size: [10, 10]}\nrobot:\n  spwan: {x: 0}\n");
  const std::string off_terrain = dir.Write(
      "off.yaml", "terrain:\n  plane: {size: [10, 10]}\nrobot:\n  urdf: " +
                      test::SourcePath("robots/husky/husky.urdf") + "\n  spawn: {x: 50, y: 0}\n");
  const std::string husky = test::SourcePath("robots/husky/husky.urdf");
  const std::string malformed = dir.Write("malformed.yaml", "terrain:\n  plane: {size: [10, 10]\n");
  const std::string nan_size =
      dir.Write("nan.yaml", "terrain:\n  heightfield: {size: [.nan, 10]}\n");
  const std::string inside = dir.Write("inside.yaml",
                                       "terrain:\n  plane: {}\nobjects:\n  - {name: shed, type: "
                                       "box, size: [4, 4, 3]}\nrobot:\n  urdf: " +
                                           husky + "\n");
  const std::string cart =
      dir.Write("cart.urdf",
                "<robot name=\"cart\"><link name=\"base\"><collision><geometry><box size=\"1 1 "
                "1\"/></geometry></collision></link></robot>\n");
  const std::string no_wheels =
      dir.Write("nowheels.yaml", "terrain:\n  plane: {}\nrobot:\n  urdf: " + cart + "\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"drive " + malformed + " --cmd 1,0,1", "malformed.yaml:3"},
      {"drive " + nan_size + " --cmd 1,0,1",
       "terrain.heightfield.size: every entry must be a finite number"},
      {"drive " + inside + " --cmd 1,0,1", "overlaps object 'shed'"},
      {"drive " + no_wheels + " --cmd 1,0,1", "has no wheels"},
      {"drive " + dir.Path("missing.yaml") + " --cmd 1,0,1", "missing.yaml: file not found"},
      {"drive " + bad_world + " --cmd 1,0,1", "did you mean 'spawn'?"},
      {"drive " + off_terrain + " --cmd 1,0,1", "is off the terrain"},
      {"drive " + World("flat") + " --cmd 1,0", "expected v,w,seconds"},
      {"drive " + World("flat") + " --cmd 1,0,1 --log-hz 0", "--log-hz"},
      {"drive " + World("flat") + " --cmd 1,0,1 --bogus", "bogus"},
  };
  ExpectRefused(cases, dir.Path("out"));
  // Nothing but the seven input files is left in the folder.
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    entries += entry.is_regular_file() ? 1 : 100;
  EXPECT_EQ(entries, 7u);
}

TEST(Cli, InterruptedDriveKeepsWhatItWroteAndSaysSo) {
  test::ScratchDir dir;
  const std::string out = dir.Path("run");
  // SIGINT after 1 s of a 10 minute turn in place; timeout passes on the program's exit code.
  const std::string command = "timeout --preserve-status -s INT 1 " +
                              std::string(AUTOSCAN_TEST_BINARY) + " drive " + World("flat") +
                              " --cmd 0,1,600 --quiet --out " + out;
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  std::ifstream metrics_file(fs::path(out) / "metrics.json");
  ASSERT_TRUE(metrics_file.good());
  const nlohmann::json m = nlohmann::json::parse(metrics_file);
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_LT(m["sim_time_s"].get<double>(), 600.0);
  EXPECT_GT(CountLines((fs::path(out) / "trajectory.tum").string()), 2u);
}

TEST(Cli, ScanWritesEachFormat) {
  test::ScratchDir dir;
  for (const char* name : {"s.pcd", "s.ply", "s.bin"}) {
    const Result r =
        RunAutoscan("scan " + World("valley") + " --pose 0,0,30 --sensor vlp16 --threads 2 --out " +
                    dir.Path(name));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("of 28800 rays (vlp16, 2 threads"), std::string::npos)
        << r.output;  // 1800 x 16
    EXPECT_GT(fs::file_size(dir.Path(name)), 100000u) << name;
  }
  // KITTI .bin: 16 bytes per return, and the count the command printed.
  const Result r = RunAutoscan("scan " + World("valley") + " --pose 0,0,30 --sensor vlp16 --out " +
                               dir.Path("s.bin"));
  const std::size_t returns = std::stoul(r.output.substr(r.output.find(": ") + 2));
  EXPECT_EQ(fs::file_size(dir.Path("s.bin")), returns * 16);
}

TEST(Cli, BadSensorSpecsAreOneLineExitTwo) {
  test::ScratchDir dir;
  const std::vector<std::pair<std::string, std::string>> specs = {
      {"channels: {elevation_deg: []}\n", "channels: the sensor has no channels"},
      {"channels: {elevation_deg: [0, 120]}\n",
       "channels.elevation_deg[1] = 120: must be in [-90, 90]"},
      {"channels: {elevation_deg: [0]}\nmin_range: 10\nmax_range: 5\n",
       "max_range = 5: must be > min_range"},
      {"channels: {elevation_deg: [0]}\nrotation_hz: -2\n", "rotation_hz = -2: must be > 0"},
      {"channels: {elevation_deg: [0]}\nmount: {link: mast_top}\n",
       "mount.link = 'mast_top': the robot"},
  };
  for (const auto& [yaml, expected] : specs) {
    const std::string spec = dir.Write("spec.yaml", yaml);
    const Result r = RunAutoscan("scan " + World("flat") + " --pose 0,0,0 --sensor " + spec +
                                 " --out " + dir.Path("s.pcd"));
    EXPECT_EQ(r.code, 2) << yaml << r.output;
    EXPECT_NE(r.output.find("spec.yaml"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(dir.Path("s.pcd")));
  }
}

TEST(Cli, DriveSavesEachRevolution) {
  test::ScratchDir dir;
  const Result r =
      RunAutoscan("drive " + World("flat") + " --cmd 1,0,1 --sensor vlp16 --quiet --out " +
                  dir.Path("run") + " --scans " + dir.Path("scans"));
  ASSERT_EQ(r.code, 0) << r.output;
  // 1 s at 10 Hz: ten revolutions, listed in scans.csv after its header.
  for (int i = 0; i < 10; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "scan_%06d.pcd", i);
    EXPECT_TRUE(fs::exists(fs::path(dir.Path("scans")) / name)) << name;
  }
  EXPECT_EQ(CountLines(dir.Path("scans/scans.csv")), 11u);
  const nlohmann::json m = ReadJson(dir.Path("run/metrics.json"));
  EXPECT_EQ(m["lidar"]["revolutions"], 10);
}

TEST(Cli, BenchLidarCastsInAGivenWorldOrSaysWhyNot) {
  test::ScratchDir dir;
  const std::string json = dir.Path("lidar.json");
  const Result r = RunAutoscan("bench lidar --revolutions 1 --world " +
                               test::SourcePath("tests/data/trial_yard.yaml") + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("trial_yard.yaml"), std::string::npos) << r.output;
  const nlohmann::json m = ReadJson(json);
  EXPECT_EQ(m["world"], test::SourcePath("tests/data/trial_yard.yaml"));
  EXPECT_EQ(m["rays_per_revolution"], 72000);  // Pandar40P: 40 channels x 1,800 columns
  for (const char* rate : {"baseline_rays_per_s", "rays_per_s_1_thread", "rays_per_s_2_threads"}) {
    EXPECT_GT(m[rate].get<double>(), 0.0) << rate;
  }
  const Result missing = RunAutoscan("bench lidar --world " + dir.Path("nowhere.yaml"));
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("nowhere.yaml"), std::string::npos) << missing.output;
  EXPECT_EQ(std::count(missing.output.begin(), missing.output.end(), '\n'), 1) << missing.output;
}

// The visibility score's breakdowns partition its points: the range bands' and the surface
// classes' counts each add up to the whole, and the yard's buildings and ground are among them.
TEST(Cli, BenchPlannerScoresVisibilityByRangeAndSurface) {
  test::ScratchDir dir;
  const std::string json = dir.Path("planner.json");
  const Result r = RunAutoscan("bench planner --quiet --cmd \"0.6,0,6;0.6,0.3,8\" --world " +
                               test::SourcePath("tests/data/trial_yard.yaml") + " --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = ReadJson(json);
  long range_visible = 0, class_visible = 0, range_called = 0, class_called = 0;
  for (const auto& [band, c] : m["visibility_by_range"].items()) {
    range_visible += c["visible"].get<long>();
    range_called += c["called_visible"].get<long>();
  }
  for (const auto& [surface, c] : m["visibility_by_class"].items()) {
    class_visible += c["visible"].get<long>();
    class_called += c["called_visible"].get<long>();
  }
  EXPECT_GT(range_visible, 1000);
  EXPECT_EQ(range_visible, class_visible);
  EXPECT_EQ(range_called, class_called);
  EXPECT_TRUE(m["visibility_by_class"].contains("ground")) << m["visibility_by_class"].dump();
  EXPECT_TRUE(m["visibility_by_class"].contains("building")) << m["visibility_by_class"].dump();
  EXPECT_TRUE(m["visibility_by_range"].contains("0-6 m")) << m["visibility_by_range"].dump();
  const double recall = m["visibility_recall"].get<double>();
  EXPECT_GT(recall, 0.0);
  EXPECT_LE(recall, 1.0);
  // The ground stage's and the path graph's parts, printed and in the report.
  EXPECT_NE(r.output.find("  ground by part (median ms): envelope "), std::string::npos)
      << r.output;
  for (const char* part : {"envelope", "steps", "drops", "labels", "frontier", "thinning"}) {
    EXPECT_GE(m["ms_parts"]["ground"][part].get<double>(), 0.0) << part;
  }
  for (const char* part : {"obstacles", "obstacle index", "support", "nodes", "edges"}) {
    EXPECT_GE(m["ms_parts"]["path_graph"][part].get<double>(), 0.0) << part;
  }
}

TEST(Cli, RenderWritesAPngOrRefusesBadInput) {
  test::ScratchDir dir;
  const Result ok =
      RunAutoscan("render " + World("valley") + " --camera top --width 320 --height 240 --out " +
                  dir.Path("shot.png"));
  if (ok.output.find("no EGL display") != std::string::npos) GTEST_SKIP() << ok.output;
  ASSERT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(dir.Path("shot.png")));
  // A pose inside a tree (a trial's last pose may touch one) is drawn, with a note.
  const Result tree =
      RunAutoscan("render " + World("valley") + " --pose 5,-6,0 --width 64 --height 48 --out " +
                  dir.Path("tree.png"));
  EXPECT_EQ(tree.code, 0) << tree.output;
  EXPECT_NE(tree.output.find("overlaps object 'oak_1': drawn there as asked"), std::string::npos)
      << tree.output;
  std::ofstream(dir.Path("bad.tum")) << "0 0 0 0 0 0 0 1\n1 1 0 0\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--camera fisheye --out " + dir.Path("a.png"), "unknown camera"},
      {"--width 0 --out " + dir.Path("a.png"), "must be in [16, 8192]"},
      {"--out " + dir.Path("a.jpg"), "name it *.png"},
      {"--out /proc/a.png", "cannot write"},
      {"--trajectory " + dir.Path("bad.tum") + " --out " + dir.Path("a.png"),
       "bad.tum:2: 4 numbers; a TUM line is t x y z qx qy qz qw"},
  };
  for (const auto& [args, expected] : bad) {
    const Result r = RunAutoscan("render " + World("flat") + " " + args);
    EXPECT_EQ(r.code, 2) << args << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.Path("a.png")));
  }
}

TEST(Cli, RenderDrawsACloudFieldAPathAndSitesFromFiles) {
  test::ScratchDir dir;
  const Result scan = RunAutoscan("scan " + World("valley") +
                                  " --pose 0,0,30 --sensor vlp16 --out " + dir.Path("cloud.pcd"));
  ASSERT_EQ(scan.code, 0) << scan.output;
  std::ofstream(dir.Path("plan.csv")) << "t,x,y\n0,0,0\n0,-20,-20\n5,0,0\n5,10,0\n5,10,10\n";
  std::ofstream(dir.Path("sites.csv")) << "t,x,y,tau,kind\n5,10,10,0.8,BE\n5,-10,5,0.5,OA\n";
  const std::string base = "render " + World("valley") + " --camera top --width 320 --height 240";
  const Result plain = RunAutoscan(base + " --out " + dir.Path("plain.png"));
  if (plain.output.find("no EGL display") != std::string::npos) GTEST_SKIP() << plain.output;
  ASSERT_EQ(plain.code, 0) << plain.output;
  const Result full =
      RunAutoscan(base + " --cloud " + dir.Path("cloud.pcd") + " --color intensity --path " +
                  dir.Path("plan.csv") + " --sites " + dir.Path("sites.csv") + " --overlay --out " +
                  dir.Path("full.png"));
  ASSERT_EQ(full.code, 0) << full.output;
  const render::Image a = render::ReadPng(dir.Path("plain.png"));
  const render::Image b = render::ReadPng(dir.Path("full.png"));
  int changed = 0, cyan = 0, orange = 0;
  for (int y = 0; y < b.height; ++y) {
    for (int x = 0; x < b.width; ++x) {
      const std::uint8_t* p = b.At(x, y);
      changed += std::memcmp(p, a.At(x, y), 3) != 0;
      cyan += p[0] < 60 && p[1] > 220 && p[2] > 240;                 // the planned path
      orange += p[0] > 200 && p[1] > 90 && p[1] < 170 && p[2] < 40;  // the BE site, lit
    }
  }
  EXPECT_GT(changed, 2000) << "cloud, path, sites and overlay drawn";
  EXPECT_GT(cyan, 20);
  EXPECT_GT(orange, 5);
  EXPECT_LT(b.At(10, 10)[0], a.At(10, 10)[0]) << "the overlay panel darkens the corner";

  std::ofstream(dir.Path("no_xy.csv")) << "t,a,b\n0,1,2\n";
  std::ofstream(dir.Path("bad_row.csv")) << "x,y\n1,2\n3,nan\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {" --cloud " + dir.Path("cloud.pcd") + " --color confidence", "no field 'confidence'"},
      {" --path " + dir.Path("missing.csv"), "file not found"},
      {" --path " + dir.Path("no_xy.csv"), "needs x and y columns"},
      {" --sites " + dir.Path("bad_row.csv"), "bad_row.csv:3: column y: 'nan' is not a finite"},
      {" --scan --cloud " + dir.Path("cloud.pcd"), "draw one of them"},
      {" --scan --color time", "use height, label or intensity"},
  };
  for (const auto& [args, expected] : bad) {
    const Result r = RunAutoscan(base + args + " --out " + dir.Path("bad.png"));
    EXPECT_EQ(r.code, 2) << args << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir.Path("bad.png")));
  }
}

// A scan seen from its own origin: every return is visible by definition, so the share marked
// visible is the recall. The default method keeps it at 0.9 or more in every range band up to
// 24 m, in a courtyard of walls and among trees.
TEST(Cli, AScanSeenFromItsOwnOriginIsVisibleInEveryBand) {
  test::ScratchDir dir;
  for (const char* world : {"bench/courtyard", "bench/square_trees"}) {
    ASSERT_EQ(RunAutoscan("scan " + World(world) + " --pose 1,2,30 --frame sensor --out " +
                          dir.Path("s.pcd"))
                  .code,
              0);
    const Eigen::Vector3d v = sim::ReadCloudFile(dir.Path("s.pcd")).viewpoint.translation();
    const std::string viewpoint =
        std::to_string(v.x()) + "," + std::to_string(v.y()) + "," + std::to_string(v.z());
    // The sensor-frame scan placed in the world by its VIEWPOINT.
    const Result r =
        RunAutoscan("cloud visibility " + dir.Path("s.pcd") + " --apply-viewpoint -o " +
                    dir.Path("v.pcd") + " --viewpoint " + viewpoint);
    ASSERT_EQ(r.code, 0) << r.output;
    const sim::FieldCloud seen = sim::ReadCloudFile(dir.Path("v.pcd"));
    const std::vector<float> visible = seen.Floats("visible");
    std::array<int, 3> total{}, marked{};
    for (std::size_t i = 0; i < visible.size(); ++i) {
      const double range = (seen.points[i].cast<double>() - v).norm();
      const std::size_t band = range < 6 ? 0 : range < 12 ? 1 : 2;
      if (range >= 24) continue;
      ++total[band];
      marked[band] += visible[i] > 0.5f;
    }
    for (std::size_t b = 0; b < total.size(); ++b) {
      ASSERT_GT(total[b], 1000) << world << " band " << b;
      EXPECT_GE(marked[b], 0.9 * total[b]) << world << " band " << b;
    }
  }
  const Result bad = RunAutoscan("cloud visibility " + dir.Path("s.pcd") + " -o " +
                                 dir.Path("x.pcd") + " --viewpoint 0,0,1 --visibility hull");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("'hull' is not one of ghpr, ghpr-exp, depth, rays"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(dir.Path("x.pcd")));
}

TEST(Cli, CloudCommandsKeepEveryPointAndAddTheirFields) {
  test::ScratchDir dir;
  ASSERT_EQ(RunAutoscan("scan " + World("valley") +
                        " --pose 0,0,0 --sensor vlp16 --frame world --out " + dir.Path("s.pcd"))
                .code,
            0);
  const sim::FieldCloud input = sim::ReadCloudFile(dir.Path("s.pcd"));
  const Result ground =
      RunAutoscan("cloud ground " + dir.Path("s.pcd") + " -o " + dir.Path("g.pcd"));
  ASSERT_EQ(ground.code, 0) << ground.output;
  EXPECT_NE(ground.output.find("ground precision"), std::string::npos) << ground.output;
  const sim::FieldCloud g = sim::ReadCloudFile(dir.Path("g.pcd"));
  ASSERT_EQ(g.points.size(), input.points.size());
  EXPECT_EQ(g.points.front(), input.points.front());  // same order
  EXPECT_EQ(g.points.back(), input.points.back());
  EXPECT_EQ(g.Find("ring")->values, input.Find("ring")->values);  // input fields kept
  EXPECT_EQ(g.Find("ring")->type, input.Find("ring")->type);      // with their types
  const std::vector<float> flags = g.Floats("ground");
  EXPECT_GT(std::count(flags.begin(), flags.end(), 1.0f), 1000);
  const Result guidance =
      RunAutoscan("cloud guidance " + dir.Path("s.pcd") + " -o " + dir.Path("t.pcd") +
                  " --robot 0,0,0.5 --viewpoint 0,0,1.2 --history \"3,3,1.2\" --sites " +
                  dir.Path("sites.csv"));
  ASSERT_EQ(guidance.code, 0) << guidance.output;
  const sim::FieldCloud t = sim::ReadCloudFile(dir.Path("t.pcd"));
  for (const char* f : {"ground", "phi_d", "phi_m", "phi", "rho", "rho_smooth", "tau"}) {
    EXPECT_EQ(t.Floats(f).size(), input.points.size()) << f;
  }
  std::ifstream sites(dir.Path("sites.csv"));
  std::string header, first;
  std::getline(sites, header);
  EXPECT_EQ(header, "site,x,y,z,tau,kind,phi_m,rho_smooth,point");
  EXPECT_TRUE(static_cast<bool>(std::getline(sites, first))) << "at least one site";
  ASSERT_EQ(RunAutoscan("cloud fractal " + dir.Path("s.pcd") + " --fractal-radius 0.5 -o " +
                        dir.Path("f.pcd"))
                .code,
            0);
  ASSERT_EQ(RunAutoscan("cloud visibility " + dir.Path("s.pcd") + " -o " + dir.Path("v.pcd") +
                        " --viewpoint 0,0,1.2")
                .code,
            0);
  // The same cloud as KITTI .bin and as XYZ text.
  ASSERT_EQ(RunAutoscan("scan " + World("flat") + " --pose 0,0,0 --sensor vlp16 --out " +
                        dir.Path("s.bin"))
                .code,
            0);
  EXPECT_EQ(RunAutoscan("cloud ground " + dir.Path("s.bin") + " -o " + dir.Path("b.pcd")).code, 0);
  // NaN placeholder points are left out and counted; --compress writes binary_compressed.
  std::ofstream(dir.Path("nan.xyz")) << "0 0 0\n1 nan 0\n1 0 0\n0 1 0\n";
  const Result nan =
      RunAutoscan("cloud ground " + dir.Path("nan.xyz") + " --compress -o " + dir.Path("nan.pcd"));
  ASSERT_EQ(nan.code, 0) << nan.output;
  EXPECT_NE(nan.output.find("dropped 1 points whose x, y or z is not finite"), std::string::npos)
      << nan.output;
  EXPECT_EQ(sim::ReadCloudFile(dir.Path("nan.pcd")).points.size(), 3u);
  std::ifstream compressed(dir.Path("nan.pcd"));
  std::stringstream nan_text;
  nan_text << compressed.rdbuf();
  EXPECT_NE(nan_text.str().find("DATA binary_compressed"), std::string::npos);
  std::ofstream(dir.Path("word.xyz")) << "0 0 0\n1 one 0\n";
  std::ofstream(dir.Path("p.xyz")) << "0 0 0\n1 0 0\n0 1 0\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"cloud visibility " + dir.Path("s.pcd") + " -o " + dir.Path("x.pcd"), "needs --viewpoint"},
      {"cloud ground " + dir.Path("word.xyz") + " -o " + dir.Path("x.pcd"),
       "word.xyz:2: expected x y z numbers"},
      {"cloud ground " + dir.Path("p.xyz") + " --origin 1,2 -o " + dir.Path("x.pcd"),
       "--origin '1,2': give x,y,z"},
      {"cloud ground " + dir.Path("p.xyz") + " --apply-viewpoint -o " + dir.Path("x.pcd"),
       "only PCD files carry a VIEWPOINT"},
      {"cloud ground " + dir.Path("s.las") + " -o " + dir.Path("x.pcd"),
       "unknown point cloud type"},
      {"cloud ground " + dir.Path("p.xyz") + " -o " + dir.Path("x.ply"), "name it *.pcd"},
      {"cloud ground " + dir.Path("p.xyz") + " --ground-max-slope 95 -o " + dir.Path("x.pcd"),
       "ground: --ground-max-slope = 95: must be in (0, 89]"},
      {"cloud guidance " + dir.Path("p.xyz") + " --robot 0,0 -o " + dir.Path("x.pcd"),
       "give x,y,z"},
      {"cloud guidance " + dir.Path("p.xyz") + " --robot 0,0,0 --min-tau 2 -o " + dir.Path("x.pcd"),
       "guidance: --min-tau = 2: must be in [0, 1]"},
  };
  for (const auto& [args, expected] : bad) {
    const Result r = RunAutoscan(args);
    EXPECT_EQ(r.code, 2) << args << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir.Path("x.pcd")));
  }
}

TEST(Cli, TrackDrivesAPathAndWritesItsErrors) {
  test::ScratchDir dir;
  {
    std::ofstream path(dir.Path("l.csv"));
    path << "x,y\n0,0\n6,0\n10,3\n";
  }
  const Result r = RunAutoscan("track " + World("flat") + " --path " + dir.Path("l.csv") +
                               " --quiet --out " + dir.Path("t"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = ReadJson(dir.Path("t/summary.json"));
  EXPECT_EQ(s["status"], "arrived");
  EXPECT_LT(s["cross_track_max_m"].get<double>(), 0.3);
  EXPECT_GT(s["distance_m"].get<double>(), 10.0);
  EXPECT_GT(s["energy_j"].get<double>(), 0.0);
  std::ifstream csv(dir.Path("t/tracking.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header,
            "t,x,y,yaw,v_cmd,w_cmd,v,w,cross_track,heading_error,speed_error,progress,rotating,"
            "blocked");
  EXPECT_TRUE(fs::exists(dir.Path("t/trajectory.tum")));
  EXPECT_EQ(s["localization"]["mode"], "truth");
  // The tracker can go by dead reckoning; its errors stay the truth's.
  const Result odometry = RunAutoscan("track " + World("flat") + " --path " + dir.Path("l.csv") +
                                      " --localization odometry --quiet --out " + dir.Path("o"));
  ASSERT_EQ(odometry.code, 0) << odometry.output;
  const nlohmann::json o = ReadJson(dir.Path("o/summary.json"));
  EXPECT_EQ(o["localization"]["mode"], "odometry");
  EXPECT_GT(o["localization"]["ate_max_m"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(dir.Path("o/trajectory_estimated.tum")));
  // Every tracker's keys are flags; the second tracker drives the same path.
  const Result stanley =
      RunAutoscan("track " + World("flat") + " --path " + dir.Path("l.csv") +
                  " --tracker stanley --stanley.gain 2 --quiet --out " + dir.Path("s"));
  ASSERT_EQ(stanley.code, 0) << stanley.output;
  const nlohmann::json st = ReadJson(dir.Path("s/summary.json"));
  EXPECT_EQ(st["tracker"], "stanley");
  EXPECT_EQ(st["params"]["stanley.gain"], 2.0);
  EXPECT_LT(st["cross_track_max_m"].get<double>(), 0.3);
  std::ofstream(dir.Path("one.csv")) << "x,y\n0,0\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--path " + dir.Path("l.csv") + " --tracker.speed -1", "speed = -1: must be > 0"},
      {"--path " + dir.Path("one.csv"), "at least 2 points"},
      {"--path " + dir.Path("none.csv"), "file not found"},
      {"--path " + dir.Path("l.csv") + " --tracker.rate 0", "--tracker.rate must be > 0"},
      {"--path " + dir.Path("l.csv") + " --stanley.gain 2",
       "not a parameter of tracker 'pure-pursuit'"},
  };
  for (const auto& [args, expected] : bad) {
    const Result b = RunAutoscan("track " + World("flat") + " " + args + " --out " + dir.Path("x"));
    EXPECT_EQ(b.code, 2) << args << b.output;
    EXPECT_NE(b.output.find(expected), std::string::npos) << args << ": " << b.output;
    EXPECT_FALSE(fs::exists(dir.Path("x")));
  }
}

// `track --video` records the run like `drive --video`; a video inside --out lands in the
// folder; recording changes nothing of the run.
TEST(Cli, TrackRecordsAVideoOfTheRun) {
  test::ScratchDir dir;
  std::ofstream(dir.Path("l.csv")) << "x,y\n0,0\n6,0\n10,3\n";
  const std::string track = "track " + World("flat") + " --path " + dir.Path("l.csv") + " --quiet";
  const Result r =
      RunAutoscan(track + " --video " + dir.Path("v/run.mp4") +
                  " --fps 5 --width 320 --height 240 --snapshot-every 5 --out " + dir.Path("v"));
  if (r.output.find("no EGL display") != std::string::npos) GTEST_SKIP() << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = ReadJson(dir.Path("v/summary.json"));
  const double seconds = s["time_to_finish_s"].get<double>();
  EXPECT_NEAR(s["video"]["frames"].get<double>(), 5.0 * seconds, 2.0);
  EXPECT_EQ(s["video"]["snapshots"], static_cast<int>(seconds / 5.0) + 1);
  EXPECT_GT(fs::file_size(dir.Path("v/run.mp4")), 1000u);
  EXPECT_TRUE(fs::exists(dir.Path("v/snapshots/000001.png")));
  ASSERT_EQ(RunAutoscan(track + " --out " + dir.Path("plain")).code, 0);
  EXPECT_EQ(ReadFile(dir.Path("plain/tracking.csv")), ReadFile(dir.Path("v/tracking.csv")));
}

// `tune` writes its folder; its best.yaml given to `track --tracker-params` drives the course as
// the search did; a bad spec is one line, exit 2, and no folder.
TEST(Cli, TuneWritesParamsThatTrackReplays) {
  test::ScratchDir dir;
  std::ofstream(dir.Path("corner.csv")) << "x,y\n0,0\n4,0\n6,3\n";
  const std::string spec = dir.Path("t.yaml");
  std::ofstream(spec) << "tracker: stanley\ntraining:\n  - {world: " << World("flat")
                      << ", path: corner.csv}\nparams:\n  stanley.gain: {min: 0.5, max: 4}\n"
                      << "evaluations: 5\n";
  const Result r = RunAutoscan("tune " + spec + " --out " + dir.Path("tune") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"best.yaml", "evaluations.csv", "courses.csv", "report.md", "summary.json",
                        "convergence.svg", "convergence.png", "courses.svg"}) {
    EXPECT_TRUE(fs::exists(dir.Path(std::string("tune/") + f))) << f;
  }
  const nlohmann::json summary = ReadJson(dir.Path("tune/summary.json"));
  EXPECT_EQ(summary["evaluations"], 5);  // beside the defaults' evaluation 0
  const std::string courses = ReadFile(dir.Path("tune/courses.csv"));
  const std::size_t tuned = courses.find(",tuned,arrived,");
  ASSERT_NE(tuned, std::string::npos) << courses;
  const double rms = std::stod(courses.substr(tuned + std::string(",tuned,arrived,").size()));
  const Result track = RunAutoscan("track " + World("flat") + " --path " + dir.Path("corner.csv") +
                                   " --tracker-params " + dir.Path("tune/best.yaml") +
                                   " --quiet --out " + dir.Path("track"));
  ASSERT_EQ(track.code, 0) << track.output;
  const nlohmann::json s = ReadJson(dir.Path("track/summary.json"));
  EXPECT_EQ(s["tracker"], "stanley");
  EXPECT_NEAR(s["cross_track_rms_m"].get<double>(), rms, 1e-12);

  std::ofstream(dir.Path("bad.yaml"))
      << "tracker: stanley\ntraining:\n  - {world: " << World("flat") << ", path: corner.csv}\n"
      << "params:\n  stanley.gain: {min: 0, max: 4}\n";
  const Result bad = RunAutoscan("tune " + dir.Path("bad.yaml") + " --out " + dir.Path("bad"));
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("params.stanley.gain.min"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(dir.Path("bad")));
}

TEST(Cli, DriveRecordsAVideoAndSnapshotsEvenWhenInterrupted) {
  test::ScratchDir dir;
  const Result r = RunAutoscan(
      "drive " + World("flat") + " --cmd 0.5,0.2,3 --quiet --video " + dir.Path("drive.mp4") +
      " --fps 10 --width 320 --height 240 --snapshot-every 1 --scans " + dir.Path("scans") +
      " --display-points 5000 --out " + dir.Path("run"));
  if (r.output.find("no EGL display") != std::string::npos) GTEST_SKIP() << r.output;
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json m = ReadJson(dir.Path("run/metrics.json"));
  EXPECT_EQ(m["video"]["frames"], 30);    // 3 s at 10 frames per simulated second
  EXPECT_EQ(m["video"]["snapshots"], 3);  // at 0, 1 and 2 s
  // Every revolution's points reach the display cloud, which keeps within its budget.
  EXPECT_GT(m["video"]["points_scanned"].get<int>(), 100000);
  EXPECT_LE(m["video"]["points_drawn"].get<int>(), 5000);
  EXPECT_GT(m["video"]["points_drawn"].get<int>(), 1000);
  EXPECT_TRUE(fs::exists(dir.Path("run/snapshots/000002.png")));
  EXPECT_GT(fs::file_size(dir.Path("drive.mp4")), 1000u);
  // Interrupted by SIGINT mid-run: the video is still finished and moved into place.
  const std::string command = "timeout --preserve-status -s INT 2 " +
                              std::string(AUTOSCAN_TEST_BINARY) + " drive " + World("flat") +
                              " --cmd 0,1,600 --quiet --video " + dir.Path("cut.mp4") +
                              " --width 320 --height 240 --out " + dir.Path("cut");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  const nlohmann::json cut = ReadJson(dir.Path("cut/metrics.json"));
  EXPECT_EQ(cut["status"], "interrupted");
  EXPECT_GT(cut["video"]["frames"].get<int>(), 0);
  // An MP4 that was finished ends with its index; a truncated one would lack the 'moov' box.
  std::ifstream video(dir.Path("cut.mp4"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(video)),
                          std::istreambuf_iterator<char>());
  EXPECT_NE(bytes.find("moov"), std::string::npos);
  // The world's fixed camera works for videos too.
  const Result fixed =
      RunAutoscan("drive " + World("valley") + " --cmd 0.5,0,1 --quiet --camera fixed --video " +
                  dir.Path("fixed.mp4") + " --width 320 --height 240 --out " + dir.Path("fixed"));
  EXPECT_EQ(fixed.code, 0) << fixed.output;
  EXPECT_TRUE(fs::exists(dir.Path("fixed.mp4")));
  // Odd sizes are refused before any work.
  const Result odd = RunAutoscan("drive " + World("flat") + " --cmd 1,0,1 --video " +
                                 dir.Path("odd.mp4") + " --width 321 --out " + dir.Path("odd"));
  EXPECT_EQ(odd.code, 2) << odd.output;
  EXPECT_NE(odd.output.find("must be even"), std::string::npos) << odd.output;
  EXPECT_FALSE(fs::exists(dir.Path("odd")));
  EXPECT_FALSE(fs::exists(dir.Path("odd.mp4")));
  // A run that fails after the video was opened (spawn off the terrain) leaves no video.
  const std::string off = dir.Write(
      "off.yaml", "terrain:\n  plane: {size: [10, 10]}\nrobot:\n  urdf: " +
                      test::SourcePath("robots/husky/husky.urdf") + "\n  spawn: {x: 50, y: 0}\n");
  const Result failed =
      RunAutoscan("drive " + off + " --cmd 1,0,1 --video " + dir.Path("failed.mp4") +
                  " --width 320 --height 240 --out " + dir.Path("failed"));
  EXPECT_EQ(failed.code, 2) << failed.output;
  EXPECT_FALSE(fs::exists(dir.Path("failed.mp4")));
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  }
}

TEST(Cli, RefusesToReplaceUnlessForcedOrToldToOverwrite) {
  test::ScratchDir dir;
  dir.Write("run/keep.txt", "precious");
  const std::string args =
      "drive " + World("flat") + " --cmd 0.2,0,0.5 --quiet --out " + dir.Path("run");
  const Result refused = RunAutoscan(args);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.output.find("pass --force"), std::string::npos) << refused.output;
  EXPECT_TRUE(fs::exists(dir.Path("run/keep.txt")));
  const Result replaced = RunAutoscan(args + " --force");
  EXPECT_EQ(replaced.code, 0) << replaced.output;
  EXPECT_FALSE(fs::exists(dir.Path("run/keep.txt")));
  EXPECT_TRUE(fs::exists(dir.Path("run/metrics.json")));
  // The old name still works.
  dir.Write("run/keep.txt", "precious");
  const Result overwritten = RunAutoscan(args + " --overwrite");
  EXPECT_EQ(overwritten.code, 0) << overwritten.output;
  EXPECT_FALSE(fs::exists(dir.Path("run/keep.txt")));
}

TEST(Cli, WorldCheckSummarisesEveryShippedWorld) {
  for (const char* name : {"flat", "hills", "ramps", "valley"}) {
    const Result r = RunAutoscan("world check " + World(name));
    EXPECT_EQ(r.code, 0) << name << ": " << r.output;
    for (const char* part : {"terrain:", "extent", "triangles:", "objects:", "region:", "area",
                             "spawn:", "settled in"}) {
      EXPECT_NE(r.output.find(part), std::string::npos) << name << " lacks '" << part << "':\n"
                                                        << r.output;
    }
  }
  const Result valley = RunAutoscan("world check " + World("valley"));
  EXPECT_NE(valley.output.find("objects: 9 (building 3, other 1, vegetation 4, wall 1)"),
            std::string::npos)
      << valley.output;
}

TEST(Cli, WorldImportWritesAWorldThatChecksAndRefusesBadInput) {
  test::ScratchDir dir;
  const std::string sdf = dir.Write("yard.sdf", R"(<?xml version="1.0"?>
<sdf version="1.7"><world name="yard">
  <model name="ground_plane"><static>true</static><link name="link"><collision name="c">
    <geometry><plane><normal>0 0 1</normal><size>60 40</size></plane></geometry></collision></link>
  </model>
  <model name="shed"><static>true</static><pose>8 6 1 0 0 0</pose><link name="link">
    <collision name="c"><geometry><box><size>3 2 2</size></box></geometry></collision></link>
  </model>
</world></sdf>
)");
  const std::string out = dir.Path("worlds/yard.yaml");
  const Result r = RunAutoscan("world import " + sdf + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("terrain: plane 60 x 40 m from 'ground_plane'"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("classes: 1 building"), std::string::npos) << r.output;
  const Result check = RunAutoscan("world check --no-spawn " + out);
  EXPECT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("objects: 1 (building 1)"), std::string::npos) << check.output;

  const Result sdf_as_world = RunAutoscan("world check " + sdf);
  EXPECT_EQ(sdf_as_world.code, 2);
  EXPECT_NE(sdf_as_world.output.find("convert it with autoscan world import"), std::string::npos)
      << sdf_as_world.output;
  ExpectRefused({{"world import " + dir.Path("none.world"), "none.world: SDF file not found"},
                 {"world import " + dir.Write("w.sdf",
                                              "<sdf version=\"1.7\"><world name=\"w\">"
                                              "<model name=\"m\"><pose>1</pose></model>"
                                              "</world></sdf>"),
                  "(libsdformat)"}},
                dir.Path("refused.yaml"));
}

TEST(Cli, TheShippedGazeboExampleImportsAsTheReadmeShows) {
  test::ScratchDir dir;
  const std::string out = dir.Path("yard.yaml");
  const Result r =
      RunAutoscan("world import " + test::SourcePath("worlds/gazebo/yard.world") +
                  " --model-path " + test::SourcePath("worlds/gazebo/models") + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("objects: 2 box, 1 cylinder, 4 mesh, 1 sphere"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("classes: 2 building, 1 other, 1 rock, 4 vegetation"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("left out: 1 lights, 1 non-static models"), std::string::npos)
      << r.output;
  EXPECT_EQ(RunAutoscan("world check --no-spawn " + out).code, 0);
}

TEST(Cli, MeshTerrainRegeneratesTheShippedValleyMesh) {
  test::ScratchDir dir;
  const Result r =
      RunAutoscan("mesh terrain " + test::SourcePath("worlds/sources/valley_terrain.yaml") +
                  " --out " + dir.Path("valley.obj"));
  ASSERT_EQ(r.code, 0) << r.output;
  auto body = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] != '#') s << line << '\n';
    }
    return s.str();
  };
  EXPECT_EQ(body(dir.Path("valley.obj")), body(test::SourcePath("worlds/meshes/valley.obj")));
}

TEST(Cli, MeshHuskyRegeneratesTheShippedMeshes) {
  test::ScratchDir dir;
  const Result r = RunAutoscan("mesh husky --out " + dir.Path("meshes"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* name : {"chassis.obj", "wheel.obj", "mast.obj", "lidar.obj"}) {
    std::ifstream a(dir.Path(std::string("meshes/") + name)),
        b(test::SourcePath(std::string("robots/husky/meshes/") + name));
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    EXPECT_EQ(sa.str(), sb.str()) << name;
  }
}

}  // namespace
}  // namespace autoscan

namespace autoscan {
namespace {

TEST(Cli, RunRefusesBadInputWithOneLineAndExitTwo) {
  test::ScratchDir dir;
  const std::string yard = test::SourcePath("tests/data/trial_yard.yaml");
  const std::string outside = test::SourcePath("tests/data/trial_yard_spawn_outside.yaml");
  const std::string not_trial = dir.Path("notes");
  fs::create_directories(not_trial);
  dir.Write("notes/todo.txt", "keep me\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run " + yard + " --planner papr", "unknown planner (did you mean 'paper'?)"},
      {"run " + yard + " --param tracker.sped=1", "did you mean 'tracker.speed'?"},
      {"run " + yard + " --param tracker.speed=fast", "is not a finite number"},
      {"run " + yard + " --param planner.visibility=hull",
       "--param planner.visibility: 'hull' is not one of ghpr, ghpr-exp, depth, rays"},
      {"run " + yard + " --budget-s 0", "--budget-s: must be a positive number"},
      {"run " + yard + " --budget-wh -2", "--budget-wh: must be a positive number"},
      {"run " + yard + " --budget-m 10 --budget-s 10", "excludes"},
      {"run " + outside, "robot.spawn (15.000000, 0.000000) is outside the region"},
      {"run " + dir.Path("missing.yaml"), "missing.yaml: file not found"},
  };
  ExpectRefused(cases, dir.Path("out"));
  const std::vector<std::pair<std::string, std::string>> more = {
      {"run " + yard + " --tracker pure-persuit", "unknown tracker (did you mean 'pure-pursuit'?)"},
      {"run " + yard + " --param planner.lambda=1.5", "planner.lambda = 1.5: must be in [0, 1]"},
      {"run " + yard + " --param octo.resolution=0.1", "--param octo.resolution: unknown key"},
      {"run " + yard + " --param tracker.min-lookahead=3",
       "tracker.min-lookahead = 3: must be <= tracker.max-lookahead (2.5)"},
      {"run " + yard + " --robot " + dir.Path("none.urdf"), "none.urdf"},
      {"run " + yard + " --sensor nosuch", "nosuch"},
      {"run --from " + dir.Path("notes"), "spec.json: not found"},
      {"run", "give a WORLD file (or --from TRIALDIR)"},
  };
  ExpectRefused(more, dir.Path("out"));
  // A folder that is not a trial folder is never written into, --force or not.
  for (const char* force : {"", " --force"}) {
    const Result r = RunAutoscan("run " + yard + " --out " + not_trial + force);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("is not a trial folder"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::exists(dir.Path("notes/todo.txt")));
}

TEST(Cli, RunWritesATrialFolderAndReplacesItOnlyWithForce) {
  test::ScratchDir dir;
  const std::string yard = test::SourcePath("tests/data/trial_yard.yaml");
  const std::string out = dir.Path("trial");
  const Result r = RunAutoscan("run " + yard + " --budget-m 20 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("autoscan run: "), std::string::npos) << r.output;
  const auto metrics = ReadJson(out + "/metrics.json");
  EXPECT_TRUE(metrics["status"] == "budget" || metrics["status"] == "completed")
      << metrics["reason"];
  const Result again = RunAutoscan("run " + yard + " --budget-m 20 --out " + out);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("pass --force"), std::string::npos) << again.output;
  const Result forced = RunAutoscan(
      "run --param tracker.speed=0.8 --param trial.plan-period=3 --param planner.visibility=ghpr " +
      yard + " --budget-m 3 --quiet --force --out " + out);
  EXPECT_EQ(forced.code, 0) << forced.output;
  EXPECT_TRUE(forced.output.empty()) << forced.output;  // --quiet: nothing on stderr
  const auto replaced = ReadJson(out + "/metrics.json");
  EXPECT_EQ(replaced["budget"]["kind"], "distance");
  EXPECT_EQ(replaced["params"]["tracker.speed"], 0.8);
  EXPECT_EQ(replaced["params"]["trial.plan-period"], 3.0);
  EXPECT_EQ(replaced["params"]["planner.visibility"], 0.0);  // a choice by name, stored by index
  EXPECT_EQ(metrics["params"]["planner.visibility"], 2.0);   // the default: depth
  for (const char* key : {"refined", "smoothed", "turn_rad_per_m_median", "turns_over_30_deg"}) {
    EXPECT_TRUE(metrics["plans"].contains(key)) << key;
  }
  EXPECT_GT(metrics["distance_m"].get<double>(), 0.5);
  const Result help = RunAutoscan("run --help");
  EXPECT_NE(help.output.find("planner.nms-radius"), std::string::npos) << help.output;
}

// Two seeds of a short trial as two worker processes: one row each, in seed order, and the same
// trial folders as `autoscan run` writes.
TEST(Cli, RunFromATrialFolderReplaysItAndRefusesToChangeIt) {
  test::ScratchDir dir;
  const std::string yard = test::SourcePath("tests/data/trial_yard.yaml");
  const Result first = RunAutoscan("run " + yard +
                                   " --seed 3 --budget-m 8 --param tracker.speed=0.9 "
                                   "--quiet --out " +
                                   dir.Path("t"));
  ASSERT_EQ(first.code, 0) << first.output;
  const Result replay = RunAutoscan("run --from " + dir.Path("t") + " --quiet --threads 1");
  ASSERT_EQ(replay.code, 0) << replay.output;
  for (const char* f :
       {"timeline.csv", "trajectory.tum", "map.pcd", "plan.csv", "sites.csv", "unscanned.csv"}) {
    EXPECT_TRUE(ReadFile(fs::path(dir.Path("t")) / f) ==
                ReadFile(fs::path(dir.Path("t-replay")) / f))
        << f;
  }
  std::ifstream a(dir.Path("t/metrics.json")), b(dir.Path("t-replay/metrics.json"));
  nlohmann::json ma = nlohmann::json::parse(a), mb = nlohmann::json::parse(b);
  EXPECT_EQ(ma["params"]["tracker.speed"], 0.9);
  ma.erase("compute");
  mb.erase("compute");
  EXPECT_EQ(ma, mb);
  for (const std::string& flag :
       std::vector<std::string>{" --seed 4", " --param tracker.speed=1", " --budget-s 9",
                                " --planner paper", " --localization odometry", " " + yard}) {
    const Result r = RunAutoscan("run --from " + dir.Path("t") + flag + " --out " + dir.Path("x"));
    EXPECT_EQ(r.code, 2) << flag << ": " << r.output;
    EXPECT_NE(r.output.find("replays the stored spec"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir.Path("x")));
  }
}

TEST(Cli, BenchTrialsRunsJobsInParallelAndTabulatesInOrder) {
  test::ScratchDir dir;
  const std::string yard = test::SourcePath("tests/data/trial_yard.yaml");
  const std::string out = dir.Path("suite");
  const Result r =
      RunAutoscan("bench trials --world " + yard + " --seeds 2 --jobs 2 --budget-s 6 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream csv(out + "/table.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].rfind("scene,seed,status,coverage_%", 0), 0u) << rows[0];
  EXPECT_EQ(rows[1].rfind("trial_yard,1,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("trial_yard,2,", 0), 0u) << rows[2];
  for (const char* seed : {"1", "2"}) {
    const auto m = nlohmann::json::parse(
        std::ifstream(out + "/trial_yard-seed" + std::string(seed) + "/metrics.json"));
    EXPECT_EQ(m["kind"], "autoscan trial");
    EXPECT_EQ(m["seed"], std::stoi(seed));
  }
  EXPECT_TRUE(fs::exists(out + "/table.md"));
  // The summary: one row for the scene, its worst coverage and the seeds short of the target
  // as the table gives them, and the targets missed named.
  const auto cells = [](const std::string& line) {
    std::vector<std::string> split;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) split.push_back(cell);
    return split;
  };
  std::vector<std::string> short_seeds;
  double coverage_min = 100.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double coverage = std::stod(cells(rows[i])[3]);
    coverage_min = std::min(coverage_min, coverage);
    if (coverage < 90.0) short_seeds.push_back(cells(rows[i])[1]);
  }
  std::ifstream summary_csv(out + "/summary.csv");
  std::vector<std::string> summary;
  for (std::string line; std::getline(summary_csv, line);) summary.push_back(line);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0],
            "scene,seeds,ended_normally,coverage_min_%,collisions,real_time_x_median,"
            "real_time_x_min,targets");
  const std::vector<std::string> scene = cells(summary[1]);
  ASSERT_EQ(scene.size(), 8u) << summary[1];
  EXPECT_EQ(scene[0], "trial_yard");
  EXPECT_EQ(scene[1], "2");
  EXPECT_EQ(scene[2], "2");
  EXPECT_NEAR(std::stod(scene[3]), coverage_min, 1e-9);
  EXPECT_LE(std::stod(scene[6]), std::stod(scene[5]));
  if (short_seeds.empty()) {
    EXPECT_EQ(scene[7].find("coverage"), std::string::npos) << scene[7];
  } else {
    const std::string seeds = short_seeds.size() == 1
                                  ? "seed " + short_seeds[0]
                                  : "seeds " + short_seeds[0] + "/" + short_seeds[1];
    EXPECT_NE(scene[7].find("missed: coverage below 90 % (" + seeds + ")"), std::string::npos)
        << scene[7];
  }
  EXPECT_NE(r.output.find("| trial_yard | 2 | 2 |"), std::string::npos) << r.output;
  // A later seed run on its own is the same trial, and bench compare joins the two runs on it.
  const std::string later = dir.Path("later");
  const Result second = RunAutoscan("bench trials --world " + yard +
                                    " --first-seed 2 --seeds 1 --budget-s 6 --out " + later);
  ASSERT_EQ(second.code, 0) << second.output;
  const auto figures = [](const std::string& folder) {
    const auto m = nlohmann::json::parse(std::ifstream(folder + "/trial_yard-seed2/metrics.json"));
    return std::make_pair(m["coverage"]["fraction"].get<double>(), m["distance_m"].get<double>());
  };
  EXPECT_EQ(figures(later), figures(out));
  EXPECT_FALSE(fs::exists(later + "/trial_yard-seed1"));
  const Result compared = RunAutoscan("bench compare --before " + out + " --after " + later);
  ASSERT_EQ(compared.code, 0) << compared.output;
  EXPECT_NE(compared.output.find("| trial_yard | 2 |"), std::string::npos) << compared.output;
  EXPECT_NE(compared.output.find("Outside the before seeds' range: none."), std::string::npos)
      << compared.output;
  // An existing folder is refused before any trial starts.
  const Result again = RunAutoscan("bench trials --world " + yard + " --seeds 1 --out " + out);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("pass --force"), std::string::npos) << again.output;
  const Result no_jobs = RunAutoscan("bench trials --world " + yard + " --jobs 0 --out " + out);
  EXPECT_EQ(no_jobs.code, 2) << no_jobs.output;
  const Result seed_zero =
      RunAutoscan("bench trials --world " + yard + " --first-seed 0 --out " + dir.Path("zero"));
  EXPECT_EQ(seed_zero.code, 2) << seed_zero.output;
  EXPECT_NE(seed_zero.output.find("--first-seed must be >= 1"), std::string::npos)
      << seed_zero.output;
}

// A trial whose planner throws at its first plan has no planner times: its row says so, with
// those cells empty, and the summary names the trial that ended abnormally.
TEST(Cli, BenchTrialsTabulatesATrialWhosePlannerFailed) {
  test::ScratchDir dir;
  const std::string out = dir.Path("suite");
  const Result r =
      RunAutoscan("bench trials --world " + test::SourcePath("tests/data/trial_yard.yaml") +
                  " --seeds 1 --budget-s 6 --param planner.fractal-radius=100 --out " + out);
  EXPECT_EQ(r.code, 3) << r.output;
  std::ifstream csv(out + "/table.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(csv, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u) << r.output;
  EXPECT_EQ(rows[1].rfind("trial_yard,1,planner error,", 0), 0u) << rows[1];
  // planner_median_ms and planner_p95_ms, then the wall time and the real-time factor.
  const std::size_t wall = rows[1].rfind(',', rows[1].rfind(',') - 1);
  EXPECT_EQ(rows[1].substr(wall - 2, 2), ",,") << rows[1];
  std::ifstream summary(out + "/summary.csv");
  std::string header, scene;
  std::getline(summary, header);
  std::getline(summary, scene);
  EXPECT_NE(scene.find("missed: trials ended abnormally"), std::string::npos) << scene;
}

}  // namespace
}  // namespace autoscan

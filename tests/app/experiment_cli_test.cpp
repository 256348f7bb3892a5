// `autoscan experiment run` as a user runs it: trial folders and index.csv, a second run that
// finds everything done, a resume that runs only the missing trial, a bad spec refused whole.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_support.h"
#include "test_support.h"

namespace autoscan {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// index.csv's lines without the wall_time_s column (the machine's figure).
std::vector<std::string> IndexWithoutWallTime(const fs::path& file) {
  std::vector<std::string> out;
  for (const std::string& line : Lines(file)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (cells.size() > 14) cells.erase(cells.begin() + 14);
    std::string joined;
    for (const std::string& c : cells) joined += c + ",";
    out.push_back(joined);
  }
  return out;
}

TEST(ExperimentCli, RunsEveryTrialOnceAndResumesOnlyWhatIsMissing) {
  test::ScratchDir dir;
  const fs::path spec = dir.path() / "sweep.yaml";
  std::ofstream(spec) << "kind: run\n"
                      << "worlds: [" << test::SourcePath("tests/data/trial_yard.yaml") << "]\n"
                      << "planners: [paper, random-walk]\n"
                      << "seeds: [1]\n"
                      << "budget: {time_s: 4}\n";
  const fs::path out = dir.path() / "out";
  const Result listed =
      RunAutoscan("experiment run " + spec.string() + " --out " + out.string() + " --dry-run");
  EXPECT_EQ(listed.code, 0) << listed.output;
  EXPECT_NE(listed.output.find("sweep: 2 trials, 0 done, 2 to run"), std::string::npos)
      << listed.output;
  EXPECT_FALSE(fs::exists(out));
  const Result r =
      RunAutoscan("experiment run " + spec.string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2/2 done, 0 failed"), std::string::npos) << r.output;
  const std::vector<std::string> index = Lines(out / "index.csv");
  ASSERT_EQ(index.size(), 3u);
  EXPECT_EQ(index[0].rfind("id,world,planner,tracker,sensor,seed,budget_kind,budget,", 0), 0u);
  for (std::size_t k = 1; k < index.size(); ++k) {
    const std::string id = index[k].substr(0, index[k].find(','));
    EXPECT_TRUE(fs::is_regular_file(out / "trials" / id / "metrics.json")) << id;
    EXPECT_TRUE(fs::is_regular_file(out / "trials" / id / "spec.json")) << id;
    EXPECT_NE(index[k].find(",budget,"), std::string::npos) << index[k];  // the trial's status
  }
  EXPECT_NE(index[1].find(",paper,"), std::string::npos);
  EXPECT_NE(index[2].find(",random-walk,"), std::string::npos);
  const std::vector<std::string> whole = IndexWithoutWallTime(out / "index.csv");

  // Again: nothing to run, the folders as they were.
  const std::string first = index[1].substr(0, index[1].find(','));
  const auto written = fs::last_write_time(out / "trials" / first / "metrics.json");
  const Result again = RunAutoscan("experiment run " + spec.string() + " --out " + out.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("2 done already, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(out / "trials" / first / "metrics.json"), written);

  // A trial lost (as after a crash): only it runs, and the index is as before.
  fs::remove_all(out / "trials" / first);
  const Result resumed = RunAutoscan("experiment run " + spec.string() + " --out " + out.string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("1 done already, 1 to run"), std::string::npos) << resumed.output;
  EXPECT_EQ(IndexWithoutWallTime(out / "index.csv"), whole);
  EXPECT_EQ(fs::last_write_time(out / "trials" / first / "metrics.json") > written, true);
}

// The report of a small sweep: its tables (a row per trial, one per group of seeds), a plot per
// curve in PNG and SVG, and a page that shows them all without the network.
TEST(ExperimentCli, ReportsTablesPlotsAndAPage) {
  test::ScratchDir dir;
  const fs::path spec = dir.path() / "two.yaml";
  std::ofstream(spec) << "kind: run\nworlds: [" << test::SourcePath("tests/data/trial_yard.yaml")
                      << "]\nplanners: [paper, random-walk]\nseeds: [1, 2]\n"
                      << "budget: {time_s: 6}\nparams: {metrics.progress-every: 2}\n"
                      << "video_fps: 2\n";
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(RunAutoscan("experiment run " + spec.string() + " --out " + out.string() +
                        " --jobs 2 --quiet")
                .code,
            0);
  const Result r = RunAutoscan("experiment report " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 trials, 4 with a folder; 5 plots"), std::string::npos) << r.output;
  const fs::path report = out / "report";
  EXPECT_EQ(Lines(report / "trials.csv").size(), 5u);
  const std::vector<std::string> summary = Lines(report / "summary.csv");
  ASSERT_EQ(summary.size(), 3u);  // paper and random-walk, two seeds each
  EXPECT_NE(summary[1].find(",paper,"), std::string::npos) << summary[1];
  EXPECT_NE(summary[1].find(",2,2,"), std::string::npos) << summary[1];  // seeds, ran
  const std::string page = ReadFile(report / "index.html");
  const std::string md = ReadFile(report / "report.md");
  for (const char* curve : {"coverage_time", "coverage_distance", "rmse_time", "hausdorff_time",
                            "curvature_distance"}) {
    const std::string stem = std::string("trial_yard-") + curve;
    EXPECT_EQ(ReadFile(report / "plots" / (stem + ".png")).substr(1, 3), "PNG") << stem;
    EXPECT_NE(ReadFile(report / "plots" / (stem + ".svg")).find("<svg"), std::string::npos);
    EXPECT_NE(page.find("plots/" + stem + ".png"), std::string::npos) << stem;
    EXPECT_NE(md.find("plots/" + stem + ".png"), std::string::npos) << stem;
  }
  EXPECT_EQ(page.find("http"), std::string::npos);  // opens from disk: nothing fetched
  // Each trial's video, kept in its folder and played on the page.
  const std::string id = summary.size() > 1 ? Lines(out / "index.csv")[1].substr(
                                                  0, Lines(out / "index.csv")[1].find(','))
                                            : "";
  EXPECT_TRUE(fs::is_regular_file(out / "trials" / id / "video.mp4")) << id;
  EXPECT_NE(page.find("<video"), std::string::npos);
  EXPECT_NE(page.find("../trials/" + id + "/video.mp4"), std::string::npos) << id;
  EXPECT_NE(page.find("Planner stages"), std::string::npos);
  EXPECT_NE(md.find("| world | method | distance mean (max) [ms] |"), std::string::npos);
  // The same trials give the same report, file for file (no dates, no random SVG ids).
  ASSERT_EQ(
      RunAutoscan("experiment report " + out.string() + " --out " + (out / "again").string()).code,
      0);
  int files = 0;
  for (const auto& f : fs::recursive_directory_iterator(report)) {
    if (!f.is_regular_file()) continue;
    ++files;
    EXPECT_EQ(ReadFile(f.path()), ReadFile(out / "again" / fs::relative(f.path(), report)))
        << f.path();
  }
  EXPECT_GE(files, 13);

  const Result foreign = RunAutoscan("experiment report " + (dir.path() / "none").string());
  EXPECT_EQ(foreign.code, 2) << foreign.output;
  EXPECT_NE(foreign.output.find("index.csv: not found"), std::string::npos) << foreign.output;
  EXPECT_FALSE(fs::exists(dir.path() / "none"));
}

// A tracking sweep: each run's folder (summary.json, tracking.csv), its cross-track figures in
// the index, and a report with the cross-track error along the path per setting.
TEST(ExperimentCli, TrackSweepsRunAndReportCrossTrackErrors) {
  test::ScratchDir dir;
  const fs::path spec = dir.path() / "track.yaml";
  std::ofstream(spec) << "kind: track\nworlds: [worlds/flat.yaml]\n"
                      << "paths: [worlds/paths/dogleg.csv]\n"
                      << "params: {tracker.lookahead-time: [0.6, 1.2]}\n";
  const fs::path out = dir.path() / "out";
  const Result r = RunAutoscan("experiment run " + spec.string() + " --out " + out.string() +
                               " --jobs 2 --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> index = Lines(out / "index.csv");
  ASSERT_EQ(index.size(), 3u);
  for (std::size_t k = 1; k < index.size(); ++k) {
    const std::string id = index[k].substr(0, index[k].find(','));
    EXPECT_TRUE(fs::is_regular_file(out / "trials" / id / "summary.json")) << id;
    EXPECT_TRUE(fs::is_regular_file(out / "trials" / id / "tracking.csv")) << id;
    EXPECT_NE(index[k].find(",arrived,"), std::string::npos) << index[k];
    EXPECT_NE(index[k].find(",dogleg,0."), std::string::npos) << index[k];  // RMS cross-track
  }
  const Result report = RunAutoscan("experiment report " + out.string());
  ASSERT_EQ(report.code, 0) << report.output;
  EXPECT_EQ(ReadFile(out / "report" / "plots" / "flat-dogleg-cross_track.png").substr(1, 3), "PNG");
  EXPECT_EQ(ReadFile(out / "report" / "plots" / "flat-dogleg-speed.png").substr(1, 3), "PNG");
  // The top view draws the course beside the driven paths.
  const std::string top = ReadFile(out / "report" / "plots" / "flat-dogleg-driven.svg");
  EXPECT_NE(top.find("the course"), std::string::npos);
  const std::vector<std::string> trials = Lines(out / "report" / "trials.csv");
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_NE(trials[0].find("cross_track_rms_m,cross_track_max_m"), std::string::npos);
  // Each run's top view drawn by the renderer where EGL opens, else a note saying why not.
  const Result probe =
      RunAutoscan("render " + test::SourcePath("worlds/flat.yaml") +
                  " --width 16 --height 16 --out " + (dir.path() / "probe.png").string());
  const bool egl = probe.code == 0;
  const std::string page = ReadFile(out / "report" / "index.html");
  for (std::size_t k = 1; k < index.size(); ++k) {
    const std::string id = index[k].substr(0, index[k].find(','));
    const fs::path view = out / "report" / "plots" / (id + "-top.png");
    if (egl) {
      EXPECT_EQ(ReadFile(view).substr(1, 3), "PNG") << view;
      EXPECT_NE(page.find("plots/" + id + "-top.png"), std::string::npos) << id;
    } else {
      EXPECT_FALSE(fs::exists(view)) << view;
    }
  }
  EXPECT_EQ(page.find("the renderer's top views were not drawn") == std::string::npos, egl);
}

TEST(ExperimentCli, RefusesABadSpecOrAForeignFolderBeforeRunningAnything) {
  test::ScratchDir dir;
  const fs::path spec = dir.path() / "bad.yaml";
  std::ofstream(spec) << "kind: run\nworlds: [" << test::SourcePath("tests/data/trial_yard.yaml")
                      << "]\nseeds: [1]\nparams: {planner.sigma: [12, -3]}\n";
  const fs::path out = dir.path() / "out";
  const Result r = RunAutoscan("experiment run " + spec.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("planner.sigma"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out));

  std::ofstream(spec) << "kind: run\nworlds: [" << test::SourcePath("tests/data/trial_yard.yaml")
                      << "]\n";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  const Result foreign = RunAutoscan("experiment run " + spec.string() + " --out " + out.string());
  EXPECT_EQ(foreign.code, 2) << foreign.output;
  EXPECT_NE(foreign.output.find("no experiment wrote"), std::string::npos) << foreign.output;
  EXPECT_FALSE(fs::exists(out / "index.csv"));
}

}  // namespace
}  // namespace autoscan

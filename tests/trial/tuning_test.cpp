// Tracker settings files and `autoscan tune`'s search, on short courses of flat ground.

#include "autoscan/trial/tuning.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "autoscan/core/errors.h"
#include "autoscan/trial/tracker_settings.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

using test::ErrorOf;

TEST(TrackerSettings, ReadBackExactlyWhatWasWritten) {
  test::ScratchDir dir;
  const TrackerSettings s{"stanley", {{"stanley.gain", 0.1 + 0.2}, {"stanley.speed", 2.0 / 3.0}}};
  const std::string file = dir.Write("best.yaml", TrackerSettingsYaml(s, "tuned\non flat"));
  const TrackerSettings back = ReadTrackerSettings(file);
  EXPECT_EQ(back.tracker, "stanley");
  EXPECT_EQ(back.params, s.params);  // every double bit for bit

  std::string tracker = "stanley";
  ParamOverrides given = {{"stanley.gain", 3.0}};
  ApplyTrackerSettings(file, true, tracker, given);
  ASSERT_EQ(given.size(), 3u);
  EXPECT_EQ(given.back(), std::make_pair(std::string("stanley.gain"), 3.0));  // the flag last
  tracker = "pure-pursuit";
  EXPECT_NE(ErrorOf<core::InputError>([&] {
              ApplyTrackerSettings(file, true, tracker, given);
            }).find("holds the params of tracker 'stanley'"),
            std::string::npos);
}

TEST(TrackerSettings, BadFilesNameTheFileLineAndField) {
  test::ScratchDir dir;
  const auto error = [&](const std::string& text) {
    return ErrorOf<core::InputError>([&] { ReadTrackerSettings(dir.Write("s.yaml", text)); });
  };
  const std::string file = dir.Path("s.yaml");
  EXPECT_EQ(error("tracker: stanly\n"),
            file +
                ":1: settings.tracker = 'stanly': unknown tracker (did you mean 'stanley'?) "
                "(one of pure-pursuit, stanley)");
  EXPECT_NE(error("tracker: stanley\nparams:\n  stanley.gian: 2\n")
                .find(file + ":3: params.stanley.gian: not a parameter of tracker 'stanley' "
                             "(did you mean 'stanley.gain'?)"),
            std::string::npos);
  EXPECT_EQ(error("tracker: stanley\nparams:\n  stanley.gain: -2\n"),
            file + ":3: params.stanley.gain = -2: must be > 0");
  EXPECT_NE(error("tracker: stanley\nparams:\n  stanley.gain: .nan\n").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(error("tracker: stanley\nparams: [1]\n").find("settings.params: must map"),
            std::string::npos);
}

TEST(TuneSpec, TheShippedSpecsLoad) {
  int specs = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(test::SourcePath("experiments/tuning"))) {
    if (entry.path().extension() != ".yaml") continue;
    ++specs;
    const TuneSpec spec = LoadTuneSpec(entry.path().string());
    EXPECT_FALSE(spec.training.empty()) << entry.path();
    EXPECT_FALSE(spec.bounds.empty()) << entry.path();
  }
  EXPECT_GE(specs, 3);
}

// Two short courses of flat ground and one parameter: seconds to search.
class TuneTest : public ::testing::Test {
 protected:
  std::string Spec(const std::string& extra, const std::string& tracker = "pure-pursuit") {
    dir_.Write("line.csv", "x,y\n0,0\n5,0\n");
    dir_.Write("corner.csv", "x,y\n0,0\n4,0\n6,3\n");
    return dir_.Write("tune.yaml", "tracker: " + tracker +
                                       "\n"
                                       "training:\n"
                                       "  - {world: " +
                                       test::SourcePath("worlds/flat.yaml") +
                                       ", path: corner.csv}\n"
                                       "held_out:\n"
                                       "  - {world: " +
                                       test::SourcePath("worlds/flat.yaml") +
                                       ", path: line.csv}\n" + extra);
  }
  std::string Error(const std::string& extra, const std::string& tracker = "pure-pursuit") {
    return ErrorOf<core::InputError>([&] { LoadTuneSpec(Spec(extra, tracker)); });
  }
  test::ScratchDir dir_;
};

TEST_F(TuneTest, FindsALowerCostTheSameWhateverTheJobs) {
  const TuneSpec spec = LoadTuneSpec(
      Spec("params:\n  tracker.lookahead-time: {min: 0.2, max: 2}\nevaluations: 10\n"));
  const TuneResult one = Tune(spec, 1);
  const TuneResult two = Tune(spec, 2);
  ASSERT_EQ(one.history.size(), 11u);  // the defaults, then 10
  ASSERT_EQ(two.history.size(), one.history.size());
  for (std::size_t i = 0; i < one.history.size(); ++i) {
    EXPECT_EQ(one.history[i].x, two.history[i].x) << i;
    EXPECT_EQ(one.history[i].objective, two.history[i].objective) << i;
  }
  // The search starts at the default (1.2 s, evaluation 0; the first point of Nelder-Mead's
  // simplex, not driven twice) and cuts the corner less with a shorter lookahead.
  EXPECT_EQ(one.history[0].x[0], 1.2);
  EXPECT_EQ(one.history[1].x[0], 1.2);
  EXPECT_EQ(one.history[1].objective, one.history[0].objective);
  const double before = spec.objective.Cost(one.default_training);
  const TuneEvaluation& best = one.history[one.best];
  std::printf("corner: objective %.4f at the default, %.4f at lookahead-time %.3f s\n", before,
              best.objective, best.x[0]);
  EXPECT_LT(best.objective, 0.9 * before);
  EXPECT_LT(best.x[0], 1.2);
  for (const TuneEvaluation& e : one.history) EXPECT_GE(e.objective, best.objective);
  // The best params reproduce its cost; the held-out course was scored with them.
  const TrackingSummary again =
      RunTracking(CourseTrackingSpec(spec, spec.training[0], one.best_params));
  EXPECT_EQ(spec.objective.Cost(again), best.objective);
  ASSERT_EQ(one.best_held_out.size(), 1u);
  EXPECT_EQ(one.best_held_out[0].status, "arrived");
}

TEST_F(TuneTest, AStopRequestKeepsTheBestSoFar) {
  const TuneSpec spec = LoadTuneSpec(
      Spec("params:\n  tracker.lookahead-time: {min: 0.2, max: 2}\nevaluations: 50\n"));
  std::stop_source stop;
  const TuneResult r = Tune(
      spec, 1,
      [&](const TuneEvaluation& e, const TuneEvaluation&) {
        if (e.index == 2) stop.request_stop();
      },
      stop.get_token());
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.history.size(), 3u);
  EXPECT_EQ(r.stop_reason, "interrupted");
}

TEST_F(TuneTest, BadSpecsAreOneLineNamingTheField) {
  const std::string bounds = "params:\n  tracker.lookahead-time: {min: 0.2, max: 2}\n";
  EXPECT_NE(Error("params:\n  tracker.lookahead-time: {min: -1, max: 2}\n")
                .find("params.tracker.lookahead-time.min"),
            std::string::npos);
  EXPECT_NE(Error("params:\n  tracker.lookahead-time: {min: 2, max: 1}\n")
                .find("params.tracker.lookahead-time.max: must be above min"),
            std::string::npos);
  EXPECT_NE(Error("params:\n  tracker.lookahed-time: {min: 0.2, max: 2}\n")
                .find("did you mean 'tracker.lookahead-time'?"),
            std::string::npos);
  EXPECT_NE(Error(bounds + "fixed: {tracker.lookahead-time: 1}\n").find("is searched"),
            std::string::npos);
  EXPECT_NE(Error(bounds + "algorithm: nelder\n").find("algorithm = 'nelder': unknown"),
            std::string::npos);
  EXPECT_NE(Error(bounds + "objective: {rms: 0, max: 0}\n").find("every weight is 0"),
            std::string::npos);
  EXPECT_NE(Error(bounds, "stanly").find("did you mean 'stanley'?"), std::string::npos);
  dir_.Write("one.csv", "x,y\n0,0\n");
  dir_.Write("nan.csv", "x,y\n0,0\nnan,1\n");
  const std::string flat = test::SourcePath("worlds/flat.yaml");
  for (const char* course : {"one.csv", "nan.csv"}) {
    const std::string e = ErrorOf<core::InputError>([&] {
      LoadTuneSpec(dir_.Write(
          "bad.yaml", bounds + "training:\n  - {world: " + flat + ", path: " + course + "}\n"));
    });
    EXPECT_NE(e.find("training[0]"), std::string::npos) << e;
    EXPECT_NE(e.find(course), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace autoscan::trial

#include "cli_args.h"

#include <cstdio>
#include <numbers>
#include <sstream>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/params.h"
#include "autoscan/trial/path_tracker.h"

namespace autoscan::app {

core::Pose2 ParsePose(const std::string& text) {
  std::stringstream in(text);
  std::string field;
  std::vector<double> v;
  while (std::getline(in, field, ',')) {
    v.push_back(core::ParseFiniteNumber(field, "--pose '" + text + "'"));
  }
  if (v.size() != 3) {
    throw core::InputError("--pose '" + text + "': give x,y,yaw_deg (metres, degrees)");
  }
  return {v[0], v[1], v[2] * std::numbers::pi / 180.0};
}

trial::ParamOverrides ParseParams(const std::vector<std::string>& assignments) {
  const std::vector<core::ParamDoc> docs = trial::AllParamDocs();
  trial::ParamOverrides overrides;
  for (const std::string& a : assignments) {
    overrides.push_back(core::ParseAssignment(a, "--param", docs));
  }
  return overrides;
}

void AddParamOption(CLI::App& cmd, std::vector<std::string>& assignments) {
  Repeated(cmd, "--param", assignments,
           "key=value, repeatable (the keys: below, or `autoscan params`)");
}

void AddLocalizationOption(CLI::App& cmd, std::string& name) {
  WithDefault(cmd, "--localization", name,
              "Where the planner, the tracker and the map believe the robot is: truth, odometry "
              "(wheels and a gyro, drifting) or lidar (LiDAR odometry, PCL); metrics stay "
              "against the truth");
}

trial::LocalizationMode LocalizationModeOf(const std::string& name) {
  const std::vector<std::string> names = trial::LocalizationParamTable().Docs().front().choices;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == name) return static_cast<trial::LocalizationMode>(k);
  }
  throw core::InputError("--localization '" + name + "': use " + core::JoinNames(names));
}

void BudgetFlags::Add(CLI::App& cmd, const trial::Budget& fallback) {
  fallback_ = fallback;
  const auto help = [&](const char* what, trial::BudgetKind kind) {
    if (kind != fallback.kind) return std::string(what);
    char text[160];
    std::snprintf(text, sizeof text, "%s (the default: %g %s)", what, fallback.value,
                  trial::BudgetUnit(kind));
    return std::string(text);
  };
  Optional(cmd, "--budget-m", metres, help("Distance budget [m]", trial::BudgetKind::kDistance));
  Optional(cmd, "--budget-s", seconds, help("Time budget [s]", trial::BudgetKind::kTime));
  Optional(cmd, "--budget-wh", watt_hours,
           help("Energy budget [Wh]: wheel motors' mechanical energy plus energy.idle-power",
                trial::BudgetKind::kEnergy));
  Exclusive(cmd, {"--budget-m", "--budget-s", "--budget-wh"});
}

trial::Budget BudgetFlags::Resolve() const {
  if (metres) return {trial::BudgetKind::kDistance, *metres};
  if (seconds) return {trial::BudgetKind::kTime, *seconds};
  if (watt_hours) return {trial::BudgetKind::kEnergy, *watt_hours};
  return fallback_;
}

void AddRecorderFlags(CLI::App& cmd, trial::RecorderOptions& r, bool& no_overlay) {
  Optional(cmd, "--video", r.video, "Also record an H.264 MP4 (EGL, off-screen)");
  WithDefault(cmd, "--camera", r.camera, "Video camera: chase, top, orbit or fixed");
  WithDefault(cmd, "--fps", r.fps, "Video frames per simulated second");
  WithDefault(cmd, "--video-crf", r.encoding.crf,
              "H.264 constant rate factor: 0 lossless, 51 smallest (+6 about halves the size)");
  WithDefault(cmd, "--video-keyframes", r.encoding.keyframe_seconds,
              "Seconds of video between keyframes (where a player can seek to)");
  WithDefault(cmd, "--width", r.width, "Video and snapshot width [px]");
  WithDefault(cmd, "--height", r.height, "Video and snapshot height [px]");
  WithDefault(cmd, "--snapshot-every", r.snapshot_every,
              "A PNG into snapshots/ every so many simulated seconds (0: none)");
  Bounded(cmd, "--display-points", r.display_points,
          "Most scanned points drawn per frame (a voxel-thinned display cloud)", std::size_t{1},
          std::size_t{100000000});
  Flag(cmd, "--no-overlay", no_overlay, "Leave the text panel out of frames");
}

std::string TrialHelpFooter(const std::string& planner, const std::string& tracker) {
  std::string out = "Planners (--planner):\n";
  for (const trial::PlannerEntry* p : trial::Planners()) {
    out += "  " + p->name + ": " + p->description + " (keys " + p->prefix + "*)\n";
  }
  out += "Trackers (--tracker):\n";
  for (const trial::TrackerEntry* t : trial::Trackers()) {
    out += "  " + t->name + ": " + t->description + " (keys " + t->prefix + "*)\n";
  }
  out += "Params of --planner " + planner + " --tracker " + tracker +
         " (--param key=value; key, default, meaning, valid values; docs/parameters.md):\n";
  out += core::HelpLines(trial::ParamDocsFor(planner, tracker));
  return out;
}

}  // namespace autoscan::app

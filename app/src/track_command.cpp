// `autoscan track`: a tracker drives a given path; its error series for controller tuning.

#include <cstdio>
#include <memory>

#include "autoscan/core/params.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/tracker_settings.h"
#include "autoscan/trial/tracking.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct TrackOptions {
  trial::TrackingSpec spec;
  std::vector<std::string> params;
  std::vector<std::pair<std::string, double>> flag_values;  // --tracker.KEY flags, by key
  std::string tracker_params;                               // a settings file (tracker_settings.h)
  std::string out;
  bool force = false;
  bool quiet = false;
  std::string localization = "truth";
  bool no_overlay = false;
};

int Run(TrackOptions& o, const CLI::App& cmd, Interrupts& interrupts) {
  for (const auto& [key, value] : o.flag_values) {
    if (Given(cmd, "--" + key)) o.spec.params.emplace_back(key, value);
  }
  for (const auto& p : ParseParams(o.params)) o.spec.params.push_back(p);
  if (!o.tracker_params.empty()) {
    trial::ApplyTrackerSettings(o.tracker_params, Given(cmd, "--tracker"), o.spec.tracker,
                                o.spec.params);
  }
  o.spec.localization.mode = LocalizationModeOf(o.localization);
  o.spec.recorder.overlay = !o.no_overlay;
  for (const Eigen::Vector3d& p : trial::ReadPathCsv(o.spec.path_file)) {
    o.spec.path.push_back(p.head<2>());
  }
  const trial::TrackingSummary s =
      trial::RunTrackingToFolder(o.spec, o.out, o.force, interrupts.Token());
  if (!o.quiet) {
    std::fprintf(
        stderr, "autoscan track: %s after %.1f s: cross-track RMS %.3f m, max %.3f m -> %s\n",
        s.status.c_str(), s.time_s, s.cross_track_rms_m, s.cross_track_max_m, o.out.c_str());
  }
  return s.status == "arrived" ? kExitDone : kExitEndedEarly;
}

}  // namespace

void AddTrackCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<TrackOptions>();
  trial::TrackingSpec& s = o->spec;
  CLI::App* cmd =
      Subcommand(app, "track", "Drive a given path with a path tracker and write its error series");
  Required(*cmd, "world", s.world, "World YAML file");
  Required(*cmd, "--path", s.path_file, "Path CSV (x,y[,z]); the robot starts on its first point");
  Required(*cmd, "--out", o->out, "Output folder: tracking.csv, trajectory.tum, summary.json");
  Flag(*cmd, "--force,--overwrite", o->force,
       "Replace a non-empty output folder (--overwrite: the old name)");
  Flag(*cmd, "--quiet", o->quiet, "No summary line on stderr");
  WithDefault(*cmd, "--timeout", s.timeout, "Simulated seconds before giving up");
  WithDefault(*cmd, "--tracker", s.tracker, "Path tracker (autoscan run --help lists them)");
  WithDefault(*cmd, "--tracker.rate", s.rate, "Tracker rate [Hz]");
  WithDefault(*cmd, "--physics-hz", s.physics_hz,
              "Physics rate [Hz] in [30, 10000] instead of the world's physics.step_hz (0: the "
              "world's)");
  Optional(*cmd, "--tracker-params", o->tracker_params,
           "A tracker and its params from a YAML file (what `autoscan tune` writes); the "
           "--KEY flags and --param win over it");
  // One flag per parameter of every registered tracker, named by its key (a key of another
  // tracker than --tracker's is refused by name); --param takes any key.
  std::vector<core::ParamDoc> docs;
  for (const trial::TrackerEntry* t : trial::Trackers()) {
    for (core::ParamDoc& d : t->docs()) docs.push_back(std::move(d));
  }
  o->flag_values.reserve(docs.size());
  for (const core::ParamDoc& d : docs) {
    o->flag_values.emplace_back(d.key, d.default_value);
    WithDefault(*cmd, "--" + d.key, o->flag_values.back().second,
                d.meaning + (d.unit.empty() ? "" : " [" + d.unit + "]"));
  }
  AddParamOption(*cmd, o->params);
  AddLocalizationOption(*cmd, o->localization);
  AddRecorderFlags(*cmd, s.recorder, o->no_overlay);
  commands.push_back({cmd, [o, cmd](Interrupts& i) { return Run(*o, *cmd, i); }});
}

}  // namespace autoscan::app

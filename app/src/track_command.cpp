// `autoscan track`: a tracker drives a given path; its error series for controller tuning.

#include <cstdio>
#include <memory>

#include "autoscan/core/params.h"
#include "autoscan/trial/path_tracker.h"
#include "autoscan/trial/plan_files.h"
#include "autoscan/trial/tracking.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct TrackOptions {
  trial::TrackingSpec spec;
  std::vector<std::string> params;
  std::vector<std::pair<std::string, double>> flag_values;  // --tracker.KEY flags, by key
  std::string out;
  bool force = false;
  bool quiet = false;
};

int Run(TrackOptions& o, const CLI::App& cmd, Interrupts& interrupts) {
  for (const auto& [key, value] : o.flag_values) {
    if (cmd.count("--" + key) > 0) o.spec.params.emplace_back(key, value);
  }
  for (const auto& p : ParseParams(o.params)) o.spec.params.push_back(p);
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
  CLI::App* cmd = app.add_subcommand(
      "track", "Drive a given path with a path tracker and write its error series");
  cmd->add_option("world", s.world, "World YAML file")->required();
  cmd->add_option("--path", s.path_file, "Path CSV (x,y[,z]); the robot starts on its first point")
      ->required();
  cmd->add_option("--out", o->out, "Output folder: tracking.csv, trajectory.tum, summary.json")
      ->required();
  cmd->add_flag("--force,--overwrite", o->force,
                "Replace a non-empty output folder (--overwrite: the old name)");
  cmd->add_flag("--quiet", o->quiet, "No summary line on stderr");
  cmd->add_option("--timeout", s.timeout, "Simulated seconds before giving up")
      ->capture_default_str();
  cmd->add_option("--tracker", s.tracker, "Path tracker (autoscan run --help lists them)")
      ->capture_default_str();
  cmd->add_option("--tracker.rate", s.rate, "Tracker rate [Hz]")->capture_default_str();
  // One flag per parameter of the default tracker, named by its key; --param takes any key.
  const std::vector<core::ParamDoc> docs = trial::FindTracker(s.tracker).docs();
  o->flag_values.reserve(docs.size());
  for (const core::ParamDoc& d : docs) {
    o->flag_values.emplace_back(d.key, d.default_value);
    cmd->add_option("--" + d.key, o->flag_values.back().second,
                    d.meaning + (d.unit.empty() ? "" : " [" + d.unit + "]"))
        ->capture_default_str();
  }
  AddParamOption(*cmd, o->params);
  commands.push_back({cmd, [o, cmd](Interrupts& i) { return Run(*o, *cmd, i); }});
}

}  // namespace autoscan::app

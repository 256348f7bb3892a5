// `autoscan drive`: a scripted course into a drive folder.

#include <cstdio>
#include <memory>

#include "autoscan/trial/drive.h"
#include "cli_args.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct DriveOptions {
  trial::DriveSpec spec;
  bool no_overlay = false;
  std::string out;
  bool force = false;
  bool quiet = false;
  std::string localization = "truth";
};

int Run(DriveOptions& o, Interrupts& interrupts) {
  o.spec.recorder.overlay = !o.no_overlay;
  o.spec.localization.mode = LocalizationModeOf(o.localization);
  trial::DriveHooks hooks;
  if (!o.quiet) {
    hooks.progress = [](double t, double total) {
      std::fprintf(stderr, "autoscan drive: %.0f / %.0f s simulated\n", t, total);
    };
    hooks.warning = [](const std::string& w) {
      std::fprintf(stderr, "autoscan drive: warning: %s\n", w.c_str());
    };
  }
  hooks.stop = interrupts.Token();
  const trial::DriveSummary s = trial::RunDriveToFolder(o.spec, o.out, o.force, hooks);
  if (!o.quiet) {
    std::fprintf(stderr,
                 "autoscan drive: %s after %.1f s simulated (%.0fx real time): %.2f m, %.1f J -> "
                 "%s\n",
                 s.status.c_str(), s.sim_time_s, s.real_time_factor, s.distance_m, s.energy_j,
                 o.out.c_str());
  }
  return s.status == "completed" ? kExitDone : kExitEndedEarly;
}

}  // namespace

void AddDriveCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<DriveOptions>();
  trial::DriveSpec& s = o->spec;
  CLI::App* cmd = Subcommand(
      app, "drive", "Drive a scripted course and write trajectory.tum, timeline.csv, metrics.json");
  Required(*cmd, "world", s.world, "World YAML file (worlds/README.md)");
  Required(*cmd, "--cmd", s.course, "Course as \"v,w,seconds;...\" in m/s, rad/s, s");
  Required(*cmd, "--out", o->out, "Output folder (created; must not exist unless --force)");
  WithDefault(*cmd, "--log-hz", s.log_hz, "Timeline rows per simulated second");
  Flag(*cmd, "--force,--overwrite", o->force,
       "Replace a non-empty output folder (--overwrite: the old name)");
  Flag(*cmd, "--quiet", o->quiet, "No progress lines on stderr");
  Optional(*cmd, "--scans", s.scans, "Also save each LiDAR revolution as a PCD in this folder");
  Optional(*cmd, "--sensor", s.sensor,
           "Sensor preset or spec file for --scans; default: the world's");
  WithDefault(*cmd, "--threads", s.threads, "Ray-casting threads for --scans (0: every core)");
  AddLocalizationOption(*cmd, o->localization);
  AddRecorderFlags(*cmd, s.recorder, o->no_overlay);
  commands.push_back({cmd, [o](Interrupts& i) { return Run(*o, i); }});
}

}  // namespace autoscan::app

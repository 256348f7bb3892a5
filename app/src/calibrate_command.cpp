// `autoscan calibrate`: the effective track width of the skid-steer drive, by turning in place.

#include <cstdio>
#include <memory>

#include "autoscan/core/errors.h"
#include "autoscan/sim/simulation.h"
#include "command.h"

namespace autoscan::app {
namespace {

struct CalibrateOptions {
  std::string world;
  double wheel_speed = 1.0;  // wheel surface speed during the turn [m/s]
  double seconds = 6.0;      // measured turning time [s]
};

int Run(const CalibrateOptions& o) {
  if (!(o.wheel_speed > 0) || !(o.seconds > 0))
    throw core::InputError("--wheel-speed and --seconds must be > 0");
  const sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  const double track = sim::MeasureEffectiveTrack(spec, o.wheel_speed, o.seconds);
  std::printf(
      "effective track width: %.4f m (turn in place, wheels at +-%.2f m/s, yaw rate %.3f rad/s)\n",
      track, o.wheel_speed, 2.0 * o.wheel_speed / track);
  std::printf("set robot.drive.effective_track: %.4f in the world file to use it\n", track);
  return kExitDone;
}

}  // namespace

void AddCalibrateCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd =
      Subcommand(app, "calibrate",
                 "Measure the effective track width of the skid-steer drive (turn in place)");
  Required(*cmd, "world", o->world, "World YAML file (flat ground: worlds/flat.yaml)");
  WithDefault(*cmd, "--wheel-speed", o->wheel_speed, "Wheel surface speed [m/s]");
  WithDefault(*cmd, "--seconds", o->seconds, "Measured turning time [s]");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app

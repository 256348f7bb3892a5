#include "autoscan/sim/simulation.h"

#include <cmath>

namespace autoscan::sim {
namespace {

/// At rest: below 1 cm/s and 0.01 rad/s.
constexpr double kRestSpeed = 0.01;
constexpr double kRestYawRate = 0.01;

}  // namespace

RobotModel LoadRobotFor(const WorldSpec& spec) {
  UrdfOptions options;
  options.package_path = spec.robot.package_path;
  return LoadUrdf(spec.robot.urdf, options);
}

Simulation::Simulation(const WorldSpec& spec) : Simulation(spec, LoadRobotFor(spec)) {}

Simulation::Simulation(const WorldSpec& spec, const RobotModel& robot)
    : world_(std::make_unique<World>(spec)),
      vehicle_(Vehicle::Spawn(*world_, robot, spec.robot.drive, spec.robot.spawn)) {}

void Simulation::Step() {
  const double dt = world_->step();
  vehicle_->Apply(dt);
  world_->Step();
  vehicle_->Measure(dt);
}

double Simulation::Settle(double max_seconds) {
  vehicle_->SetCommand({0.0, 0.0});
  const double start = time();
  // Rest must hold for a tenth of a second, not just pass through zero at a bounce.
  double rest_since = -1.0;
  while (time() - start < max_seconds) {
    Step();
    const VehicleState& s = vehicle_->state();
    const bool at_rest = s.v_W.norm() < kRestSpeed && s.w_W.norm() < kRestYawRate;
    if (!at_rest) {
      rest_since = -1.0;
    } else if (rest_since < 0.0) {
      rest_since = time();
    } else if (time() - rest_since >= 0.1) {
      break;
    }
  }
  return time() - start;
}

double MeasureEffectiveTrack(const WorldSpec& spec, double wheel_speed, double seconds) {
  // Command a unit effective track so that the wheel surface speeds are exactly +-v.
  WorldSpec probe = spec;
  probe.robot.drive.effective_track = 1.0;
  probe.robot.drive.max_yaw_rate = std::max(probe.robot.drive.max_yaw_rate, 2.0 * wheel_speed);
  Simulation sim(probe);
  sim.Settle();
  sim.vehicle().SetCommand({0.0, 2.0 * wheel_speed});
  const double spin_up = 1.0;
  while (sim.time() < spin_up) sim.Step();
  double yaw = 0.0;
  const double start = sim.time();
  double last = RpyFromRotation(sim.vehicle().state().X_WR.linear()).z();
  while (sim.time() - start < seconds) {
    sim.Step();
    const double now = RpyFromRotation(sim.vehicle().state().X_WR.linear()).z();
    yaw += WrapAngle(now - last);
    last = now;
  }
  const double rate = yaw / (sim.time() - start);
  return 2.0 * wheel_speed / rate;
}

}  // namespace autoscan::sim

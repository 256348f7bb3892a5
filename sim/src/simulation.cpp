#include "autoscan/sim/simulation.h"

#include <cmath>

namespace autoscan::sim {
namespace {

/// At rest: over a 0.1 s window the base moved less than 1 mm (a mean speed under 1 cm/s) and
/// turned less than 0.001 rad. Instantaneous velocities jitter by a few mm/s on triangle-mesh
/// contacts while the pose stays put to a tenth of a millimetre, so rest is judged on motion.
constexpr double kRestWindow = 0.1;     // [s]
constexpr double kRestTravel = 1e-3;    // [m]
constexpr double kRestRotation = 1e-3;  // [rad]

}  // namespace

RobotModel LoadRobotFor(const WorldSpec& spec) {
  UrdfOptions options;
  options.package_path = spec.robot.package_path;
  return LoadUrdf(spec.robot.urdf, options);
}

Simulation::Simulation(const WorldSpec& spec, SpawnCheck check)
    : Simulation(spec, LoadRobotFor(spec), check) {}

Simulation::Simulation(const WorldSpec& spec, const RobotModel& robot, SpawnCheck check)
    : world_(std::make_unique<World>(spec)),
      vehicle_(Vehicle::Spawn(*world_, robot, spec.robot.drive, spec.robot.spawn, check)) {}

void Simulation::Step() {
  const double dt = world_->step();
  vehicle_->Apply(dt);
  world_->Step();
  vehicle_->Measure(dt);
}

double Simulation::Settle(double max_seconds) {
  vehicle_->SetCommand({0.0, 0.0});
  const double start = time();
  Eigen::Isometry3d window_pose = vehicle_->state().X_WR;
  double window_start = start;
  while (time() - start < max_seconds) {
    Step();
    if (time() - window_start < kRestWindow - 0.5 * world_->step()) continue;
    const Eigen::Isometry3d& X = vehicle_->state().X_WR;
    const double travel = (X.translation() - window_pose.translation()).norm();
    const double rotation =
        Eigen::AngleAxisd(window_pose.linear().transpose() * X.linear()).angle();
    if (travel < kRestTravel && rotation < kRestRotation) break;
    window_pose = X;
    window_start = time();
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
  double last = core::RpyFromRotation(sim.vehicle().state().X_WR.linear()).z();
  while (sim.time() - start < seconds) {
    sim.Step();
    const double now = core::RpyFromRotation(sim.vehicle().state().X_WR.linear()).z();
    yaw += core::WrapAngle(now - last);
    last = now;
  }
  const double rate = yaw / (sim.time() - start);
  return 2.0 * wheel_speed / rate;
}

}  // namespace autoscan::sim

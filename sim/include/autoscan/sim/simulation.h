#pragma once
/// A world with one robot in it, stepped on one fixed clock.

#include <memory>

#include "autoscan/sim/robot_model.h"
#include "autoscan/sim/vehicle.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"

namespace autoscan::sim {

/// Owns the World and the Vehicle. Deterministic: the same spec and commands give the same
/// states, bit for bit.
class Simulation {
 public:
  /// Builds the world and spawns the robot the spec names. Throws InputError / SpawnError.
  explicit Simulation(const WorldSpec& spec, SpawnCheck check = SpawnCheck::kClearOfTheWorld);
  /// As above with an already loaded robot model.
  Simulation(const WorldSpec& spec, const RobotModel& robot,
             SpawnCheck check = SpawnCheck::kClearOfTheWorld);

  /// One physics step with the current command.
  void Step();
  /// Steps with a zero command until the robot is at rest (or `max_seconds` passed). Returns
  /// the time it took [s].
  double Settle(double max_seconds = 2.0);

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  Vehicle& vehicle() { return *vehicle_; }
  const Vehicle& vehicle() const { return *vehicle_; }
  double time() const { return world_->time(); }

 private:
  std::unique_ptr<World> world_;
  std::unique_ptr<Vehicle> vehicle_;
};

/// Loads the robot a world file names (URDF with its package path).
RobotModel LoadRobotFor(const WorldSpec& spec);

/// Measures the effective track width [m] on the given world: turns in place with the wheels
/// at +-`wheel_speed` [m/s] for `seconds` after spin-up and returns 2 v / yaw rate.
double MeasureEffectiveTrack(const WorldSpec& spec, double wheel_speed = 1.0, double seconds = 6.0);

}  // namespace autoscan::sim

#pragma once
/// Parameters of the skid-steer drive.

#include "autoscan/core/params.h"

namespace autoscan::sim {

/// How body twists become wheel motor commands: a world file's `robot.drive` (worlds/README.md).
/// Defaults are Clearpath's Husky figures (husky_control's limits) and what was measured in this
/// simulator. Key, unit, range, meaning and source of each: VehicleParamTable().
struct VehicleParams {
  double effective_track = 0.91;
  double max_wheel_torque = 20.0;
  double max_speed = 1.0;
  double max_yaw_rate = 2.0;
  double max_linear_accel = 3.0;
  double max_angular_accel = 6.0;
  double wheel_friction = 1.0;
  double tyre_stiffness = 25000.0;  // [N/m] 0: Bullet's rigid contact
  double tyre_damping = 700.0;      // [N s/m]
  double stiction_speed = 0.05;     // [m/s] 0: Bullet's rigid friction (with anchors)
  double command_latency = 0.0;     // [s] from a command to the motors
  double payload_mass = 0.0;        // [kg] a load fixed to the chassis, 0: none
  double payload_x = 0.0;           // its centre of mass in the root link frame [m]
  double payload_y = 0.0;
  double payload_z = 0.3;
  // What the robot can drive over, for planners (trial::PlannerSetup::limits).
  double max_step = 0.08;
  double max_slope_deg = 30.0;

  /// Throws InputError naming the field ("robot.drive.KEY"), its value and the rule.
  void Validate() const;
};
const core::ParamTable<VehicleParams>& VehicleParamTable();

}  // namespace autoscan::sim

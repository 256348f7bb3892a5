#pragma once
/// Parameters of the skid-steer drive.

namespace autoscan::sim {

/// How body twists become wheel motor commands. Defaults are Clearpath's Husky figures
/// (husky_control's limits) and what was measured in this simulator.
struct VehicleParams {
  /// Effective track width B_eff [m] used to map yaw rate to wheel speeds, > 0. Skid steer
  /// slips when it turns, so B_eff is larger than the wheels' track (0.5708 m): measured on
  /// `flat` at friction 1.0 by `autoscan calibrate worlds/flat.yaml` (turn in place,
  /// B_eff = 2 v_wheel / yaw rate).
  double effective_track = 0.98;
  /// Largest torque a wheel motor applies [N m], > 0. 46 kg on a 30 degree slope needs
  /// 46 * 9.81 * sin(30) * 0.1651 / 4 = 9.3 N m per wheel; 20 leaves margin.
  double max_wheel_torque = 20.0;
  /// Top forward speed [m/s], > 0 (Husky: 1.0).
  double max_speed = 1.0;
  /// Largest yaw rate [rad/s], > 0 (husky_control: 2.0).
  double max_yaw_rate = 2.0;
  /// Linear acceleration limit [m/s^2], > 0 (husky_control: 3.0).
  double max_linear_accel = 3.0;
  /// Angular acceleration limit [rad/s^2], > 0 (husky_control: 6.0).
  double max_angular_accel = 6.0;
  /// Wheel-ground friction coefficient (Bullet multiplies it with the ground's), >= 0.
  double wheel_friction = 1.0;

  /// Throws InputError naming the field, its value and the rule.
  void Validate() const;
};

}  // namespace autoscan::sim

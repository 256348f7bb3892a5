#pragma once
/// A skid-steer robot built from a URDF: a chassis body and one body per wheel joint, joined
/// by hinge motors with a torque limit.

#include <Eigen/Geometry>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autoscan/core/pose.h"
#include "autoscan/sim/robot_model.h"
#include "autoscan/sim/vehicle_params.h"

namespace autoscan::sim {

class World;

/// Body twist command: forward speed and yaw rate in the robot frame.
struct Twist {
  double v = 0.0;  // [m/s]
  double w = 0.0;  // [rad/s]
};

/// Left and right wheel angular speeds of a skid-steer drive [rad/s].
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// Twist -> wheel speeds: v_left = v - w B / 2, v_right = v + w B / 2, divided by the radius.
WheelSpeeds WheelSpeedsFromTwist(const Twist& twist, double effective_track, double wheel_radius);
/// Inverse of WheelSpeedsFromTwist (used for wheel odometry).
Twist TwistFromWheelSpeeds(const WheelSpeeds& wheels, double effective_track, double wheel_radius);

/// One wheel as the vehicle sees it.
struct WheelInfo {
  std::string joint;     // URDF joint name
  std::string link;      // URDF child link
  bool left = false;     // on the robot's left (+y) side
  double radius = 0.0;   // [m]
  double width = 0.0;    // [m]
  double mass = 0.0;     // [kg]
  Eigen::Vector3d p_RC;  // wheel centre in the root link frame [m]
};

/// Everything measured about the vehicle after a step.
struct VehicleState {
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // root link pose in world
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();           // root velocity in world [m/s]
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();           // angular velocity in world [rad/s]
  double forward_speed = 0.0;                              // along the robot's x [m/s]
  double yaw_rate = 0.0;                                   // about world z [rad/s]
  Twist command;                                           // after limits and ramps
  std::vector<double> wheel_speed;   // relative to chassis about the spin axis, forward > 0 [rad/s]
  std::vector<double> wheel_torque;  // motor torque, forward > 0 [N m]
  std::vector<double> wheel_angle;   // wheel_speed integrated since spawn, forward > 0 [rad]
  double slip = 0.0;                 // mean |r w - v_contact| over the wheels [m/s]
  double energy = 0.0;               // sum of |torque x wheel speed| dt since spawn [J]
  double distance = 0.0;             // path length of the root link since spawn [m]
  core::Pose2 odometry;              // wheel odometry since spawn, starting at the spawn pose
  double max_penetration = 0.0;      // deepest robot-world contact in the last step [m], >= 0
  bool upright = true;               // chassis z axis points up
  /// World bodies (indices into World::bodies()) of a class other than ground that the robot
  /// touches in the last step (a contact at or below zero distance): collisions, for metrics.
  std::vector<int> touching;
};

/// What Vehicle::Spawn checks of the pose besides its being over the terrain.
enum class SpawnCheck {
  kClearOfTheWorld,  // no body of the robot inside the terrain or an object (a SpawnError)
  kNone,             // placed where asked, overlapping or not: for drawing a pose, not stepping
};

/// The robot in a World. Create with Spawn; step through Simulation (or Apply + World::Step +
/// Measure). Not copyable.
class Vehicle {
 public:
  /// Builds the robot and places it at `pose` (x, y, yaw) settled on the terrain with every
  /// wheel clear of it. Throws InputError for a URDF without wheels or a chassis without
  /// collision geometry, SpawnError when the pose is off the terrain or (with `check`
  /// kClearOfTheWorld) inside the terrain or an object.
  static std::unique_ptr<Vehicle> Spawn(World& world, const RobotModel& model,
                                        const VehicleParams& params, const core::Pose2& pose,
                                        SpawnCheck check = SpawnCheck::kClearOfTheWorld);
  ~Vehicle();
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;

  /// Sets the twist the motors aim for (clamped to the limits, ramped by the accelerations),
  /// from robot.drive.command_latency seconds of physics steps on.
  void SetCommand(const Twist& command);
  /// Drives the wheel motors before a physics step of `dt` seconds.
  void Apply(double dt);
  /// Reads the bodies after a physics step of `dt` seconds.
  void Measure(double dt);

  const VehicleState& state() const { return state_; }
  const std::vector<WheelInfo>& wheels() const { return wheels_; }
  const VehicleParams& params() const { return params_; }
  const RobotModel& model() const { return model_; }
  /// Mean wheel radius [m].
  double wheel_radius() const { return wheel_radius_; }
  /// Total mass of the simulated bodies [kg].
  double mass() const;

 private:
  struct Bodies;  // the Bullet bodies, motors and contact state
  Vehicle(World& world, const RobotModel& model, const VehicleParams& params);
  std::unique_ptr<Bodies> bodies_;
  RobotModel model_;
  VehicleParams params_;
  std::vector<WheelInfo> wheels_;
  double wheel_radius_ = 0.0;
  Twist target_;
  VehicleState state_;
  double clock_ = 0.0;                         // the physics time the motors have seen [s]
  std::deque<std::pair<double, Twist>> sent_;  // commands not due yet: (when due, command)
};

}  // namespace autoscan::sim

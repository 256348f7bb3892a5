#pragma once
// How a Vehicle is built from a RobotModel: which links ride on the wheels, the chassis mass
// properties, each wheel's geometry, and where the robot stands on the terrain.

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <vector>

#include "autoscan/core/pose.h"
#include "autoscan/sim/robot_model.h"
#include "autoscan/sim/vehicle.h"

namespace autoscan::sim {
class World;
}

namespace autoscan::sim::detail {

/// The child links of the wheel joints and everything below them.
std::set<std::string> WheelSubtreeLinks(const RobotModel& model,
                                        const std::vector<const Joint*>& wheel_joints);

/// Mass properties of the rigid chassis (every link not in `wheel_links`).
struct ChassisMass {
  double mass = 0.0;                                       // [kg], > 0
  Eigen::Isometry3d X_RP = Eigen::Isometry3d::Identity();  // principal frame at the COM, in root
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();     // principal moments [kg m^2]
};
/// Sums the URDF inertials and `extra` masses (a payload, each about its own COM in the root frame)
/// by the parallel-axis theorem and diagonalises. Throws InputError when the chassis links have
/// no mass.
ChassisMass ComputeChassisMass(const RobotModel& model, const std::set<std::string>& wheel_links,
                               const std::vector<Inertial>& extra = {});

/// The wheel on `joint`: its tyre (first collision, cylinder or sphere), mass and side; sets
/// X_RW (wheel body frame in root, z along the spin axis) and `sign` (+1 when positive spin
/// about that z drives forward). Throws InputError for a wheel autoscan cannot drive.
WheelInfo DescribeWheel(const RobotModel& model, const Joint& joint, Eigen::Isometry3d& X_RW,
                        double& sign);

/// Root pose for a spawn: yaw from `pose`, roll and pitch from a plane fitted to the terrain
/// under the wheels, height so that every wheel is `clearance` [m] above it. Throws SpawnError
/// when a wheel is off the terrain.
Eigen::Isometry3d PlaceOnTerrain(const World& world, const std::vector<WheelInfo>& wheels,
                                 const core::Pose2& pose, double clearance);

}  // namespace autoscan::sim::detail

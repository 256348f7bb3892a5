#pragma once
/// Poses and angles shared by every module (REP-103: x forward, y left, z up; radians).

#include <Eigen/Geometry>

namespace autoscan::core {

/// Planar pose of a robot: position [m] and heading [rad] in the world frame.
struct Pose2 {
  double x = 0.0;    // [m]
  double y = 0.0;    // [m]
  double yaw = 0.0;  // [rad], counter-clockwise from +x
};

/// Rotation from roll, pitch, yaw [rad] (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

/// Roll, pitch, yaw [rad] of a rotation, inverse of RotationFromRpy.
Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R);

/// Pose from a translation [m] and roll, pitch, yaw [rad].
Eigen::Isometry3d MakePose(const Eigen::Vector3d& p, const Eigen::Vector3d& rpy);

/// Heading [rad] of a pose: the yaw of its rotation.
double YawOf(const Eigen::Isometry3d& X);

/// An angle wrapped to [-pi, pi] [rad], exactly: the IEEE remainder after division by 2 pi.
double WrapAngle(double angle);

}  // namespace autoscan::core

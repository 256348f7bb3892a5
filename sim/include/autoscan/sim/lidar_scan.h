#pragma once
/// LiDAR returns as plain data.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "autoscan/sim/world_spec.h"

namespace autoscan::sim {

/// One return of one laser.
struct LidarPoint {
  Eigen::Vector3f p_L = Eigen::Vector3f::Zero();  // in the sensor frame at the point's time [m]
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();  // in the world frame [m]
  float range = 0.0f;                             // measured range, noise included [m]
  float azimuth = 0.0f;    // beam azimuth in the sensor frame, offset included, in [0, 2 pi) [rad]
  float intensity = 0.0f;  // |cos| of the incidence angle, a reflectance stand-in, in [0, 1]
  std::uint16_t ring = 0;  // channel index, 0 = first channel of the spec
  double time = 0.0;       // simulated time the point was measured [s]
  SemanticClass label = SemanticClass::kOther;  // class of the body hit: ground truth only
};

/// The returns of one revolution (or one instantaneous sweep), in casting order.
struct LidarScan {
  std::vector<LidarPoint> points;
  double start_time = 0.0;  // time of the first column [s]
  double end_time = 0.0;    // time of the last column [s]
  std::uint64_t index = 0;  // revolution (or sweep) number, from 0
  std::size_t rays = 0;     // rays cast, returns or not
};

}  // namespace autoscan::sim

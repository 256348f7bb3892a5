#pragma once
// Horizontal distances on the map, and a test of them against a radius for loops over every map
// voxel. Private to the planner (scan_planner.cpp); its tests read it directly.

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace autoscan::planner {

/// The distance between a and b in x and y [m].
inline float Horizontal(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return (a - b).head<2>().norm();
}

// Horizontal(a, b) <= radius, without the square root, for tests run on every map voxel: the
// greatest squared distance whose correctly rounded (so non-decreasing) root is at most the
// radius is found once, so the answers are Horizontal's, bit for bit.
class HorizontalWithin {
 public:
  explicit HorizontalWithin(float radius) {
    if (!(radius >= 0.0f)) return;  // no distance is within a negative or NaN radius
    const float inf = std::numeric_limits<float>::infinity();
    most_ = radius * radius;
    while (most_ > 0.0f && std::sqrt(most_) > radius) most_ = std::nextafter(most_, 0.0f);
    while (most_ < inf && std::sqrt(std::nextafter(most_, inf)) <= radius) {
      most_ = std::nextafter(most_, inf);
    }
  }
  bool operator()(const Eigen::Vector3f& a, const Eigen::Vector3f& b) const {
    return (a - b).head<2>().squaredNorm() <= most_;
  }
  /// The greatest squared distance within the radius (-1 for none).
  float most() const { return most_; }

 private:
  float most_ = -1.0f;
};

}  // namespace autoscan::planner

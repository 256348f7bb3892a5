#pragma once
// Synthetic clouds shared by the planner tests.

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace autoscan::planner::test {

/// Flat ground at z = 0 on a square grid from -half to +half in x and y, `step` apart.
inline std::vector<Eigen::Vector3f> FlatGrid(float half, float step) {
  std::vector<Eigen::Vector3f> g;
  for (float x = -half; x <= half + 1e-4f; x += step)
    for (float y = -half; y <= half + 1e-4f; y += step) g.emplace_back(x, y, 0.0f);
  return g;
}

// Flat ground 50 x 50 m every 0.1 m and a wall at x = 6, |y| <= 4, 0..2.5 m high.
struct WallScene {
  std::vector<Eigen::Vector3f> points;
  WallScene() {
    for (float x = -25; x <= 25; x += 0.1f)
      for (float y = -25; y <= 25; y += 0.1f) points.emplace_back(x, y, 0.0f);
    for (float y = -4; y <= 4; y += 0.05f)
      for (float z = 0.05f; z <= 2.5f; z += 0.05f) points.emplace_back(6.0f, y, z);
  }
  static bool Blocked(const Eigen::Vector3f& v, const Eigen::Vector3f& p) {
    if ((v.x() - 6.0f) * (p.x() - 6.0f) >= -1e-6f) return false;  // same side of the wall plane
    const float s = (6.0f - v.x()) / (p.x() - v.x());
    const Eigen::Vector3f hit = v + s * (p - v);
    return std::abs(hit.y()) <= 4.0f && hit.z() >= 0.0f && hit.z() <= 2.5f;
  }
  // What a 15 m sensor at `v` sees: visible points in range.
  std::vector<Eigen::Vector3f> Scan(const Eigen::Vector3f& v) const {
    std::vector<Eigen::Vector3f> seen;
    for (const auto& p : points) {
      if ((p - v).norm() <= 15.0f && !Blocked(v, p)) seen.push_back(p);
    }
    return seen;
  }
};

}  // namespace autoscan::planner::test

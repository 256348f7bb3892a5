#pragma once
// Synthetic clouds shared by the planner tests.

#include <Eigen/Core>
#include <vector>

namespace autoscan::planner::test {

/// Flat ground at z = 0 on a square grid from -half to +half in x and y, `step` apart.
inline std::vector<Eigen::Vector3f> FlatGrid(float half, float step) {
  std::vector<Eigen::Vector3f> g;
  for (float x = -half; x <= half + 1e-4f; x += step)
    for (float y = -half; y <= half + 1e-4f; y += step) g.emplace_back(x, y, 0.0f);
  return g;
}

}  // namespace autoscan::planner::test

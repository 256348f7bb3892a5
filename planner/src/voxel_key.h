#pragma once
// The hash key of a point's voxel, shared by the map, GHPR thinning and the planner's thinning.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace autoscan::planner::detail {

/// 21 bits per axis around the origin: unique within +-2^20 voxels (+-104 km at 0.1 m).
inline std::uint64_t VoxelKey(const Eigen::Vector3f& p, float voxel) {
  std::uint64_t key = 0;
  for (int k = 0; k < 3; ++k) {
    const auto cell = static_cast<std::int64_t>(std::floor(p[k] / voxel));
    key = (key << 21) | (static_cast<std::uint64_t>(cell + (1 << 20)) & 0x1FFFFFu);
  }
  return key;
}

}  // namespace autoscan::planner::detail

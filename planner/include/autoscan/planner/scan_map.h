#pragma once
/// The planner's map: scans integrated in the world frame into a voxel-hashed cloud whose
/// memory is bounded by the voxel size, not by the number of scans. Carries only what a real
/// robot could know: no ground-truth labels.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/core/voxel_key.h"

namespace autoscan::planner {

/// One voxel of the map and what the planner has learnt about it.
struct MapPoint {
  Eigen::Vector3f p = Eigen::Vector3f::Zero();  // centroid of the returns merged here [m]
  std::uint32_t hits = 0;                       // returns merged
  std::uint32_t scans = 0;                      // scans that saw it ("times seen")
  double first_seen = 0.0, last_seen = 0.0;     // [s]
  float nearest = std::numeric_limits<float>::infinity();  // least sensor distance of a return [m]
  bool ground = false;                                     // from the ground/obstacle split ...
  bool labelled = false;                                   // ... once it has run on this point
  float phi = 1.0f;  // explorability, Eq. (4), the minimum over time (starts at its maximum, 1)
  float rho = 0.0f;  // observability (newly observed), 0 or 1
  float rho_smooth = 0.0f;                                    // rho~, Gaussian-smoothed
  float tau = 0.0f;                                           // guidance field, Eq. (6)
  float dimension = std::numeric_limits<float>::quiet_NaN();  // box-counting; NaN: not computed
};

/// The scan map's params. Key, unit, range, meaning and source of each: MapParamTable().
struct MapParams {
  float voxel = 0.1f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of MapParams.
const core::ParamTable<MapParams>& MapParamTable();

class ScanMap {
 public:
  /// Throws PlannerInputError for a voxel that is not positive and finite.
  explicit ScanMap(const MapParams& params = {});

  /// Merges one scan's world points seen at time t from `sensor` (its position in the world),
  /// each voxel keeping the least distance it was seen from. Non-finite points are skipped;
  /// returns how many points were merged.
  std::size_t Integrate(const std::vector<Eigen::Vector3f>& points_W, const Eigen::Vector3f& sensor,
                        double t);

  const std::vector<MapPoint>& points() const { return points_; }
  /// For the fields beside the position: a MapPoint's p changes only in Integrate(), which
  /// keeps track of it (TakeMoved()).
  std::vector<MapPoint>& points() { return points_; }
  /// The voxels added or whose centroid moved since the last call, each once, in the order
  /// first seen: what a copy of the positions needs to stay equal to the map's.
  std::vector<std::uint32_t> TakeMoved();
  std::size_t size() const { return points_.size(); }
  std::size_t scans() const { return scans_; }
  const MapParams& params() const { return params_; }

 private:
  MapParams params_;
  std::vector<MapPoint> points_;
  std::vector<std::uint32_t> last_scan_;  // per voxel: the scan that last counted it
  std::vector<std::uint8_t> moved_flag_;  // per voxel: in moved_
  std::vector<std::uint32_t> moved_;      // since the last TakeMoved(): at most one per voxel
  core::VoxelIndex index_;
  static constexpr std::uint64_t kNoKey = ~std::uint64_t{0};  // a point that is not finite
  std::vector<std::uint64_t> keys_;                           // reused: one batch's voxel keys
  std::size_t scans_ = 0;
};

}  // namespace autoscan::planner

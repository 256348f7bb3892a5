#include "autoscan/planner/scan_map.h"

#include <cmath>
#include <string>

#include "autoscan/planner/planner_error.h"
#include "voxel_key.h"

namespace autoscan::planner {
using detail::VoxelKey;

ScanMap::ScanMap(const MapParams& params) : params_(params) {
  if (!(params_.voxel > 0.0f) || !std::isfinite(params_.voxel)) {
    throw PlannerInputError("map voxel " + std::to_string(params_.voxel) +
                            " m: give a positive edge, e.g. 0.1");
  }
}

std::size_t ScanMap::Integrate(const std::vector<Eigen::Vector3f>& points_W, double t) {
  const auto scan = static_cast<std::uint32_t>(++scans_);
  std::size_t merged = 0;
  for (const Eigen::Vector3f& p : points_W) {
    if (!p.allFinite()) continue;
    bool added = false;
    const std::uint32_t index = index_.FindOrAdd(VoxelKey(p, params_.voxel),
                                                 static_cast<std::uint32_t>(points_.size()), added);
    if (added) {
      points_.push_back({});
      points_.back().first_seen = t;
      last_scan_.push_back(0);
    }
    MapPoint& m = points_[index];
    ++m.hits;
    m.p += (p - m.p) / static_cast<float>(m.hits);  // running centroid
    m.last_seen = t;
    if (last_scan_[index] != scan) {
      last_scan_[index] = scan;
      ++m.scans;
    }
    ++merged;
  }
  return merged;
}

std::vector<Eigen::Vector3f> ScanMap::Positions() const {
  std::vector<Eigen::Vector3f> out;
  out.reserve(points_.size());
  for (const MapPoint& m : points_) out.push_back(m.p);
  return out;
}

}  // namespace autoscan::planner

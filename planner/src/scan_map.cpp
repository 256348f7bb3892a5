#include "autoscan/planner/scan_map.h"

#include <cmath>
#include <string>
#include <utility>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
using core::VoxelKey;

ScanMap::ScanMap(const MapParams& params) : params_(params) { params_.Validate(); }

std::size_t ScanMap::Integrate(const std::vector<Eigen::Vector3f>& points_W,
                               const Eigen::Vector3f& sensor, double t) {
  const auto scan = static_cast<std::uint32_t>(++scans_);
  std::size_t merged = 0;
  // Keys first, then a look ahead: each point's slot is fetched kAhead points before its turn and
  // its map point (when already there) half as far ahead, so the lookups overlap their misses.
  // A miss takes about 250 ns on the 2-core machine the benchmarks run on, some thirty points'
  // work, and a big map misses on almost every lookup: 16 integrated the 1479 scans of a
  // forest_trail trial about a tenth faster than 8 (24 no faster than 16).
  constexpr std::size_t kAhead = 16;
  keys_.resize(points_W.size());
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    keys_[i] = points_W[i].allFinite() ? VoxelKey(points_W[i], params_.voxel) : kNoKey;
  }
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    if (i + kAhead < keys_.size() && keys_[i + kAhead] != kNoKey) {
      index_.Prefetch(keys_[i + kAhead]);
    }
    if (i + kAhead / 2 < keys_.size() && keys_[i + kAhead / 2] != kNoKey) {
      if (const std::uint32_t* ahead = index_.Peek(keys_[i + kAhead / 2])) {
        __builtin_prefetch(&points_[*ahead]);
        __builtin_prefetch(&last_scan_[*ahead]);
      }
    }
    if (keys_[i] == kNoKey) continue;
    const Eigen::Vector3f& p = points_W[i];
    bool added = false;
    const std::uint32_t index =
        index_.FindOrAdd(keys_[i], static_cast<std::uint32_t>(points_.size()), added);
    if (added) {
      points_.push_back({});
      points_.back().first_seen = t;
      last_scan_.push_back(0);
      moved_flag_.push_back(0);
    }
    MapPoint& m = points_[index];
    ++m.hits;
    m.p += (p - m.p) / static_cast<float>(m.hits);  // running centroid
    m.last_seen = t;
    const float range_sq = (p - sensor).squaredNorm();
    if (range_sq < m.nearest * m.nearest) m.nearest = std::sqrt(range_sq);
    if (last_scan_[index] != scan) {
      last_scan_[index] = scan;
      ++m.scans;
      if (!moved_flag_[index]) {
        moved_flag_[index] = 1;
        moved_.push_back(index);
      }
    }
    ++merged;
  }
  return merged;
}

std::vector<std::uint32_t> ScanMap::TakeMoved() {
  for (const std::uint32_t i : moved_) moved_flag_[i] = 0;
  return std::exchange(moved_, {});
}

}  // namespace autoscan::planner

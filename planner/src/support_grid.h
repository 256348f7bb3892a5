#pragma once
// The path graph's support rule: which ground cells the LiDAR has seen. Private to the planner
// (scan_planner.cpp); its tests read it directly.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "autoscan/core/voxel_key.h"

namespace autoscan::planner {

// Which cells of the ground the LiDAR has seen (labelled ground, obstacles' feet aside), and the
// blind-disc nodes taken as ground: a path graph node needs them all within support_radius.
// The cells are flags on a grid over the seen ground's bounds (a node asks about a dozen of
// them: a look-up each, no hashing), the few marked outside those bounds in a hash of their
// own; points spread too far apart for such a grid are all in the hash.
class SupportGrid {
 public:
  /// The cells of positions[i] for each i of `ground` seen; a node is supported when the cells
  /// within `radius` of it (on cells of half of it, at least 0.05 m) are all seen.
  SupportGrid(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::size_t>& ground,
              float radius)
      : cell_(0.5f * std::max(radius, 0.1f)), radius_(radius) {
    std::vector<std::pair<std::int64_t, std::int64_t>> cells;
    cells.reserve(ground.size());
    for (const std::size_t i : ground) cells.push_back(CellOf(positions[i]));
    Bound(cells);
    for (const auto& c : cells) Mark(c);
    // The offsets within the radius, the same for every node asked about.
    if (radius_ <= 0.0f) return;
    for (float dx = -radius_; dx <= radius_ + 1e-4f; dx += cell_) {
      for (float dy = -radius_; dy <= radius_ + 1e-4f; dy += cell_) {
        if (std::hypot(dx, dy) <= radius_ + 1e-4f) around_.emplace_back(dx, dy, 0.0f);
      }
    }
  }
  float cell() const { return cell_; }
  /// Whether p's cell is seen.
  bool Seen(const Eigen::Vector3f& p) const {
    const auto c = CellOf(p);
    const long k = Dense(c);
    return k >= 0 ? flags_[static_cast<std::size_t>(k)] != 0 : outside_.Find(Key(c)) != nullptr;
  }
  /// Takes p's cell as seen.
  void Mark(const Eigen::Vector3f& p) { Mark(CellOf(p)); }
  /// Whether every cell within the radius of p is seen.
  bool Around(const Eigen::Vector3f& p) const {
    return std::all_of(around_.begin(), around_.end(),
                       [&](const Eigen::Vector3f& offset) { return Seen(p + offset); });
  }

 private:
  using Cell = std::pair<std::int64_t, std::int64_t>;
  // Cells in x and y only, as core::VoxelKey divides a coordinate by the cell and floors it.
  Cell CellOf(const Eigen::Vector3f& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() / cell_)),
            static_cast<std::int64_t>(std::floor(p.y() / cell_))};
  }
  // The key core::VoxelKey gives the cell at height 0.
  static std::uint64_t Key(const Cell& c) { return core::VoxelKeyOfCell(c.first, c.second, 0); }
  void Bound(const std::vector<Cell>& cells) {
    if (cells.empty()) return;
    lo_ = hi_ = cells.front();
    for (const Cell& c : cells) {
      lo_ = {std::min(lo_.first, c.first), std::min(lo_.second, c.second)};
      hi_ = {std::max(hi_.first, c.first), std::max(hi_.second, c.second)};
    }
    const double area = static_cast<double>(hi_.first - lo_.first + 1) *
                        static_cast<double>(hi_.second - lo_.second + 1);
    if (area > 8.0 * static_cast<double>(cells.size()) + 4096.0) return;  // the hash alone
    nx_ = hi_.first - lo_.first + 1;
    flags_.assign(static_cast<std::size_t>(area), 0);
  }
  // The cell's flag on the grid, or -1 when the grid does not cover it.
  long Dense(const Cell& c) const {
    if (flags_.empty() || c.first < lo_.first || c.first > hi_.first || c.second < lo_.second ||
        c.second > hi_.second) {
      return -1;
    }
    return static_cast<long>((c.second - lo_.second) * nx_ + (c.first - lo_.first));
  }
  void Mark(const Cell& c) {
    const long k = Dense(c);
    if (k >= 0) {
      flags_[static_cast<std::size_t>(k)] = 1;
      return;
    }
    bool added = false;
    outside_.FindOrAdd(Key(c), 0, added);
  }
  float cell_, radius_;
  std::vector<Eigen::Vector3f> around_;  // offsets within radius_, cell_ apart
  Cell lo_{0, 0}, hi_{0, 0};
  std::int64_t nx_ = 0;
  std::vector<std::uint8_t> flags_;  // per cell of [lo_, hi_]: seen
  core::VoxelIndex outside_;         // the seen cells the grid does not cover
};

}  // namespace autoscan::planner

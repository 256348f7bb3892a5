#pragma once
/// The ground split's input (docs/planner.md#ground-split): the map's voxels grouped into cells of
/// `planner.split-voxel`, each by where the voxel was when the planner first saw it, so that a
/// voxel's cell never changes. A cell's representative is its first voxel in map order: the
/// envelope's split runs on the representatives and every voxel takes its cell's split (the
/// steps and drop-offs are then found voxel by voxel, ScanPlanner::SplitGround).

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "autoscan/core/voxel_key.h"

namespace autoscan::planner {

class SplitCells {
 public:
  /// Cells of `voxel` metres; 0 makes every map voxel a cell of its own (and stores nothing).
  explicit SplitCells(float voxel) : voxel_(voxel) {}

  /// Puts the voxels from the last call's voxels() to positions.size() into their cells.
  void Add(const std::vector<Eigen::Vector3f>& positions) {
    for (std::size_t i = voxels_; !EachVoxelItsOwnCell() && i < positions.size(); ++i) {
      bool added = false;
      const auto next = static_cast<std::uint32_t>(representatives_.size());
      cell_of_.push_back(index_.FindOrAdd(core::VoxelKey(positions[i], voxel_), next, added));
      if (added) representatives_.push_back(static_cast<std::uint32_t>(i));
    }
    voxels_ = std::max(voxels_, positions.size());
  }
  std::size_t voxels() const { return voxels_; }
  /// Whether every voxel is a cell of its own (a size of 0).
  bool EachVoxelItsOwnCell() const { return voxel_ <= 0.0f; }
  std::size_t cells() const { return EachVoxelItsOwnCell() ? voxels_ : representatives_.size(); }
  /// Cell k's first voxel; ascending in k, as cells are numbered in the order first seen.
  std::uint32_t Representative(std::size_t k) const {
    return EachVoxelItsOwnCell() ? static_cast<std::uint32_t>(k) : representatives_[k];
  }
  /// Map voxel i's cell.
  std::uint32_t CellOf(std::size_t i) const {
    return EachVoxelItsOwnCell() ? static_cast<std::uint32_t>(i) : cell_of_[i];
  }
  /// The voxels of `cells` (ascending), in map order: the cells themselves at size 0.
  std::vector<std::size_t> VoxelsOf(const std::vector<std::size_t>& cells) const {
    if (EachVoxelItsOwnCell()) return cells;
    std::vector<std::uint8_t> chosen(representatives_.size(), 0);
    for (const std::size_t k : cells) chosen[k] = 1;
    std::vector<std::size_t> voxels;
    for (std::size_t i = 0; i < cell_of_.size(); ++i) {
      if (chosen[cell_of_[i]]) voxels.push_back(i);
    }
    return voxels;
  }

 private:
  float voxel_;
  std::size_t voxels_ = 0;
  core::VoxelIndex index_;
  std::vector<std::uint32_t> representatives_;  // per cell (voxel_ > 0 only)
  std::vector<std::uint32_t> cell_of_;          // per map voxel (voxel_ > 0 only)
};

}  // namespace autoscan::planner

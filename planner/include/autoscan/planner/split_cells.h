#pragma once
/// The ground split's input (docs/planner.md#ground-split): the map's voxels grouped into cells of
/// `planner.split-voxel`, each by where the voxel was when the planner first saw it, so that a
/// voxel's cell never changes. A cell's representative is its first voxel in map order: the
/// envelope's split runs on the representatives and every voxel takes its cell's split (the
/// steps and drop-offs are then found voxel by voxel, ScanPlanner::SplitGround).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "autoscan/core/voxel_key.h"

namespace autoscan::planner {

class SplitCells {
 public:
  /// Cells of `voxel` metres; 0 makes every map voxel a cell of its own.
  explicit SplitCells(float voxel) : voxel_(voxel) {}

  /// Puts the voxels from the last call's size() to positions.size() into their cells.
  void Add(const std::vector<Eigen::Vector3f>& positions) {
    for (std::size_t i = cell_of_.size(); i < positions.size(); ++i) {
      auto cell = static_cast<std::uint32_t>(representatives_.size());
      if (voxel_ > 0.0f) {
        bool added = false;
        cell = index_.FindOrAdd(core::VoxelKey(positions[i], voxel_), cell, added);
        if (added) representatives_.push_back(static_cast<std::uint32_t>(i));
      } else {
        representatives_.push_back(static_cast<std::uint32_t>(i));
      }
      cell_of_.push_back(cell);
    }
  }
  /// Per cell, its first voxel; ascending, as cells are numbered in the order first seen.
  const std::vector<std::uint32_t>& representatives() const { return representatives_; }
  /// Per map voxel, its cell.
  const std::vector<std::uint32_t>& cell_of() const { return cell_of_; }

 private:
  float voxel_;
  core::VoxelIndex index_;
  std::vector<std::uint32_t> representatives_;
  std::vector<std::uint32_t> cell_of_;
};

}  // namespace autoscan::planner

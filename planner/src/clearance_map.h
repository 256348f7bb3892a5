#pragma once
// Where the robot's centre may go on a known drivable raster, and paths over it: the Fermat
// spiral's links between contours are checked and, where they would leave it, rerouted here.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "autoscan/planner/fermat_spiral.h"

namespace autoscan::planner {

/// A cell is free at a clearance c when its centre lies at least c from every undrivable cell's
/// edge and from the raster's (the distance by a two-pass chamfer transform with steps 1 and
/// sqrt 2, within 8 % of the Euclidean distance, less half a cell).
class ClearanceMap {
 public:
  explicit ClearanceMap(const DrivableRaster& area);

  bool Free(const Eigen::Vector2d& p, double clearance) const;
  /// Every point of the segment, sampled a half cell apart, free.
  bool SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) const;
  /// Marks the cells free at `clearance` connected to the free cell nearest `start`
  /// (8-connected).
  void FloodFrom(const Eigen::Vector2d& start, double clearance);
  /// The cell of p or one beside it was marked by FloodFrom.
  bool Reached(const Eigen::Vector2d& p) const;
  /// The cheapest 8-connected path from a to b (A*) over cells free at `narrow`, each step's
  /// length weighed up to 4 times as the cell's clearance falls from `wide` to `narrow` (it keeps
  /// wide of obstacles where it can), shortened where the straight line is free at `wide`; a's
  /// and b's own cells may be less free. Empty when there is none.
  std::vector<Eigen::Vector2d> Path(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                    double narrow, double wide) const;

 private:
  long Index(const Eigen::Vector2d& p) const;  // -1 off the raster
  Eigen::Vector2d Centre(long index) const;
  std::vector<Eigen::Vector2d> Shorten(std::vector<Eigen::Vector2d> path, double clearance) const;

  DrivableRaster area_;
  std::vector<float> distance_;  // per cell, to the nearest undrivable cell [m]
  std::vector<std::uint8_t> reached_;
};

}  // namespace autoscan::planner

#pragma once
// The paper's trial metrics against the world's ground truth: coverage of the drivable ground,
// scanning accuracy against the true surfaces, and the driven path's integrated curvature.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "autoscan/sim/ground_truth.h"
#include "autoscan/sim/lidar_scan.h"
#include "autoscan/sim/world.h"

namespace autoscan::app {

/// Coverage completeness: the ground-truth cells are the region's drivable cells
/// (sim::DrivableCells at `cell`); a cell is scanned once a return labelled ground, at most
/// `range` from the sensor, falls in it (inside the region).
class Coverage {
 public:
  Coverage(const sim::World& world, double cell, double range);
  void Add(const std::vector<sim::LidarPoint>& points);
  /// |scanned and drivable| / |drivable|.
  double Fraction() const;
  /// |scanned and drivable| / |scanned or drivable|.
  double IoU() const;
  std::size_t truth_cells() const { return truth_.size(); }
  std::size_t scanned_cells() const { return scanned_.size(); }
  double cell() const { return cell_; }

 private:
  std::uint64_t Key(double x, double y) const;
  const sim::RegionSpec& region_;
  double cell_, range_;
  std::unordered_set<std::uint64_t> truth_, scanned_;
  std::size_t hit_ = 0;  // scanned cells that are drivable
};

/// Distances from scanned points to the true surfaces.
struct Accuracy {
  std::size_t points = 0;
  double hausdorff = 0, rmse = 0, p95 = 0, mean = 0;  // [m]; one-sided, scan to truth
};

/// Every point's distance to the nearest true surface (capped at `max`); `bodies` (may be null)
/// gets each point's nearest world body (-1: none within max). The distances are found on
/// `threads` threads and summed in point order: the same figures for any number.
Accuracy ScanAccuracy(const std::vector<Eigen::Vector3f>& points, const sim::SurfaceDistance& truth,
                      double max = 2.0, std::vector<int>* bodies = nullptr, int threads = 1);

/// Integrated absolute curvature of a driven path [rad]: the sum of the absolute heading changes
/// of the direction of travel between samples taken every `step` metres along it.
double IntegratedCurvature(const std::vector<Eigen::Vector2d>& path, double step = 0.25);

}  // namespace autoscan::app

#pragma once
// The paper's trial metrics against the world's ground truth: coverage of the drivable ground,
// scanning accuracy against the true surfaces, and the driven path's integrated curvature.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "autoscan/sim/ground_truth.h"
#include "autoscan/sim/lidar_scan.h"
#include "autoscan/sim/world.h"

namespace autoscan::trial {

/// Coverage completeness: the ground-truth cells are the region's drivable cells
/// (sim::DrivableCells at `cell`); a cell is scanned once a return labelled ground, at most
/// `range` from the sensor, falls in it (inside the region).
class Coverage {
 public:
  Coverage(const sim::World& world, double cell, double range);
  /// Counts the ground returns among `points`, at their p_W moved by `moved` when given (where
  /// a localized robot believes they are).
  void Add(const std::vector<sim::LidarPoint>& points, const Eigen::Isometry3f* moved = nullptr);
  /// |scanned and drivable| / |drivable|.
  double Fraction() const;
  /// |scanned and drivable| / |scanned or drivable|.
  double IoU() const;
  /// The centres of the drivable cells no ground return has fallen in yet, row by row (y, then
  /// x, ascending): where the trial missed.
  std::vector<Eigen::Vector2d> Unscanned() const;
  std::size_t truth_cells() const { return truths_; }
  std::size_t scanned_cells() const { return scanned_; }
  double cell() const { return cell_; }

 private:
  // The cells over the region's bounding box, one more all round: every cell whose centre lies
  // in the region. A point's cell is its coordinates divided by the cell, floored.
  long Index(double x, double y) const;
  enum State : std::uint8_t { kOutside = 0, kDrivable = 1, kScanned = 2 };  // bits
  const sim::RegionSpec& region_;
  double cell_, range_;
  long x0_ = 0, y0_ = 0, nx_ = 0, ny_ = 0;  // first cell and cell counts
  std::vector<std::uint8_t> state_;         // nx * ny, row-major in y
  std::size_t truths_ = 0, scanned_ = 0;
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

/// How much a set of planned paths turns: per path, the absolute heading changes at its
/// vertices over its length; the median of that over the paths, and the vertices turning by
/// more than 30 degrees.
struct PathTurns {
  double median_rad_per_m = 0.0;
  long sharp = 0;     // vertices turning by more than 30 degrees
  long vertices = 0;  // vertices where the heading is defined on both sides
};
PathTurns TurnsOf(const std::vector<std::vector<Eigen::Vector3f>>& paths);

}  // namespace autoscan::trial

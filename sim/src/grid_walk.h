#pragma once
// Amanatides and Woo's walk over the cells of a regular 2D grid under a segment, front to back.

#include <algorithm>
#include <cmath>
#include <limits>

namespace autoscan::sim::detail {

/// The cells under the segment p + t * e, t in [0, 1], of the grid with its corner at (x0, y0)
/// and cells of size_x by size_y: (i, j) is the current cell, Exit() the t at which the segment
/// leaves it, Step() moves on to the next one.
struct GridWalk {
  GridWalk(double px, double py, double ex, double ey, double x0, double y0, double size_x,
           double size_y)
      : step_i(ex > 0 ? 1 : -1), step_j(ey > 0 ? 1 : -1) {
    const double inf = std::numeric_limits<double>::infinity();
    // One division per axis: the walk runs for every ray and every piece of one.
    const double inv_x = ex != 0 ? 1.0 / ex : 0.0, inv_y = ey != 0 ? 1.0 / ey : 0.0;
    delta_i = ex != 0 ? size_x * std::abs(inv_x) : inf;
    delta_j = ey != 0 ? size_y * std::abs(inv_y) : inf;
    next_i = next_j = inf;  // an axis the segment does not move along is never crossed
    Enter(px, py, px, py, ex, ey, inv_x, inv_y, x0, y0, size_x, size_y);
  }
  /// Moves on to the cell the segment is in at t, its crossings computed from the segment's start
  /// as the constructor computes them: a walk that has nothing to look for before t starts there.
  void SkipTo(double t, double px, double py, double ex, double ey, double x0, double y0,
              double size_x, double size_y) {
    Enter(px + t * ex, py + t * ey, px, py, ex, ey, 1.0 / ex, 1.0 / ey, x0, y0, size_x, size_y);
  }
  double Exit() const { return std::min({next_i, next_j, 1.0}); }
  void Step() {
    if (next_i < next_j) {
      i += step_i;
      next_i += delta_i;
    } else {
      j += step_j;
      next_j += delta_j;
    }
  }
  bool Inside(long cells_x, long cells_y) const {
    return i >= 0 && j >= 0 && i < cells_x && j < cells_y;
  }
  /// Outside the grid and moving away from it: no cell is left to visit.
  bool Gone(long cells_x, long cells_y) const {
    return (i < 0 && step_i < 0) || (i >= cells_x && step_i > 0) || (j < 0 && step_j < 0) ||
           (j >= cells_y && step_j > 0);
  }

  long i = 0, j = 0;
  long step_i, step_j;
  double delta_i = 0, delta_j = 0, next_i = 0, next_j = 0;

 private:
  // Into the cell holding (qx, qy), a point of the segment from (px, py): its crossings as
  // parameters of the segment (inv_x, inv_y: 1 / ex, 1 / ey, read only where those are not 0).
  void Enter(double qx, double qy, double px, double py, double ex, double ey, double inv_x,
             double inv_y, double x0, double y0, double size_x, double size_y) {
    i = static_cast<long>(std::floor((qx - x0) / size_x));
    j = static_cast<long>(std::floor((qy - y0) / size_y));
    if (ex != 0) next_i = ((x0 + static_cast<double>(i + (ex > 0 ? 1 : 0)) * size_x) - px) * inv_x;
    if (ey != 0) next_j = ((y0 + static_cast<double>(j + (ey > 0 ? 1 : 0)) * size_y) - py) * inv_y;
  }
};

}  // namespace autoscan::sim::detail

#pragma once
// Amanatides and Woo's walk over the cells of a regular 2D grid under a segment, front to back.

#include <algorithm>
#include <cmath>
#include <limits>

namespace autoscan::sim::detail {

/// The segment p + s d, s in [0, 1], in double, with the reciprocals of its direction worked out
/// once (0 along an axis it does not move along): a ray's tile walk, its walks over the height
/// grid's cells in each tile and its slab tests against the boxes under it all share them, and
/// all speak of points along it by the same parameter s.
struct RaySegment {
  RaySegment(double px, double py, double pz, double qx, double qy, double qz)
      : p{px, py, pz}, d{qx - px, qy - py, qz - pz} {
    for (int k = 0; k < 3; ++k) inv[k] = d[k] != 0.0 ? 1.0 / d[k] : 0.0;
  }
  double p[3], d[3], inv[3];
};

/// The cells under a segment from s onwards, of the grid with its corner at (x0, y0) and cells
/// of size_x by size_y (reciprocals inv_x, inv_y): (i, j) is the current cell, Exit() the s at
/// which the segment leaves it, Step() moves on to the next one. Where the segment's point at s
/// lies on a cell's edge within rounding, the walk may start in either cell.
struct GridWalk {
  GridWalk(const RaySegment& g, double s, double x0, double y0, double size_x, double size_y,
           double inv_x, double inv_y)
      : step_i(g.d[0] > 0 ? 1 : -1), step_j(g.d[1] > 0 ? 1 : -1) {
    const double inf = std::numeric_limits<double>::infinity();
    delta_i = g.d[0] != 0 ? size_x * std::abs(g.inv[0]) : inf;
    delta_j = g.d[1] != 0 ? size_y * std::abs(g.inv[1]) : inf;
    i = static_cast<long>(std::floor((g.p[0] + s * g.d[0] - x0) * inv_x));
    j = static_cast<long>(std::floor((g.p[1] + s * g.d[1] - y0) * inv_y));
    // An axis the segment does not move along is never crossed.
    next_i = g.d[0] != 0
                 ? (x0 + static_cast<double>(i + (g.d[0] > 0 ? 1 : 0)) * size_x - g.p[0]) * g.inv[0]
                 : inf;
    next_j = g.d[1] != 0
                 ? (y0 + static_cast<double>(j + (g.d[1] > 0 ? 1 : 0)) * size_y - g.p[1]) * g.inv[1]
                 : inf;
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
};

/// Slack [m] on the height tests of a piece against a cell's heights: the rounding of the
/// piece's ends.
constexpr double kHeightSlack = 0.01;

/// A grid of cells_x by cells_y cells of size_x by size_y [m] with its corner at (x0, y0), and
/// the reciprocals of the sizes.
struct CellGrid {
  double x0 = 0, y0 = 0, size_x = 1, size_y = 1, inv_x = 1, inv_y = 1;
  long cells_x = 0, cells_y = 0;
};

/// Narrows the piece [s0, s1] of g to where it is within [band_lo - slack, band_hi + slack] in
/// height; false when it is nowhere there.
inline bool NarrowToBand(const RaySegment& g, double band_lo, double band_hi, double slack,
                         double& s0, double& s1) {
  if (g.d[2] == 0.0) return true;
  const double sa = (band_lo - slack - g.p[2]) * g.inv[2];
  const double sb = (band_hi + slack - g.p[2]) * g.inv[2];
  s0 = std::max(s0, std::min(sa, sb));
  s1 = std::min(s1, std::max(sa, sb));
  return s0 <= s1;
}

/// Walks the cells of `grid` under the piece [s0, s1] of g, front to back: visit(i, j, s_in,
/// s_out) for each cell inside the grid, with the fractions at which the piece enters and leaves
/// it; the walk ends where the piece does, where it leaves the grid for good, or after a cell
/// whose exit s_out makes done(s_out) true.
template <class Visit, class Done>
void WalkCells(const RaySegment& g, double s0, double s1, const CellGrid& grid, Visit&& visit,
               Done&& done) {
  GridWalk walk(g, s0, grid.x0, grid.y0, grid.size_x, grid.size_y, grid.inv_x, grid.inv_y);
  double s_in = s0;
  while (true) {
    const double s_out = std::min(walk.Exit(), s1);
    if (walk.Inside(grid.cells_x, grid.cells_y)) {
      visit(walk.i, walk.j, s_in, s_out);
    } else if (walk.Gone(grid.cells_x, grid.cells_y)) {
      return;
    }
    if (s_out >= s1 || done(s_out)) return;
    walk.Step();
    s_in = s_out;
  }
}

}  // namespace autoscan::sim::detail

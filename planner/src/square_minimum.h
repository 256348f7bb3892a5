#pragma once
// The least of a grid's values over a square around each cell: a lower bound that lets the
// ground split's and the drop test's cone minima stop scanning their windows early.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace autoscan::planner::detail {

/// The least of `grid` (nx x ny, row by row) over the square of `half` cells either side of each
/// cell, clipped to the grid: a row pass, then a column pass.
inline std::vector<float> SquareMinimum(const std::vector<float>& grid, int nx, int ny, int half) {
  const auto at = [nx](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(x);
  };
  std::vector<float> rows(grid.size()), out(grid.size());
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      float m = std::numeric_limits<float>::infinity();
      for (int k = std::max(0, x - half); k <= std::min(nx - 1, x + half); ++k) {
        m = std::min(m, grid[at(k, y)]);
      }
      rows[at(x, y)] = m;
    }
  }
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x) {
      float m = std::numeric_limits<float>::infinity();
      for (int k = std::max(0, y - half); k <= std::min(ny - 1, y + half); ++k) {
        m = std::min(m, rows[at(x, k)]);
      }
      out[at(x, y)] = m;
    }
  }
  return out;
}

}  // namespace autoscan::planner::detail

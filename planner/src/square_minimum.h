#pragma once
// The least of a grid's values over a square around each cell: a lower bound that lets the
// ground split's and the drop test's cone minima stop scanning their windows early.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace autoscan::planner::detail {

/// The least of `grid` (nx x ny, row by row) over the square of `half` cells either side of each
/// cell, clipped to the grid: a pass along the rows, then one along the columns.
inline std::vector<float> SquareMinimum(const std::vector<float>& grid, int nx, int ny, int half) {
  // The least over `half` cells either side along one axis: `n` cells `stride` apart in each of
  // the lines that start `line_step` apart.
  const auto pass = [half](const std::vector<float>& in, int n, int lines, std::size_t stride,
                           std::size_t line_step) {
    std::vector<float> out(in.size());
    for (int l = 0; l < lines; ++l) {
      const std::size_t base = static_cast<std::size_t>(l) * line_step;
      for (int i = 0; i < n; ++i) {
        float m = std::numeric_limits<float>::infinity();
        for (int k = std::max(0, i - half); k <= std::min(n - 1, i + half); ++k) {
          m = std::min(m, in[base + static_cast<std::size_t>(k) * stride]);
        }
        out[base + static_cast<std::size_t>(i) * stride] = m;
      }
    }
    return out;
  };
  const auto row = static_cast<std::size_t>(nx);
  return pass(pass(grid, nx, ny, 1, row), ny, nx, row, 1);
}

}  // namespace autoscan::planner::detail

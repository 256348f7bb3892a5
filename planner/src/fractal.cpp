#include "autoscan/planner/fractal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>

#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/planner_error.h"
#include "buckets.h"

namespace autoscan::planner {
namespace {

// The points bucketed on cells of a quarter of the neighbourhood cube's side, so a cube's points
// are found in the cells it overlaps (125 to 216; the cells read span 2.54 half-sides per axis on
// average, against 3.04 for cells of half the side, so a surface gives about 1.4 times fewer
// points to test: valley's box counting 4.0 -> 3.75 ms): a dense grid over the points' bounds when
// that is at most a few cells per point, else only the occupied cells, sorted by key.
class CubeBuckets {
 public:
  CubeBuckets(const std::vector<Eigen::Vector3f>& points, float cell) : cell_(cell) {
    if (points.empty()) return;
    Eigen::Vector3f lo = points[0], hi = lo;
    for (const Eigen::Vector3f& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    origin_ = lo;
    for (int a = 0; a < 3; ++a) {
      const double n = std::floor(static_cast<double>(hi[a] - lo[a]) / cell) + 1.0;
      if (n > kAxisCells) {
        throw PlannerInputError("box counting: the points span " + std::to_string(hi[a] - lo[a]) +
                                " m along one axis, more than 2^21 bucket cells; split the cloud");
      }
      n_[a] = static_cast<std::uint64_t>(n);
    }
    const bool dense =
        static_cast<double>(n_[0]) * static_cast<double>(n_[1]) * static_cast<double>(n_[2]) <=
        4.0 * static_cast<double>(points.size()) + 4096.0;
    std::vector<std::uint64_t> key(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) key[i] = Key(Cell(points[i]));
    buckets_ = detail::GroupByKey(key, dense ? n_[0] * n_[1] * n_[2] : 0);
  }

  /// Calls f(i) for every point i in the cells that overlap the box [lo, hi] (and maybe more).
  template <class F>
  void ForEachIn(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const F& f) const {
    if (buckets_.order.empty()) return;
    const std::array<std::uint64_t, 3> a = Cell(lo), b = Cell(hi);
    for (std::uint64_t x = a[0]; x <= b[0]; ++x) {
      for (std::uint64_t y = a[1]; y <= b[1]; ++y) {
        for (std::uint64_t z = a[2]; z <= b[2]; ++z) {
          const long g = buckets_.Find(Key({x, y, z}));
          if (g < 0) continue;
          const auto slot = static_cast<std::size_t>(g);
          for (std::uint32_t k = buckets_.start[slot]; k < buckets_.start[slot + 1]; ++k) {
            f(buckets_.order[k]);
          }
        }
      }
    }
  }

 private:
  static constexpr double kAxisCells = 1 << 21;

  // The cell of q, clamped to the grid (monotone in each coordinate).
  std::array<std::uint64_t, 3> Cell(const Eigen::Vector3f& q) const {
    std::array<std::uint64_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const float f = std::floor((q[a] - origin_[a]) / cell_);
      c[a] = f <= 0.0f ? 0 : std::min(n_[a] - 1, static_cast<std::uint64_t>(f));
    }
    return c;
  }
  std::uint64_t Key(const std::array<std::uint64_t, 3>& c) const {
    return (c[0] * n_[1] + c[1]) * n_[2] + c[2];
  }
  float cell_;
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  std::array<std::uint64_t, 3> n_{1, 1, 1};
  detail::Buckets buckets_;  // the points by cell
};

using Cell = std::array<std::uint32_t, 3>;

// The boxes of one level that cells occupy on each of the 8 grids shifted by 0 or half a box
// per axis: a byte per box of the level (at most side / 2 + 1 per axis for side cells), a bit
// per shift.
class ShiftedBoxes {
 public:
  explicit ShiftedBoxes(std::uint32_t side) : marks_(Cube((side >> 1) + 1), 0) {}

  /// The fewest boxes that `cells` (indices below `side` per axis, repeats allowed) occupy on
  /// one of the shifted grids; `cells` becomes the distinct boxes of the unshifted grid.
  std::size_t Fewest(std::vector<Cell>& cells, std::uint32_t side) {
    const std::uint32_t n = (side >> 1) + 1;
    const bool clear_all = Cube(n) <= 64 * cells.size();  // else box by box, as marked
    if (!clear_all) marked_ = cells;
    std::array<std::size_t, 8> count{};
    std::size_t kept = 0;
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const auto [lo, hi] = BoxesOf(cells[j]);
      for (unsigned s = 0; s < 8; ++s) {
        std::uint8_t& m = marks_[Index(s, lo, hi, n)];
        const unsigned fresh = ((m >> s) & 1u) ^ 1u;
        count[s] += fresh;
        m = static_cast<std::uint8_t>(m | (1u << s));
        if (s == 0 && fresh != 0) cells[kept++] = lo;
      }
    }
    cells.resize(kept);
    if (clear_all) {
      std::fill_n(marks_.begin(), Cube(n), std::uint8_t{0});
    } else {
      for (const Cell& u : marked_) {
        const auto [lo, hi] = BoxesOf(u);
        for (unsigned s = 0; s < 8; ++s) marks_[Index(s, lo, hi, n)] = 0;
      }
    }
    return *std::min_element(count.begin(), count.end());
  }

 private:
  static std::size_t Cube(std::uint32_t n) { return std::size_t{n} * n * n; }
  // A cell's box on the unshifted grid and on the grid shifted along every axis.
  static std::pair<Cell, Cell> BoxesOf(const Cell& u) {
    return {{u[0] >> 1, u[1] >> 1, u[2] >> 1}, {(u[0] + 1) >> 1, (u[1] + 1) >> 1, (u[2] + 1) >> 1}};
  }
  // The box of shift s (bit a: shifted along axis a) of a cell whose unshifted and shifted boxes
  // are lo and hi.
  static std::size_t Index(unsigned s, const Cell& lo, const Cell& hi, std::uint32_t n) {
    const std::size_t x = (s & 1u) != 0 ? hi[0] : lo[0];
    const std::size_t y = (s & 2u) != 0 ? hi[1] : lo[1];
    const std::size_t z = (s & 4u) != 0 ? hi[2] : lo[2];
    return (x * n + y) * n + z;
  }
  std::vector<std::uint8_t> marks_;
  std::vector<Cell> marked_;
};

}  // namespace

int FractalLevels(const FractalParams& p) {
  p.Validate();
  int levels = 0;
  while (p.finest_box * std::ldexp(1.0f, levels + 1) <= 2.0f * p.radius * (1.0f + 1e-6f)) ++levels;
  if (levels > 6) {
    throw PlannerInputError("fractal radius " + std::to_string(p.radius) +
                            " m is over 64 finest boxes (" + std::to_string(p.finest_box) +
                            " m); use a coarser finest box");
  }
  return std::max(levels, 2);
}

std::vector<float> BoxCountingDimension(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<std::size_t>& queries,
                                        const FractalParams& params) {
  std::vector<Eigen::Vector3f> centres;
  centres.reserve(queries.size());
  for (const std::size_t q : queries) {
    if (q >= points.size()) {
      throw PlannerInputError("box counting: query " + std::to_string(q) + " is not one of the " +
                              std::to_string(points.size()) + " points");
    }
    centres.push_back(points[q]);
  }
  return BoxCountingDimensionAt(points, centres, params);
}

std::vector<float> BoxCountingDimensionAt(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<Eigen::Vector3f>& centres,
                                          const FractalParams& params, core::ThreadPool* pool) {
  const int levels = FractalLevels(params);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw PlannerInputError("box counting: point " + std::to_string(i) +
                              " is not finite; drop NaN and infinite points first");
    }
  }
  const float half = 0.5f * params.finest_box * std::ldexp(1.0f, levels);  // cube half-side
  // x = log(1 / eps_k) is the same ladder for every point: precompute its mean and spread.
  std::vector<double> x(levels);
  for (int k = 0; k < levels; ++k) x[k] = -std::log(params.finest_box * std::ldexp(1.0, k));
  const double x_mean = std::accumulate(x.begin(), x.end(), 0.0) / levels;
  double x_var = 0.0;
  for (const double v : x) x_var += (v - x_mean) * (v - x_mean);

  std::vector<float> result(centres.size(), 0.0f);
  // Each cube's points, within its circumscribed sphere (a strict test on the squared distance,
  // summed axis by axis) and then inside the cube.
  const CubeBuckets buckets(points, 0.5f * half);
  const float sphere = half * std::sqrt(3.0f);
  const float sphere2 = sphere * sphere;
  // How far from a centre its cube's cells are read: the half side and a margin for rounding.
  const Eigen::Vector3f reach = Eigen::Vector3f::Constant(1.02f * half);
  // Neighbours' cells on a grid of half the finest box, so that every level can also be counted
  // on a grid shifted by half its box along any axis.
  const float cell = 0.5f * params.finest_box;
  const std::uint32_t side = 1u << (levels + 1);
  // Contiguous blocks of centres, one scratch grid per block.
  core::ParallelForBlocks(pool, centres.size(), 64, [&](std::size_t begin, std::size_t end) {
    ShiftedBoxes boxes(side);
    std::vector<Cell> cells;
    for (std::size_t q = begin; q < end; ++q) {
      const Eigen::Vector3f centre = centres[q];
      const Eigen::Vector3f corner = centre.array() - half;
      cells.clear();
      buckets.ForEachIn(centre - reach, centre + reach, [&](std::uint32_t i) {
        float d2 = 0.0f;
        for (int a = 0; a < 3; ++a) {
          const float d = centre[a] - points[i][a];
          d2 += d * d;
        }
        if (!(d2 < sphere2)) return;
        const Eigen::Vector3f local = (points[i] - corner) / cell;
        if ((local.array() < 0.0f).any()) return;
        const Cell c = {static_cast<std::uint32_t>(local.x()),
                        static_cast<std::uint32_t>(local.y()),
                        static_cast<std::uint32_t>(local.z())};
        if (c[0] < side && c[1] < side && c[2] < side) cells.push_back(c);
      });
      if (cells.size() < 2) continue;
      // C(P, eps_k): the fewest occupied boxes over the 8 grids shifted by 0 or half a box per
      // axis. A surface lying on a box boundary would otherwise count twice at the fine levels
      // where noise spreads it over both sides, and bias the slope low. With u = c >> k a cell's
      // index at level k's half box, its level-k box is u >> 1 unshifted and (u + 1) >> 1
      // shifted; the unshifted boxes are the next level's cells, so each level counts over the
      // distinct cells of the level before, halved.
      std::vector<double> y(levels);
      double y_mean = 0.0;
      for (int k = 0; k < levels; ++k) {
        y[k] = std::log(static_cast<double>(boxes.Fewest(cells, side >> k)));
        y_mean += y[k] / levels;
      }
      double cov = 0.0;
      for (int k = 0; k < levels; ++k) cov += (x[k] - x_mean) * (y[k] - y_mean);
      result[q] = static_cast<float>(cov / x_var);
    }
  });
  return result;
}

std::vector<float> BoxCountingDimension(const std::vector<Eigen::Vector3f>& points,
                                        const FractalParams& params) {
  std::vector<std::size_t> all(points.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return BoxCountingDimension(points, all, params);
}

}  // namespace autoscan::planner

#include "autoscan/planner/ground.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/planner_error.h"
#include "buckets.h"
#include "square_minimum.h"

namespace autoscan::planner {

namespace {

using Flags = std::vector<std::uint8_t>;  // per point; bytes, so threads can set their own

// Points (or cells) per block shared among the threads.
constexpr std::size_t kBlock = 4096;

constexpr float kInf = std::numeric_limits<float>::infinity();

// The cells within `reach` cells of a cell, by the least distance between a point of that cell
// and one of the other (`gap`, a hair less so that rounding cannot make a real distance
// smaller), nearest first.
struct ConeOffset {
  int dx, dy;
  float gap;
};
std::vector<ConeOffset> ConeOffsets(int reach, float size) {
  std::vector<ConeOffset> offsets;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const float gx = static_cast<float>(std::max(0, std::abs(dx) - 1));
      const float gy = static_cast<float>(std::max(0, std::abs(dy) - 1));
      offsets.push_back({dx, dy, size * std::hypot(gx, gy) * (1.0f - 1e-5f)});
    }
  }
  std::stable_sort(offsets.begin(), offsets.end(),
                   [](const ConeOffset& a, const ConeOffset& b) { return a.gap < b.gap; });
  return offsets;
}

// Each cell's lowest return's height, infinite where the cell is empty.
std::vector<float> Heights(const std::vector<Eigen::Vector3f>& lowest) {
  std::vector<float> z(lowest.size());
  for (std::size_t k = 0; k < lowest.size(); ++k) z[k] = lowest[k].z();
  return z;
}

// The slope envelope at `at` (a point of cell (cx, cy)): the least (lowest return + slope x
// horizontal distance) over the cells of `lowest` (an nx x ny grid of each cell's lowest return,
// z infinite where empty) among `offsets` and within `radius` metres of `at`; infinite when there
// is none. `floor` is the least lowest return over the offsets' square: once floor + slope x gap
// reaches the least found, no farther cell can give less, and the scan stops.
float EnvelopeAt(const std::vector<Eigen::Vector3f>& lowest, int nx, int ny, int cx, int cy,
                 const std::vector<ConeOffset>& offsets, float floor, float radius, float slope,
                 const Eigen::Vector3f& at) {
  float e = std::numeric_limits<float>::infinity();
  for (const ConeOffset& o : offsets) {
    if (floor + slope * o.gap >= e) break;
    const int x = cx + o.dx, y = cy + o.dy;
    if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
    const Eigen::Vector3f& l = lowest[static_cast<std::size_t>(y) * nx + x];
    if (l.z() == std::numeric_limits<float>::infinity()) continue;
    const float d = (l.head<2>() - at.head<2>()).norm();
    if (d <= radius) e = std::min(e, l.z() + slope * d);
  }
  return e;
}

// Each point's column (square cells of `cell` metres) and, per column c, the heights of its
// points in zs[start[c], start[c + 1]) (in point order) and the highest of them.
struct Columns {
  std::vector<std::uint32_t> of;     // per point
  std::vector<std::uint32_t> start;  // per column, and one past the last
  std::vector<float> zs;
  std::vector<float> highest;  // per column
};

Columns GroupIntoColumns(const std::vector<Eigen::Vector3f>& points, float cell,
                         const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) {
  Columns out;
  out.zs.resize(points.size());
  detail::Buckets columns = detail::GroupByColumn(points, cell, lo, hi);
  for (std::size_t n = 0; n < points.size(); ++n) out.zs[n] = points[columns.order[n]].z();
  out.of = std::move(columns.of);
  out.start = std::move(columns.start);
  out.highest.assign(out.start.size() - 1, -kInf);
  for (std::size_t c = 0; c + 1 < out.start.size(); ++c) {
    for (std::uint32_t n = out.start[c]; n < out.start[c + 1]; ++n) {
      out.highest[c] = std::max(out.highest[c], out.zs[n]);
    }
  }
  return out;
}

// The grid of the split: cells of `cell` over the points' horizontal bounds.
struct Grid {
  Eigen::Vector2f lo, hi;
  int nx = 0, ny = 0;
  float cell = 0.0f;
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  std::size_t CellOf(const Eigen::Vector3f& q) const {
    const int cx = std::min(nx - 1, static_cast<int>((q.x() - lo.x()) / cell));
    const int cy = std::min(ny - 1, static_cast<int>((q.y() - lo.y()) / cell));
    return static_cast<std::size_t>(cy) * nx + cx;
  }
};

// Cells of `cell` over [lo, hi].
Grid GridOver(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi, float cell) {
  Grid g;
  g.cell = cell;
  g.lo = lo;
  g.hi = hi;
  g.nx = static_cast<int>((hi.x() - lo.x()) / cell) + 1;
  g.ny = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
  return g;
}

Grid GridOver(const std::vector<Eigen::Vector3f>& points, float cell) {
  Eigen::Vector2f lo(std::numeric_limits<float>::max(), std::numeric_limits<float>::max());
  Eigen::Vector2f hi = -lo;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw PlannerInputError("ground split: point " + std::to_string(i) +
                              " is not finite; drop NaN points first");
    }
    lo = lo.cwiseMin(points[i].head<2>());
    hi = hi.cwiseMax(points[i].head<2>());
  }
  return GridOver(lo, hi, cell);
}

// Each point's cell of g.
std::vector<std::size_t> CellsOf(const std::vector<Eigen::Vector3f>& points, const Grid& g) {
  std::vector<std::size_t> cells(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) cells[i] = g.CellOf(points[i]);
  return cells;
}

// A flat roof wider than twice the window has nothing lower within the window of its middle, so
// the envelope takes it for ground. A coarse grid (cells of `window`, each keeping its lowest
// return) carries the envelope out to wide_window: a ground cell whose lowest return stands
// higher above a coarse cell's lowest than the slope allows over their distance is not ground,
// nor are its points. Per fine cell (its lowest return stands for it), a bound that can only keep
// more points as ground than a per-point test would. The fine cells are the split's grid g, each
// point's in cell_of.
void RejectWideRoofs(const std::vector<Eigen::Vector3f>& points, const Grid& g,
                     const std::vector<std::size_t>& cell_of, const GroundParams& p, float slope,
                     core::ThreadPool* pool, Flags& ground) {
  const Grid wide = GridOver(g.lo, g.hi, p.window);
  std::vector<Eigen::Vector3f> fine(g.size(), Eigen::Vector3f(0, 0, kInf));
  std::vector<Eigen::Vector3f> coarse(wide.size(), Eigen::Vector3f(0, 0, kInf));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& q = points[i];
    Eigen::Vector3f& c = coarse[wide.CellOf(q)];
    if (q.z() < c.z()) c = q;
    if (!ground[i]) continue;
    Eigen::Vector3f& f = fine[cell_of[i]];
    if (q.z() < f.z()) f = q;
  }
  const int reach = static_cast<int>(std::ceil(p.wide_window / p.window));
  const std::vector<ConeOffset> offsets = ConeOffsets(reach, p.window);
  const std::vector<float> floor = detail::SquareMinimum(Heights(coarse), wide.nx, wide.ny, reach);
  std::vector<float> allowed(fine.size(), kInf);  // highest ground at each fine cell's lowest
  core::ParallelForBlocks(pool, fine.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const Eigen::Vector3f& f = fine[k];
      if (f.z() == kInf) continue;
      const std::size_t b = wide.CellOf(f);
      const int bx = static_cast<int>(b % wide.nx), by = static_cast<int>(b / wide.nx);
      allowed[k] =
          EnvelopeAt(coarse, wide.nx, wide.ny, bx, by, offsets, floor[b], p.wide_window, slope, f);
    }
  });
  // A point within tolerance of its cell's allowed height keeps it whatever the distance adds
  // (rounding is monotone, and the slope's reach is never negative): no root for it.
  core::ParallelForBlocks(pool, points.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!ground[i]) continue;
      const Eigen::Vector3f& q = points[i];
      const std::size_t k = cell_of[i];
      if (q.z() <= allowed[k] + p.tolerance) continue;
      const float reach_up = slope * (q.head<2>() - fine[k].head<2>()).norm();
      if (q.z() > allowed[k] + reach_up + p.tolerance) ground[i] = 0;
    }
  });
}

// Each cell's lowest return (with where it is) and its highest return's height.
struct CellExtremes {
  std::vector<Eigen::Vector3f> lowest;  // z = inf for an empty cell
  std::vector<float> highest;
};

CellExtremes ExtremesPerCell(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<std::size_t>& cell_of, const Grid& g) {
  CellExtremes e;
  e.lowest.assign(g.size(), Eigen::Vector3f(0.0f, 0.0f, kInf));
  e.highest.assign(g.size(), -kInf);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& q = points[i];
    const std::size_t c = cell_of[i];
    Eigen::Vector3f& l = e.lowest[c];
    if (q.z() < l.z()) l = q;
    e.highest[c] = std::max(e.highest[c], q.z());
  }
  return e;
}

// The envelope at each cell's lowest return: the least (lowest return + slope x distance) over
// the cells within the window. The cell itself is among them (at distance 0): e <= its lowest.
std::vector<float> Envelopes(const std::vector<Eigen::Vector3f>& lowest, const Grid& g,
                             const GroundParams& p, float slope, core::ThreadPool* pool) {
  const int reach = static_cast<int>(std::ceil(p.window / p.cell));
  const std::vector<ConeOffset> offsets = ConeOffsets(reach, p.cell);
  const std::vector<float> floor = detail::SquareMinimum(Heights(lowest), g.nx, g.ny, reach);
  std::vector<float> envelope(lowest.size(), kInf);
  core::ParallelFor(pool, g.ny, [&](int cy) {
    for (int cx = 0; cx < g.nx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * g.nx + cx;
      if (lowest[c].z() == kInf) continue;
      envelope[c] =
          EnvelopeAt(lowest, g.nx, g.ny, cx, cy, offsets, floor[c], p.window, slope, lowest[c]);
    }
  });
  return envelope;
}

// A local ground plane z = a + b (x - x0) + c (y - y0) around a cell.
struct Plane {
  bool valid = false;
  Eigen::Vector3f coeff = Eigen::Vector3f::Zero();
  Eigen::Vector2f origin = Eigen::Vector2f::Zero();
};

// Cells whose lowest return lies on the envelope are ground cells. Around each cell, a plane
// through the lowest returns of the ground cells among it and its 8 neighbours gives the local
// ground height, so that the lower part of a wall is not ground merely because the slope
// allowance reaches it; with fewer than 3 ground cells around, the envelope alone decides. A
// ground cell also has to be flat inside: all its returns within 2 x tolerance (plus what the
// steepest ground rises across a cell) of its lowest, so that cells holding a wall or a trunk do
// not shape the plane.
std::vector<Plane> LocalPlanes(const CellExtremes& cells, const std::vector<float>& envelope,
                               const Grid& g, const GroundParams& p, float slope,
                               core::ThreadPool* pool) {
  const std::vector<Eigen::Vector3f>& lowest = cells.lowest;
  const float flat = 2.0f * p.tolerance + slope * p.cell * std::numbers::sqrt2_v<float>;
  auto on_envelope = [&](std::size_t k) {
    return lowest[k].z() != kInf && lowest[k].z() <= envelope[k] + p.tolerance &&
           cells.highest[k] - lowest[k].z() <= flat;
  };
  std::vector<Plane> planes(lowest.size());
  core::ParallelFor(pool, g.ny, [&](int cy) {
    for (int cx = 0; cx < g.nx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * g.nx + cx;
      if (lowest[c].z() == kInf) continue;
      Plane& plane = planes[c];
      plane.origin = lowest[c].head<2>();
      Eigen::Matrix3f A = Eigen::Matrix3f::Zero();
      Eigen::Vector3f b = Eigen::Vector3f::Zero();
      int n = 0;
      for (int y = std::max(0, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y) {
        for (int x = std::max(0, cx - 1); x <= std::min(g.nx - 1, cx + 1); ++x) {
          const std::size_t k = static_cast<std::size_t>(y) * g.nx + x;
          if (!on_envelope(k)) continue;
          const Eigen::Vector3f row(1.0f, lowest[k].x() - plane.origin.x(),
                                    lowest[k].y() - plane.origin.y());
          A += row * row.transpose();
          b += row * lowest[k].z();
          ++n;
        }
      }
      if (n < 3) continue;
      const Eigen::LDLT<Eigen::Matrix3f> solve(A);
      const Eigen::Vector3f coeff = solve.solve(b);
      // A plane steeper than max_slope (or degenerate, e.g. collinear cells) is not trusted.
      if (coeff.allFinite() && coeff.tail<2>().norm() <= slope) {
        plane.coeff = coeff;
        plane.valid = true;
      }
    }
  });
  return planes;
}

// A point is ground when it lies within tolerance above the envelope at it (over its own and the
// 8 neighbouring cells' lowest returns) and above its cell's plane. Rounding is monotone, so the
// least term plus the tolerance is the least of each term plus it: the point has to lie within
// tolerance of every term, and a neighbour's envelope (a term's lower bound) clears it without
// the distance when the point is within tolerance of that envelope already; within tolerance of
// the least envelope of the 9 cells, it clears them all at once.
void SplitPoints(const std::vector<Eigen::Vector3f>& points,
                 const std::vector<std::size_t>& cell_of, const Grid& g,
                 const std::vector<Eigen::Vector3f>& lowest, const std::vector<float>& envelope,
                 const std::vector<Plane>& planes, const GroundParams& p, float slope,
                 core::ThreadPool* pool, Flags& ground) {
  const auto within = [&](const Eigen::Vector3f& q, float term) {
    return q.z() <= term + p.tolerance;
  };
  const std::vector<float> least = detail::SquareMinimum(envelope, g.nx, g.ny, 1);
  const auto split = [&](std::size_t i) {
    const Eigen::Vector3f& q = points[i];
    const std::size_t c = cell_of[i];
    const Plane& plane = planes[c];
    if (plane.valid) {
      const Eigen::Vector2f d = q.head<2>() - plane.origin;
      if (!within(q, plane.coeff.x() + plane.coeff.y() * d.x() + plane.coeff.z() * d.y())) return;
    }
    if (within(q, least[c])) {
      ground[i] = 1;
      return;
    }
    const int cx = static_cast<int>(c % g.nx), cy = static_cast<int>(c / g.nx);
    for (int y = std::max(0, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(g.nx - 1, cx + 1); ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * g.nx + x;
        if (envelope[k] == kInf || within(q, envelope[k])) continue;
        if (!within(q, envelope[k] + slope * (lowest[k].head<2>() - q.head<2>()).norm())) return;
      }
    }
    ground[i] = 1;
  };
  core::ParallelForBlocks(pool, points.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) split(i);
  });
}

// The foot of a wall or a trunk lies as low as the ground beside it; what gives it away is the
// structure standing on it. A ground point with returns in its fine column (column_cell wide)
// between column_height and 1 m above it is taken as obstacle; a canopy higher up is not. A
// ground point scans its column's heights only where the column's highest return stands above
// its band's floor (in the others none can lie in the band), and scans them in sequence: a
// column holds a few dozen returns and a few ground points, fewer comparisons than sorting it
// for a binary search (valley: the test 2.1 -> 1.2 ms).
void RejectColumnFeet(const std::vector<Eigen::Vector3f>& points, const GroundParams& p,
                      const Grid& g, core::ThreadPool* pool, Flags& ground) {
  const Columns columns = GroupIntoColumns(points, p.column_cell, g.lo, g.hi);
  core::ParallelForBlocks(pool, points.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint32_t c = columns.of[i];
      const float band = points[i].z() + p.column_height, top = points[i].z() + 1.0f;
      if (!ground[i] || !(columns.highest[c] > band)) continue;
      bool in_band = false;
      for (std::uint32_t n = columns.start[c]; n < columns.start[c + 1]; ++n) {
        in_band |= columns.zs[n] > band && columns.zs[n] <= top;
      }
      if (in_band) ground[i] = 0;
    }
  });
}

}  // namespace

std::vector<bool> SegmentGround(const std::vector<Eigen::Vector3f>& points, const GroundParams& p,
                                core::ThreadPool* pool) {
  p.Validate();
  if (points.empty()) return {};
  Flags ground(points.size(), 0);
  const Grid grid = GridOver(points, p.cell);
  const std::vector<std::size_t> cell_of = CellsOf(points, grid);
  const CellExtremes cells = ExtremesPerCell(points, cell_of, grid);
  const float slope = std::tan(p.max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  const std::vector<float> envelope = Envelopes(cells.lowest, grid, p, slope, pool);
  const std::vector<Plane> planes = LocalPlanes(cells, envelope, grid, p, slope, pool);
  SplitPoints(points, cell_of, grid, cells.lowest, envelope, planes, p, slope, pool, ground);
  if (p.wide_window > p.window) {
    RejectWideRoofs(points, grid, cell_of, p, slope, pool, ground);
  }
  if (p.column_cell > 0.0f) RejectColumnFeet(points, p, grid, pool, ground);
  return std::vector<bool>(ground.begin(), ground.end());
}

}  // namespace autoscan::planner

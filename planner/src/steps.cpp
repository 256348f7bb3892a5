#include "autoscan/planner/steps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "autoscan/core/thread_pool.h"
#include "buckets.h"
#include "moments.h"
#include "square_minimum.h"

namespace autoscan::planner {
namespace {

using detail::Moments;

constexpr std::size_t kMinNeighbours = 6;  // fewer: no plane worth fitting, no step called
constexpr float kOwnShare = 0.25f;         // of the spread, the point's own residual at least
constexpr std::size_t kBlock = 256;        // cells

// Ground points by square cells of `cell` metres, each cell's coordinates contiguous and in index
// order (the neighbour scan reads them in sequence rather than gathering them from the map).
class StepCells {
 public:
  StepCells(const std::vector<Eigen::Vector3f>& points, const std::vector<bool>& ground, float cell)
      : inv_(1.0f / cell) {
    std::vector<std::uint32_t> members;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (ground[i]) members.push_back(static_cast<std::uint32_t>(i));
    }
    if (members.empty()) return;
    std::vector<std::pair<std::int64_t, std::int64_t>> cell_of(members.size());
    for (std::size_t k = 0; k < members.size(); ++k) cell_of[k] = CellOf(points[members[k]]);
    lo_ = hi_ = cell_of.front();
    for (const auto& c : cell_of) {
      lo_ = {std::min(lo_.first, c.first), std::min(lo_.second, c.second)};
      hi_ = {std::max(hi_.first, c.first), std::max(hi_.second, c.second)};
    }
    nx_ = hi_.first - lo_.first + 1;
    const std::int64_t ny = hi_.second - lo_.second + 1;
    dense_ = nx_ * ny <= kMostDenseCells ? static_cast<std::uint64_t>(nx_ * ny) : 0;
    std::vector<std::uint64_t> keys(members.size());
    for (std::size_t k = 0; k < members.size(); ++k) keys[k] = Key(cell_of[k]);
    buckets_ = detail::GroupByKey(keys, dense_);
    xyz_.resize(members.size());
    members_.resize(members.size());
    for (std::size_t k = 0; k < members.size(); ++k) {
      members_[k] = members[buckets_.order[k]];
      xyz_[k] = points[members_[k]];
    }
    if (dense_ > 0) occupied_of_.assign(buckets_.start.size() - 1, 0);
    std::size_t occupied = 0;
    for (std::size_t g = 0; g + 1 < buckets_.start.size(); ++g) {
      occupied += buckets_.start[g] != buckets_.start[g + 1];
    }
    occupied_.reserve(occupied);
    extents_.reserve(occupied);
    for (std::size_t g = 0; g + 1 < buckets_.start.size(); ++g) {
      if (buckets_.start[g] == buckets_.start[g + 1]) continue;
      if (dense_ > 0) occupied_of_[g] = static_cast<std::uint32_t>(occupied_.size());
      occupied_.push_back(g);
      Extent e{xyz_[buckets_.start[g]], xyz_[buckets_.start[g]], {}};
      e.moments.ref = xyz_[buckets_.start[g]].cast<double>();
      for (std::uint32_t j = buckets_.start[g]; j < buckets_.start[g + 1]; ++j) {
        e.lo = e.lo.cwiseMin(xyz_[j]);
        e.hi = e.hi.cwiseMax(xyz_[j]);
        e.moments.Add(xyz_[j]);
      }
      extents_.push_back(e);
    }
  }
  /// The least and greatest coordinates of a cell's points, and their raw moments about the
  /// cell's first point.
  struct Extent {
    Eigen::Vector3f lo, hi;
    Moments moments;
  };
  /// A cell's points, [first, last) of xyz(), and their extent (null when it has none).
  struct Span {
    std::uint32_t first = 0, last = 0;
    const Extent* extent = nullptr;
  };
  std::pair<std::int64_t, std::int64_t> CellOf(const Eigen::Vector3f& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() * inv_)),
            static_cast<std::int64_t>(std::floor(p.y() * inv_))};
  }
  // Cell (cx, cy)'s points; empty when it has none.
  Span SpanOf(std::int64_t cx, std::int64_t cy) const {
    if (xyz_.empty() || cx < lo_.first || cx > hi_.first || cy < lo_.second || cy > hi_.second) {
      return {};
    }
    const long found = buckets_.Find(Key({cx, cy}));
    if (found < 0) return {};
    const auto g = static_cast<std::size_t>(found);
    if (buckets_.start[g] == buckets_.start[g + 1]) return {};
    // Sparse groups are the occupied cells themselves.
    return {buckets_.start[g], buckets_.start[g + 1], &extents_[dense_ > 0 ? occupied_of_[g] : g]};
  }
  const std::vector<Eigen::Vector3f>& xyz() const { return xyz_; }
  /// Per entry of xyz(), the index of its point.
  const std::vector<std::uint32_t>& members() const { return members_; }
  /// The cells that hold points, in key order.
  std::size_t size() const { return occupied_.size(); }
  std::pair<std::int64_t, std::int64_t> CellAt(std::size_t k) const {
    const std::uint64_t key = dense_ > 0 ? occupied_[k] : buckets_.keys[occupied_[k]];
    const auto x = dense_ > 0 ? key % static_cast<std::uint64_t>(nx_) : key & 0xffffffffu;
    const auto y = dense_ > 0 ? key / static_cast<std::uint64_t>(nx_) : key >> 32;
    return {lo_.first + static_cast<std::int64_t>(x), lo_.second + static_cast<std::int64_t>(y)};
  }
  std::pair<std::uint32_t, std::uint32_t> RangeAt(std::size_t k) const {
    return {buckets_.start[occupied_[k]], buckets_.start[occupied_[k] + 1]};
  }

 private:
  static constexpr std::int64_t kMostDenseCells = 1 << 22;
  std::uint64_t Key(std::pair<std::int64_t, std::int64_t> c) const {
    const auto x = static_cast<std::uint64_t>(c.first - lo_.first);
    const auto y = static_cast<std::uint64_t>(c.second - lo_.second);
    return dense_ > 0 ? y * static_cast<std::uint64_t>(nx_) + x : (y << 32) | x;
  }
  float inv_;
  std::pair<std::int64_t, std::int64_t> lo_{0, 0}, hi_{0, 0};
  std::int64_t nx_ = 0;
  std::uint64_t dense_ = 0;
  detail::Buckets buckets_;
  std::vector<Eigen::Vector3f> xyz_;        // by cell, in index order within each
  std::vector<std::uint32_t> members_;      // the point of each entry of xyz_
  std::vector<std::size_t> occupied_;       // groups of buckets_ that hold points
  std::vector<std::uint32_t> occupied_of_;  // dense: per group, its index in occupied_
  std::vector<Extent> extents_;             // per occupied cell
};

// A plane z = a (x - mx) + b (y - my) + mz fitted by least squares to points, in double about a
// point o; the spread of its residuals over the points.
struct StepPlane {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  double mx = 0, my = 0, mz = 0, a = 0, b = 0;
  double lo = 0, hi = 0;
  double Residual(const Eigen::Vector3f& q) const {
    return (q.z() - o.z() - mz) - a * (q.x() - o.x() - mx) - b * (q.y() - o.y() - my);
  }
};

// The cells of a neighbourhood: offsets (in cells of radius / 2) whose centres lie within the
// radius of the centre cell's.
constexpr std::array<std::pair<int, int>, 13> kAround = {{{0, 0},
                                                          {-1, 0},
                                                          {1, 0},
                                                          {0, -1},
                                                          {0, 1},
                                                          {-1, -1},
                                                          {-1, 1},
                                                          {1, -1},
                                                          {1, 1},
                                                          {-2, 0},
                                                          {2, 0},
                                                          {0, -2},
                                                          {0, 2}}};

// The points of the cells of kAround around cell (cx, cy), looked up once for the fit and the
// spread.
using AroundSpans = std::array<StepCells::Span, kAround.size()>;
AroundSpans SpansAround(const StepCells& cells, std::int64_t cx, std::int64_t cy) {
  AroundSpans spans;
  for (std::size_t k = 0; k < kAround.size(); ++k) {
    spans[k] = cells.SpanOf(cx + kAround[k].first, cy + kAround[k].second);
  }
  return spans;
}

template <typename EachPoint>
void ForAround(const StepCells& cells, const AroundSpans& spans, EachPoint&& each) {
  const std::vector<Eigen::Vector3f>& xyz = cells.xyz();
  for (const StepCells::Span& s : spans) {
    for (std::uint32_t j = s.first; j < s.last; ++j) each(xyz[j]);
  }
}

// The least-squares plane of points with raw moments m about plane.o: their mean (mx, my, mz
// from o) and the slopes a and b, left 0 where the points are (nearly) collinear. Returns how
// well the slopes are conditioned: the determinant over the squared trace of the points'
// horizontal scatter, at most 1/4.
double SolvePlane(const Moments& m, StepPlane& plane) {
  const double count = m.n;
  plane.mx = m.x / count;
  plane.my = m.y / count;
  plane.mz = m.z / count;
  const double sxx = m.xx - count * plane.mx * plane.mx;
  const double sxy = m.xy - count * plane.mx * plane.my;
  const double syy = m.yy - count * plane.my * plane.my;
  const double sxz = m.xz - count * plane.mx * plane.mz;
  const double syz = m.yz - count * plane.my * plane.mz;
  const double det = sxx * syy - sxy * sxy;
  if (det > 1e-12 * (sxx + syy) * (sxx + syy)) {
    plane.a = (sxz * syy - syz * sxy) / det;
    plane.b = (syz * sxx - sxz * sxy) / det;
  }
  const double trace2 = (sxx + syy) * (sxx + syy);
  return trace2 > 0.0 ? det / trace2 : 0.0;
}

// The plane of the ground of `spans`, about o; false when they hold too few points to fit one.
bool FitPlane(const StepCells& cells, const AroundSpans& spans, const Eigen::Vector3f& o,
              StepPlane& plane) {
  plane.o = o.cast<double>();
  // Raw moments about o (within a metre of it, so the central ones lose nothing to cancellation),
  // two at a time: each lane adds the same products in the same order as one sum on its own.
  using Pair = double __attribute__((vector_size(16)));
  std::size_t n = 0;
  Pair s_x_y = {0, 0}, s_xx_yy = {0, 0}, s_xz_yz = {0, 0}, s_z_xy = {0, 0};
  ForAround(cells, spans, [&](const Eigen::Vector3f& q) {
    const double x = q.x() - o.x(), y = q.y() - o.y(), z = q.z() - o.z();
    const Pair xy = {x, y};
    s_x_y += xy;
    s_xx_yy += xy * xy;
    s_xz_yz += xy * z;
    s_z_xy += Pair{z, x * y};
    ++n;
  });
  Moments m;
  m.n = static_cast<double>(n);
  m.x = s_x_y[0];
  m.y = s_x_y[1];
  m.z = s_z_xy[0];
  m.xx = s_xx_yy[0];
  m.xy = s_z_xy[1];
  m.yy = s_xx_yy[1];
  m.xz = s_xz_yz[0];
  m.yz = s_xz_yz[1];
  if (n < kMinNeighbours) return false;
  SolvePlane(m, plane);
  return true;
}

// Whether the cells' extents alone keep the spread of the plane's residuals within `most`. The
// plane is linear, so over a cell a residual lies between the extent's corners' bounds; the
// spread of all is at most that of the cells' bounds. The bound is taken 1e-9 m wider, far above
// the double rounding of residuals of points within metres of o, so that it never passes where
// the residuals computed point by point would spread wider.
bool SpreadBoundedBy(const AroundSpans& spans, const StepPlane& plane, double most) {
  double highest = -std::numeric_limits<double>::infinity();
  double lowest = std::numeric_limits<double>::infinity();
  for (const StepCells::Span& s : spans) {
    if (s.extent == nullptr) continue;
    const Eigen::Vector3d lo = s.extent->lo.cast<double>() - plane.o;
    const Eigen::Vector3d hi = s.extent->hi.cast<double>() - plane.o;
    const double ax_lo = plane.a * lo.x(), ax_hi = plane.a * hi.x();
    const double by_lo = plane.b * lo.y(), by_hi = plane.b * hi.y();
    highest = std::max(highest, hi.z() - std::min(ax_lo, ax_hi) - std::min(by_lo, by_hi));
    lowest = std::min(lowest, lo.z() - std::max(ax_lo, ax_hi) - std::max(by_lo, by_hi));
  }
  return highest - lowest + 1e-9 <= most;
}

// Whether the spans hold too few points for a plane, or the plane of their cells' moments
// (summed cell by cell, moved to o) keeps its spread within `most` by the cells' extents alone,
// with a micrometre to spare. That plane's slopes differ from the point-by-point fit's only by
// the rounding of sums in another order: for the few hundred points within a metre of o, some
// 1e-13 relative, at most a thousand times that where the slopes are conditioned as asked. So
// the bound with the fit's own slopes passes too (a few nanometres off at most), and the fit is
// skipped: the same cells pass as before.
bool ClearlyNoStep(const AroundSpans& spans, const Eigen::Vector3f& o, double most) {
  constexpr double kWellConditioned = 1e-3;  // of at most 1/4: points spread in both directions
  constexpr double kSpare = 1e-6;            // m
  StepPlane plane;
  plane.o = o.cast<double>();
  Moments sum;
  sum.ref = plane.o;
  for (const StepCells::Span& s : spans) {
    if (s.extent != nullptr) sum.AddMoved(s.extent->moments);
  }
  if (sum.n < static_cast<double>(kMinNeighbours)) return true;
  return SolvePlane(sum, plane) > kWellConditioned && SpreadBoundedBy(spans, plane, most - kSpare);
}

// The residuals' least and greatest over the spans' points, into plane.lo and plane.hi (which
// start at 0).
void SpreadOf(const StepCells& cells, const AroundSpans& spans, StepPlane& plane) {
  ForAround(cells, spans, [&](const Eigen::Vector3f& q) {
    const double r = plane.Residual(q);
    plane.lo = std::min(plane.lo, r);
    plane.hi = std::max(plane.hi, r);
  });
}

}  // namespace

std::vector<bool> FindSteps(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<bool>& ground, float radius, float max_step,
                            core::ThreadPool* pool) {
  std::vector<bool> step(points.size(), false);
  // One plane per cell of radius / 2, over the cells within the radius (a disc of about the
  // radius around the cell's centre), judging every ground point of the cell.
  const float cell = 0.5f * radius;
  const StepCells cells(points, ground, cell);
  const std::vector<std::uint32_t>& members = cells.members();
  std::vector<std::uint8_t> flags(points.size(), 0);  // vector<bool> is not safe to share
  core::ParallelForBlocks(pool, cells.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    for (std::size_t g = begin; g < end; ++g) {
      const auto [cx, cy] = cells.CellAt(g);
      const auto [first, last] = cells.RangeAt(g);
      StepPlane plane;
      const Eigen::Vector3f o((static_cast<float>(cx) + 0.5f) * cell,
                              (static_cast<float>(cy) + 0.5f) * cell, cells.xyz()[first].z());
      const AroundSpans spans = SpansAround(cells, cx, cy);
      if (ClearlyNoStep(spans, o, max_step)) continue;
      if (!FitPlane(cells, spans, o, plane) || SpreadBoundedBy(spans, plane, max_step)) continue;
      SpreadOf(cells, spans, plane);
      const double spread = plane.hi - plane.lo;
      if (spread <= max_step) continue;
      for (std::uint32_t j = first; j < last; ++j) {
        if (std::abs(plane.Residual(cells.xyz()[j])) >= kOwnShare * spread) flags[members[j]] = 1;
      }
    }
  });
  for (std::size_t i = 0; i < points.size(); ++i) step[i] = flags[i] != 0;
  return step;
}

std::vector<bool> FindDrops(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<bool>& ground, float cell, float reach,
                            float max_step, float max_slope_deg) {
  std::vector<bool> drop(points.size(), false);
  // The lowest ground per cell, on a grid over the ground's extent.
  Eigen::Vector2f lo = Eigen::Vector2f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector2f hi = -lo;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ground[i]) continue;
    lo = lo.cwiseMin(points[i].head<2>());
    hi = hi.cwiseMax(points[i].head<2>());
  }
  if (lo.x() > hi.x()) return drop;
  const int nx = static_cast<int>((hi.x() - lo.x()) / cell) + 1;
  const int ny = static_cast<int>((hi.y() - lo.y()) / cell) + 1;
  const auto index = [&](const Eigen::Vector3f& p) {
    const int cx = std::min(nx - 1, static_cast<int>((p.x() - lo.x()) / cell));
    const int cy = std::min(ny - 1, static_cast<int>((p.y() - lo.y()) / cell));
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(nx) +
           static_cast<std::size_t>(cx);
  };
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> lowest(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), inf);
  std::vector<std::size_t> cell_of(points.size(), 0);  // each ground point's, worked out once
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ground[i]) continue;
    cell_of[i] = index(points[i]);
    lowest[cell_of[i]] = std::min(lowest[cell_of[i]], points[i].z());
  }
  // Per cell, the height above which its ground is on a rim: the least over the cells within
  // reach of (their lowest ground + what the robot could climb from there).
  const float climb = std::tan(max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  const int span = static_cast<int>(std::ceil(reach / cell));
  const float diagonal = cell * 1.41421356f;
  // The cells within reach, as offsets with what the robot could climb over their distance:
  // the same for every cell, so worked out once, and nearest first.
  struct Offset {
    int dx, dy;
    float climbable;
  };
  std::vector<Offset> within;
  for (int dy = -span; dy <= span; ++dy) {
    for (int dx = -span; dx <= span; ++dx) {
      const float d = cell * std::hypot(static_cast<float>(dx), static_cast<float>(dy));
      if (d <= reach) within.push_back({dx, dy, climb * (d + diagonal)});
    }
  }
  std::stable_sort(within.begin(), within.end(),
                   [](const Offset& a, const Offset& b) { return a.climbable < b.climbable; });
  // The lowest ground within the square of the reach around each cell: no offset can give less
  // than it + max_step + its own climbable, so the scan stops once that bound passes the least
  // found (the same least as a scan of every offset).
  const std::vector<float> floor_near = detail::SquareMinimum(lowest, nx, ny, span);
  std::vector<float> rim(lowest.size(), inf);
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * nx + cx;
      if (lowest[c] == inf) continue;
      const float floor_here = floor_near[c] + max_step;
      float least = inf;
      for (const Offset& o : within) {
        if (floor_here + o.climbable >= least) break;
        const int x = cx + o.dx, y = cy + o.dy;
        if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
        const float other = lowest[static_cast<std::size_t>(y) * nx + x];
        least = std::min(least, other + max_step + o.climbable);
      }
      rim[c] = least;
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ground[i]) drop[i] = points[i].z() > rim[cell_of[i]];
  }
  return drop;
}

}  // namespace autoscan::planner

#include "autoscan/planner/steps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "autoscan/core/thread_pool.h"
#include "buckets.h"

namespace autoscan::planner {
namespace {

constexpr std::size_t kMinNeighbours = 6;   // fewer: no plane worth fitting, no step called
constexpr std::size_t kMaxNeighbours = 64;  // more: every k-th, evenly through the cells
constexpr float kOwnShare = 0.25f;          // of the spread, the point's own residual at least
constexpr std::size_t kBlock = 1024;

}  // namespace

namespace {

// Ground points by square cells of the radius, each cell's coordinates contiguous and in index
// order (the neighbour scan reads them in sequence rather than gathering them from the map).
class StepCells {
 public:
  StepCells(const std::vector<Eigen::Vector3f>& points, const std::vector<bool>& ground,
            float radius)
      : inv_(1.0f / radius) {
    std::vector<std::uint32_t> members;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (ground[i]) members.push_back(static_cast<std::uint32_t>(i));
    }
    if (members.empty()) return;
    lo_ = hi_ = CellOf(points[members.front()]);
    for (const std::uint32_t i : members) {
      const auto c = CellOf(points[i]);
      lo_ = {std::min(lo_.first, c.first), std::min(lo_.second, c.second)};
      hi_ = {std::max(hi_.first, c.first), std::max(hi_.second, c.second)};
    }
    nx_ = hi_.first - lo_.first + 1;
    const std::int64_t ny = hi_.second - lo_.second + 1;
    dense_ = nx_ * ny <= kMostDenseCells ? static_cast<std::uint64_t>(nx_ * ny) : 0;
    std::vector<std::uint64_t> keys(members.size());
    for (std::size_t k = 0; k < members.size(); ++k) keys[k] = Key(CellOf(points[members[k]]));
    buckets_ = detail::GroupByKey(keys, dense_);
    xyz_.resize(members.size());
    for (std::size_t k = 0; k < members.size(); ++k) {
      xyz_[k] = points[members[buckets_.order[k]]];
    }
  }
  std::pair<std::int64_t, std::int64_t> CellOf(const Eigen::Vector3f& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x() * inv_)),
            static_cast<std::int64_t>(std::floor(p.y() * inv_))};
  }
  // The coordinates of cell (cx, cy)'s points, [first, last) of xyz(); empty when it has none.
  std::pair<std::uint32_t, std::uint32_t> Range(std::int64_t cx, std::int64_t cy) const {
    if (xyz_.empty() || cx < lo_.first || cx > hi_.first || cy < lo_.second || cy > hi_.second) {
      return {0, 0};
    }
    const long g = buckets_.Find(Key({cx, cy}));
    if (g < 0) return {0, 0};
    return {buckets_.start[static_cast<std::size_t>(g)],
            buckets_.start[static_cast<std::size_t>(g) + 1]};
  }
  const std::vector<Eigen::Vector3f>& xyz() const { return xyz_; }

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
  std::vector<Eigen::Vector3f> xyz_;  // by cell, in index order within each
};

}  // namespace

std::vector<bool> FindSteps(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<bool>& ground, float radius, float max_step,
                            core::ThreadPool* pool) {
  std::vector<bool> step(points.size(), false);
  // A point's neighbours lie in its 3 x 3 cells.
  const StepCells cells(points, ground, radius);
  const std::vector<Eigen::Vector3f>& xyz = cells.xyz();
  std::vector<std::uint8_t> flags(points.size(), 0);  // vector<bool> is not safe to share
  const float r2 = radius * radius;
  core::ParallelForBlocks(pool, points.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    std::vector<std::uint32_t> near;
    std::vector<Eigen::Vector3f> sample;
    for (std::size_t i = begin; i < end; ++i) {
      if (!ground[i]) continue;
      const Eigen::Vector3f& p = points[i];
      const auto [cx, cy] = cells.CellOf(p);
      // The 3 x 3 cells' points within the radius, in cell and index order; kept without a
      // branch (a point inside or outside the circle is a coin toss the predictor loses).
      std::array<std::pair<std::uint32_t, std::uint32_t>, 9> around{};
      std::size_t candidates = 0, listed = 0;
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          const auto range = cells.Range(cx + dx, cy + dy);
          if (range.first == range.second) continue;
          around[listed++] = range;
          candidates += range.second - range.first;
        }
      }
      near.resize(candidates);
      std::size_t kept = 0;
      for (std::size_t c = 0; c < listed; ++c) {
        for (std::uint32_t j = around[c].first; j < around[c].second; ++j) {
          near[kept] = j;
          kept += (xyz[j] - p).head<2>().squaredNorm() <= r2 ? 1 : 0;
        }
      }
      near.resize(kept);
      if (near.size() < kMinNeighbours) continue;
      const std::size_t stride = (near.size() + kMaxNeighbours - 1) / kMaxNeighbours;
      sample.clear();
      for (std::size_t k = 0; k < near.size(); k += stride) sample.push_back(xyz[near[k]]);
      // z = a (x - mx) + b (y - my) + mz by least squares, in double about the point.
      double mx = 0, my = 0, mz = 0;
      for (const Eigen::Vector3f& q : sample) {
        mx += q.x() - p.x();
        my += q.y() - p.y();
        mz += q.z() - p.z();
      }
      const double n = static_cast<double>(sample.size());
      mx /= n;
      my /= n;
      mz /= n;
      double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
      for (const Eigen::Vector3f& q : sample) {
        const double x = q.x() - p.x() - mx, y = q.y() - p.y() - my, z = q.z() - p.z() - mz;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
        sxz += x * z;
        syz += y * z;
      }
      const double det = sxx * syy - sxy * sxy;
      double a = 0, b = 0;
      if (det > 1e-12 * (sxx + syy) * (sxx + syy)) {
        a = (sxz * syy - syz * sxy) / det;
        b = (syz * sxx - sxz * sxy) / det;
      }
      const auto residual = [&](const Eigen::Vector3f& q) {
        return (q.z() - p.z() - mz) - a * (q.x() - p.x() - mx) - b * (q.y() - p.y() - my);
      };
      double lo = 0, hi = 0;
      for (const Eigen::Vector3f& q : sample) {
        const double r = residual(q);
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
      const double spread = hi - lo;
      if (spread > max_step && std::abs(residual(p)) >= kOwnShare * spread) flags[i] = 1;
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
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ground[i]) lowest[index(points[i])] = std::min(lowest[index(points[i])], points[i].z());
  }
  // Per cell, the height above which its ground is on a rim: the least over the cells within
  // reach of (their lowest ground + what the robot could climb from there).
  const float climb = std::tan(max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  const int span = static_cast<int>(std::ceil(reach / cell));
  const float diagonal = cell * 1.41421356f;
  // The cells within reach, as offsets with what the robot could climb over their distance:
  // the same for every cell, so worked out once.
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
  std::vector<float> rim(lowest.size(), inf);
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * nx + cx;
      if (lowest[c] == inf) continue;
      float least = inf;
      for (const Offset& o : within) {
        const int x = cx + o.dx, y = cy + o.dy;
        if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
        const float other = lowest[static_cast<std::size_t>(y) * nx + x];
        least = std::min(least, other + max_step + o.climbable);
      }
      rim[c] = least;
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ground[i]) drop[i] = points[i].z() > rim[index(points[i])];
  }
  return drop;
}

}  // namespace autoscan::planner

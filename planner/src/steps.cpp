#include "autoscan/planner/steps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <unordered_map>

#include "autoscan/core/thread_pool.h"

namespace autoscan::planner {
namespace {

constexpr std::size_t kMinNeighbours = 6;   // fewer: no plane worth fitting, no step called
constexpr std::size_t kMaxNeighbours = 64;  // more: every k-th, evenly through the cells
constexpr float kOwnShare = 0.25f;          // of the spread, the point's own residual at least
constexpr std::size_t kBlock = 1024;

std::int64_t CellKey(std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); }

}  // namespace

std::vector<bool> FindSteps(const std::vector<Eigen::Vector3f>& points,
                            const std::vector<bool>& ground, float radius, float max_step,
                            core::ThreadPool* pool) {
  std::vector<bool> step(points.size(), false);
  // Ground points by square cells of `radius`: a point's neighbours lie in its 3 x 3 cells.
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells;
  const float inv = 1.0f / radius;
  const auto cell_of = [&](const Eigen::Vector3f& p) {
    return std::pair<std::int64_t, std::int64_t>(
        static_cast<std::int64_t>(std::floor(p.x() * inv)),
        static_cast<std::int64_t>(std::floor(p.y() * inv)));
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ground[i]) continue;
    const auto [cx, cy] = cell_of(points[i]);
    cells[CellKey(cx, cy)].push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::uint8_t> flags(points.size(), 0);  // vector<bool> is not safe to share
  const float r2 = radius * radius;
  core::ParallelForBlocks(pool, points.size(), kBlock, [&](std::size_t begin, std::size_t end) {
    std::vector<std::uint32_t> near;
    std::vector<Eigen::Vector3f> sample;
    for (std::size_t i = begin; i < end; ++i) {
      if (!ground[i]) continue;
      const Eigen::Vector3f& p = points[i];
      const auto [cx, cy] = cell_of(p);
      // The 3 x 3 cells' points within the radius, in cell and index order; kept without a
      // branch (a point inside or outside the circle is a coin toss the predictor loses).
      std::array<const std::vector<std::uint32_t>*, 9> around{};
      std::size_t candidates = 0, listed = 0;
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        for (std::int64_t dy = -1; dy <= 1; ++dy) {
          const auto it = cells.find(CellKey(cx + dx, cy + dy));
          if (it == cells.end()) continue;
          around[listed++] = &it->second;
          candidates += it->second.size();
        }
      }
      near.resize(candidates);
      std::size_t kept = 0;
      for (std::size_t c = 0; c < listed; ++c) {
        for (const std::uint32_t j : *around[c]) {
          near[kept] = j;
          kept += (points[j] - p).head<2>().squaredNorm() <= r2 ? 1 : 0;
        }
      }
      near.resize(kept);
      if (near.size() < kMinNeighbours) continue;
      const std::size_t stride = (near.size() + kMaxNeighbours - 1) / kMaxNeighbours;
      sample.clear();
      for (std::size_t k = 0; k < near.size(); k += stride) sample.push_back(points[near[k]]);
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

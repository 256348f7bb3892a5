#include "autoscan/planner/ground.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {

std::vector<bool> SegmentGround(const std::vector<Eigen::Vector3f>& points, const GroundParams& p) {
  const auto positive = [](float v) { return v > 0.0f && std::isfinite(v); };
  if (!positive(p.cell) || !positive(p.window) || !(p.tolerance >= 0.0f) ||
      !std::isfinite(p.tolerance) || !(p.max_slope_deg > 0.0f && p.max_slope_deg <= 89.0f)) {
    throw PlannerInputError(
        "ground params: cell, window and tolerance must be positive and finite, max_slope_deg in "
        "(0, 89]");
  }
  std::vector<bool> ground(points.size(), false);
  if (points.empty()) return ground;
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
  const int nx = static_cast<int>((hi.x() - lo.x()) / p.cell) + 1;
  const int ny = static_cast<int>((hi.y() - lo.y()) / p.cell) + 1;
  const float inf = std::numeric_limits<float>::infinity();
  auto cell_of = [&](const Eigen::Vector3f& q) {
    const int cx = std::min(nx - 1, static_cast<int>((q.x() - lo.x()) / p.cell));
    const int cy = std::min(ny - 1, static_cast<int>((q.y() - lo.y()) / p.cell));
    return static_cast<std::size_t>(cy) * nx + cx;
  };
  // Each cell's lowest return, with where it is.
  std::vector<Eigen::Vector3f> lowest(static_cast<std::size_t>(nx) * ny,
                                      Eigen::Vector3f(0.0f, 0.0f, inf));
  for (const Eigen::Vector3f& q : points) {
    Eigen::Vector3f& l = lowest[cell_of(q)];
    if (q.z() < l.z()) l = q;
  }
  // The envelope at each cell's lowest return: the least (lowest return + slope x distance) over
  // the cells within the window.
  const float slope = std::tan(p.max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  const int reach = static_cast<int>(std::ceil(p.window / p.cell));
  std::vector<float> envelope(lowest.size(), inf);
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      const Eigen::Vector3f& here = lowest[static_cast<std::size_t>(cy) * nx + cx];
      if (here.z() == inf) continue;
      float e = here.z();
      for (int y = std::max(0, cy - reach); y <= std::min(ny - 1, cy + reach); ++y) {
        for (int x = std::max(0, cx - reach); x <= std::min(nx - 1, cx + reach); ++x) {
          const Eigen::Vector3f& l = lowest[static_cast<std::size_t>(y) * nx + x];
          if (l.z() == inf) continue;
          const float d = (l.head<2>() - here.head<2>()).norm();
          if (d <= p.window) e = std::min(e, l.z() + slope * d);
        }
      }
      envelope[static_cast<std::size_t>(cy) * nx + cx] = e;
    }
  }
  // At a point: the least over its own and the 8 neighbouring cells of (the envelope at that
  // cell's lowest return + slope x distance to it).
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& q = points[i];
    const std::size_t c = cell_of(q);
    const int cx = static_cast<int>(c % nx), cy = static_cast<int>(c / nx);
    float e = inf;
    for (int y = std::max(0, cy - 1); y <= std::min(ny - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(nx - 1, cx + 1); ++x) {
        const std::size_t k = static_cast<std::size_t>(y) * nx + x;
        if (envelope[k] == inf) continue;
        e = std::min(e, envelope[k] + slope * (lowest[k].head<2>() - q.head<2>()).norm());
      }
    }
    ground[i] = q.z() <= e + p.tolerance;
  }
  return ground;
}

}  // namespace autoscan::planner

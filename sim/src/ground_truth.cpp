#include "autoscan/sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "autoscan/sim/errors.h"

namespace autoscan::sim {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> ConvexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

bool InsideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q) {
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (Cross(hull[i], hull[(i + 1) % hull.size()], q) < 0) return false;
  }
  return true;
}

}  // namespace

double FloatingGap(const World& world, const TriangleMesh& mesh) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh.vertices) lowest = std::min(lowest, v.z());
  double gap = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (v.z() > lowest + 0.01) continue;
    if (const std::optional<double> ground = world.TerrainHeight(v.x(), v.y())) {
      gap = std::max(gap, v.z() - *ground);
    }
  }
  return gap;
}

std::vector<Eigen::Vector2d> DrivableCells(const World& world, double cell, double clearance) {
  if (!(cell > 0.0) || !(clearance > 0.0)) {
    throw InputError("drivable cells: cell and clearance must be positive");
  }
  // Each object's footprint: the convex hull of its vertices lying below terrain + clearance
  // (a tree's trunk foot, a building's or a rock's base; a crown above the clearance is not in
  // the way). Concave meshes are taken by their hull.
  std::vector<std::vector<Eigen::Vector2d>> footprints;
  for (std::size_t b = 1; b < world.bodies().size(); ++b) {
    std::vector<Eigen::Vector2d> low;
    for (const Eigen::Vector3d& v : world.bodies()[b].mesh_W.vertices) {
      const std::optional<double> z = world.TerrainHeight(v.x(), v.y());
      if (z && v.z() <= *z + clearance) low.push_back(v.head<2>());
    }
    std::vector<Eigen::Vector2d> hull = ConvexHull(low);
    if (!hull.empty()) footprints.push_back(std::move(hull));
  }
  const RegionSpec& region = world.spec().region;
  Eigen::Vector2d lo = region.center.array() - region.radius;
  Eigen::Vector2d hi = region.center.array() + region.radius;
  if (region.kind == RegionSpec::Kind::kPolygon) {
    lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
    hi = -lo;
    for (const Eigen::Vector2d& q : region.polygon) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  std::vector<Eigen::Vector2d> drivable;
  for (double x = std::floor(lo.x() / cell) * cell + 0.5 * cell; x < hi.x(); x += cell) {
    for (double y = std::floor(lo.y() / cell) * cell + 0.5 * cell; y < hi.y(); y += cell) {
      const Eigen::Vector2d c(x, y);
      if (!region.Contains(c) || !world.TerrainHeight(x, y)) continue;
      const bool blocked = std::any_of(footprints.begin(), footprints.end(),
                                       [&](const auto& f) { return InsideConvex(f, c); });
      if (!blocked) drivable.push_back(c);
    }
  }
  return drivable;
}

}  // namespace autoscan::sim

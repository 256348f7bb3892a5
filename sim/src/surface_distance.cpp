#include <algorithm>
#include <cmath>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/ground_truth.h"

namespace autoscan::sim {
namespace {

// Closest point of triangle abc to p, by the Voronoi region of p (vertex, edge or face region;
// the barycentric tests of Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) return a;  // degenerate triangle
  return a + ab * (vb / sum) + ac * (vc / sum);
}

}  // namespace

std::uint64_t SurfaceDistance::Key(long x, long y, long z) const {
  return (static_cast<std::uint64_t>(x & 0x1FFFFF) << 42) |
         (static_cast<std::uint64_t>(y & 0x1FFFFF) << 21) |
         static_cast<std::uint64_t>(z & 0x1FFFFF);
}

SurfaceDistance::SurfaceDistance(const World& world, double cell) : cell_(cell) {
  if (!(cell > 0.0) || !std::isfinite(cell)) {
    throw InputError("surface distance: the cell must be positive");
  }
  for (std::size_t b = 0; b < world.bodies().size(); ++b) {
    const TriangleMesh& m = world.bodies()[b].mesh_W;
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d &a = m.vertices[t[0]], &u = m.vertices[t[1]], &v = m.vertices[t[2]];
      triangles_.push_back(
          {a, u, v, a.cwiseMin(u).cwiseMin(v), a.cwiseMax(u).cwiseMax(v), static_cast<int>(b)});
    }
  }
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const Triangle& t = triangles_[i];
    const Eigen::Vector3d lo = t.lo / cell_;
    const Eigen::Vector3d hi = t.hi / cell_;
    for (long x = std::lround(std::floor(lo.x())); x <= std::lround(std::floor(hi.x())); ++x) {
      for (long y = std::lround(std::floor(lo.y())); y <= std::lround(std::floor(hi.y())); ++y) {
        for (long z = std::lround(std::floor(lo.z())); z <= std::lround(std::floor(hi.z())); ++z) {
          cells_[Key(x, y, z)].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
  }
}

// The least distance to the triangles in the cells within `reach` cells of p's cell.
double SurfaceDistance::Search(const Eigen::Vector3d& p, long reach, double best, int& body) const {
  const long cx = std::lround(std::floor(p.x() / cell_));
  const long cy = std::lround(std::floor(p.y() / cell_));
  const long cz = std::lround(std::floor(p.z() / cell_));
  double bound = (best + 1e-9) * (best + 1e-9);
  for (long x = cx - reach; x <= cx + reach; ++x) {
    for (long y = cy - reach; y <= cy + reach; ++y) {
      for (long z = cz - reach; z <= cz + reach; ++z) {
        const auto it = cells_.find(Key(x, y, z));
        if (it == cells_.end()) continue;
        // A triangle whose box lies farther than the best so far (by more than rounding can
        // move the exact distance below the box's) cannot be nearer.
        for (const std::uint32_t i : it->second) {
          const Triangle& t = triangles_[i];
          const Eigen::Vector3d out = (t.lo - p).cwiseMax(p - t.hi).cwiseMax(0.0);
          if (out.squaredNorm() >= bound) continue;
          const double d = (ClosestOnTriangle(p, t.a, t.b, t.c) - p).norm();
          if (d < best) {
            best = d;
            bound = (best + 1e-9) * (best + 1e-9);
            body = t.body;
          }
        }
      }
    }
  }
  return best;
}

double SurfaceDistance::operator()(const Eigen::Vector3d& p, double max, int* body) const {
  // The block of cells within `reach` of p's cell holds every triangle closer than reach x cell.
  int nearest = -1;
  double d = Search(p, 1, max, nearest);
  const long reach = std::max(1L, static_cast<long>(std::ceil(max / cell_)));
  if (d > cell_ && reach > 1) d = Search(p, reach, d, nearest);
  if (body != nullptr) *body = nearest;
  return d;
}

}  // namespace autoscan::sim

#include "ray_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace autoscan::sim::detail {

std::unique_ptr<RayGrid> RayGrid::Of(const TriangleMesh& mesh_W) {
  const std::vector<Eigen::Vector3d>& v = mesh_W.vertices;
  if (v.size() < 4) return nullptr;
  double x0 = v[0].x(), y0 = v[0].y(), x1 = x0, y1 = y0;
  for (const Eigen::Vector3d& p : v) {
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  // The spacing: the least step between distinct x (y) values.
  const auto spacing = [&](int axis) {
    std::vector<double> values;
    values.reserve(v.size());
    for (const Eigen::Vector3d& p : v) values.push_back(p[axis]);
    std::sort(values.begin(), values.end());
    double step = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < values.size(); ++k) {
      if (values[k] > values[k - 1]) step = std::min(step, values[k] - values[k - 1]);
    }
    return step;
  };
  const double dx = spacing(0), dy = spacing(1);
  if (!std::isfinite(dx) || !std::isfinite(dy)) return nullptr;
  const long nx = std::lround((x1 - x0) / dx) + 1, ny = std::lround((y1 - y0) / dy) + 1;
  if (nx < 2 || ny < 2 || static_cast<std::size_t>(nx * ny) != v.size() ||
      mesh_W.triangles.size() != static_cast<std::size_t>(2 * (nx - 1) * (ny - 1))) {
    return nullptr;
  }
  // Each vertex's node; nodes off the grid lines by more than rounding would put triangles outside
  // their cells.
  const double tolerance = 1e-6 * std::min(dx, dy);
  std::vector<long> node(v.size());
  std::vector<char> taken(v.size(), 0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const long i = std::lround((v[k].x() - x0) / dx), j = std::lround((v[k].y() - y0) / dy);
    if (std::abs(v[k].x() - (x0 + static_cast<double>(i) * dx)) > tolerance ||
        std::abs(v[k].y() - (y0 + static_cast<double>(j) * dy)) > tolerance) {
      return nullptr;
    }
    node[k] = j * nx + i;
    if (taken[static_cast<std::size_t>(node[k])]++ != 0) return nullptr;  // two at one node
  }
  auto grid = std::unique_ptr<RayGrid>(new RayGrid);
  RayGrid& g = *grid;
  g.nx_ = nx;
  g.ny_ = ny;
  g.x0_ = x0;
  g.y0_ = y0;
  g.dx_ = dx;
  g.dy_ = dy;
  g.to_u_ = 1.0 / dx;
  g.to_v_ = 1.0 / dy;
  const auto cells = static_cast<std::size_t>((nx - 1) * (ny - 1));
  constexpr std::uint32_t kNone = ~std::uint32_t{0};
  g.faces_.assign(cells, CellFaces{});
  g.triangles_.assign(2 * cells, kNone);
  g.split_.assign(cells, 0);
  g.z_.assign(cells, {std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()});
  for (std::size_t t = 0; t < mesh_W.triangles.size(); ++t) {
    const auto& tri = mesh_W.triangles[t];
    long i = nx, j = ny;
    for (const std::uint32_t k : tri) {
      i = std::min(i, node[k] % nx);
      j = std::min(j, node[k] / nx);
    }
    if (i + 1 >= nx || j + 1 >= ny) return nullptr;
    std::uint8_t used = 0;
    for (const std::uint32_t k : tri) {
      const long di = node[k] % nx - i, dj = node[k] / nx - j;
      if (di > 1 || dj > 1) return nullptr;  // not within one cell
      used |= static_cast<std::uint8_t>(1u << (2 * dj + di));
    }
    // Three corners of the cell (bit 2 dj + di), one of the two diagonals among them: along
    // (0,0)-(1,1) the halves u >= v {00, 10, 11} and u <= v {00, 01, 11}; along (1,0)-(0,1)
    // u + v <= 1 {00, 10, 01} and u + v >= 1 {10, 01, 11}.
    if (used != 0b1011 && used != 0b1101 && used != 0b0111 && used != 0b1110) return nullptr;
    const int split = used == 0b0111 || used == 0b1110 ? 1 : 0;
    const int half = used == 0b1101 || used == 0b1110 ? 1 : 0;
    const auto c = static_cast<std::size_t>(j * (nx - 1) + i);
    std::uint32_t& triangle = g.triangles_[2 * c + static_cast<std::size_t>(half)];
    if (triangle != kNone) return nullptr;  // a second triangle on one half
    // The two triangles must split the cell along one diagonal.
    if (g.triangles_[2 * c + static_cast<std::size_t>(1 - half)] != kNone && g.split_[c] != split) {
      return nullptr;
    }
    g.split_[c] = static_cast<std::uint8_t>(split);
    const Eigen::Vector3d &p0 = v[tri[0]], &p1 = v[tri[1]], &p2 = v[tri[2]];
    Eigen::Vector3d n = (p1 - p0).cross(p2 - p0).normalized();
    if (n.z() < 0) n = -n;  // over a half cell the plane is never vertical
    g.faces_[c].half[half] = {n.x(), n.y(), n.z(), n.dot(p0)};
    triangle = static_cast<std::uint32_t>(t);
    for (const Eigen::Vector3d* p : {&p0, &p1, &p2}) {
      g.z_[c].lo = std::min(g.z_[c].lo, static_cast<float>(p->z()));
      g.z_[c].hi = std::max(g.z_[c].hi, static_cast<float>(p->z()));
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    // Both halves of one split: all four corners.
    if (g.triangles_[2 * c] == kNone || g.triangles_[2 * c + 1] == kNone) {
      return nullptr;
    }
  }
  return grid;
}

void RayGrid::CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
                        const btCollisionObject& object,
                        btCollisionWorld::RayResultCallback& result, double band_lo,
                        double band_hi) const {
  CastPiece(RaySegment(from.x(), from.y(), from.z(), to.x(), to.y(), to.z()), s0, s1, object,
            result, band_lo, band_hi);
}

void RayGrid::CastPiece(const RaySegment& g, double s0, double s1, const btCollisionObject& object,
                        btCollisionWorld::RayResultCallback& result, double band_lo,
                        double band_hi) const {
  s0 = std::max(0.0, s0);
  s1 = std::min(1.0, s1);
  if (s1 <= s0 || s0 >= result.m_closestHitFraction) return;
  // Slack on the half-cell test, in cells: rounding where two triangles meet.
  constexpr double kEdge = 1e-9;
  const long cells_x = nx_ - 1;
  const CellGrid cells{x0_, y0_, dx_, dy_, to_u_, to_v_, cells_x, ny_ - 1};
  // The nearest crossing so far: a hit must come before the closest one of the whole ray.
  double best = result.m_closestHitFraction;
  double best_approach = 0.0;
  constexpr std::size_t kNoHit = ~std::size_t{0};
  std::size_t hit = kNoHit;  // the half hit, 2 per cell: into triangles_
  // Only where the piece is within the band of heights, with the height test's slack, can a
  // cell's heights meet it: the walk starts where it enters the band and stops where it leaves.
  double s_first = s0, s_last = s1;
  if (!NarrowToBand(g, band_lo, band_hi, kHeightSlack, s_first, s_last)) return;
  WalkCells(
      g, s_first, s_last, cells,
      [&](long i, long j, double s_in, double s_out) {
        const auto k = static_cast<std::size_t>(j * cells_x + i);
        const double za = g.p[2] + g.d[2] * s_in, zb = g.p[2] + g.d[2] * s_out;
        const Heights& z = z_[k];
        if (std::max(za, zb) < z.lo - kHeightSlack || std::min(za, zb) > z.hi + kHeightSlack)
          return;
        // Each half's plane, where the piece crosses it, and whether that is over the half.
        const double cx = x0_ + static_cast<double>(i) * dx_;
        const double cy = y0_ + static_cast<double>(j) * dy_;
        for (std::size_t half = 0; half < 2; ++half) {
          const Face& f = faces_[k].half[half];
          const double approach = f.nx * g.d[0] + f.ny * g.d[1] + f.nz * g.d[2];
          if (approach == 0.0) continue;
          const double s = (f.d - (f.nx * g.p[0] + f.ny * g.p[1] + f.nz * g.p[2])) / approach;
          if (!(s >= s0 && s <= s_last && s < best)) continue;
          const double u = (g.p[0] + s * g.d[0] - cx) * to_u_;
          const double v = (g.p[1] + s * g.d[1] - cy) * to_v_;
          if (u < -kEdge || u > 1.0 + kEdge || v < -kEdge || v > 1.0 + kEdge) continue;
          const double side = split_[k] == 0 ? u - v : 1.0 - u - v;  // >= 0 on half 0
          if (half == 0 ? side < -kEdge : side > kEdge) continue;
          best = s;
          best_approach = approach;
          hit = 2 * k + half;
        }
      },
      // Everything in later cells lies beyond this one's exit.
      [&](double s_out) { return best <= s_out; });
  if (hit == kNoHit) return;
  const auto fraction = static_cast<btScalar>(best);
  if (fraction >= result.m_closestHitFraction) return;
  // The normal on the side the ray comes from, as Bullet's triangle test reports it: against the
  // ray's direction.
  const Face& f = faces_[hit / 2].half[hit % 2];
  const double sign = best_approach < 0.0 ? 1.0 : -1.0;
  const btVector3 normal(static_cast<btScalar>(sign * f.nx), static_cast<btScalar>(sign * f.ny),
                         static_cast<btScalar>(sign * f.nz));
  btCollisionWorld::LocalShapeInfo shape_info{0, static_cast<int>(triangles_[hit])};
  btCollisionWorld::LocalRayResult local(&object, &shape_info, normal, fraction);
  // The identity transform: the mesh's frame is the world frame.
  result.addSingleResult(local, true);
}

}  // namespace autoscan::sim::detail

#include "ray_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "grid_walk.h"
#include "ray_tiles.h"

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
  const auto cells = static_cast<std::size_t>((nx - 1) * (ny - 1));
  constexpr std::uint32_t kNone = ~std::uint32_t{0};
  g.triangle_.assign(cells, kNone);
  g.second_.assign(cells, kNone);
  std::vector<std::uint8_t> covered(cells, 0);  // per cell: the corners its triangles use (bits)
  g.corners_.resize(6 * cells);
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
    // Three corners of the cell, one of the two diagonals among them.
    if (used != 0b0111 && used != 0b1011 && used != 0b1101 && used != 0b1110) return nullptr;
    const auto c = static_cast<std::size_t>(j * (nx - 1) + i);
    std::uint32_t& slot = g.triangle_[c] == kNone ? g.triangle_[c] : g.second_[c];
    if (slot != kNone) return nullptr;  // a third triangle in the cell
    slot = static_cast<std::uint32_t>(t);
    const std::size_t first = 6 * c + (&slot == &g.triangle_[c] ? 0 : 3);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = v[tri[static_cast<std::size_t>(k)]];
      g.corners_[first + static_cast<std::size_t>(k)] = btVector3(
          static_cast<btScalar>(p.x()), static_cast<btScalar>(p.y()), static_cast<btScalar>(p.z()));
    }
    // The two triangles must split the cell: all four corners, each missing another one.
    if (covered[c] != 0 && ((covered[c] | used) != 0b1111 || (covered[c] & used) == 0b1111)) {
      return nullptr;
    }
    covered[c] |= used;
  }
  g.z_.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    if (covered[c] != 0b1111 || g.second_[c] == kNone) return nullptr;
    float lo = std::numeric_limits<float>::max(), hi = -lo;
    for (std::size_t k = 0; k < 6; ++k) {
      lo = std::min(lo, static_cast<float>(g.corners_[6 * c + k].z()));
      hi = std::max(hi, static_cast<float>(g.corners_[6 * c + k].z()));
    }
    g.z_[c] = {lo, hi};
  }
  return grid;
}

void RayGrid::CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
                        const btCollisionObject& object,
                        btCollisionWorld::RayResultCallback& result) const {
  std::optional<PieceCallback> piece = PieceCallback::Of(from, to, s0, s1, object, result);
  if (!piece) return;
  const btVector3 &a = piece->m_from, &b = piece->m_to;
  s0 = piece->s0;
  s1 = piece->s1;
  // The cells under the piece, parameter t in [0, 1] along it.
  const double ez = b.z() - a.z();
  GridWalk walk(a.x(), a.y(), b.x() - a.x(), b.y() - a.y(), x0_, y0_, dx_, dy_);
  // Slack on the height test [m]: float rounding of the piece's ends.
  constexpr double kSlack = 0.01;
  const long cells_x = nx_ - 1, cells_y = ny_ - 1;
  double t_in = 0.0;
  while (true) {
    const double t_out = walk.Exit();
    if (walk.Inside(cells_x, cells_y)) {
      const auto k = static_cast<std::size_t>(walk.j * cells_x + walk.i);
      const double za = a.z() + ez * t_in, zb = a.z() + ez * t_out;
      const Heights& z = z_[k];
      if (std::max(za, zb) >= z.lo - kSlack && std::min(za, zb) <= z.hi + kSlack) {
        btVector3 triangle[3] = {corners_[6 * k], corners_[6 * k + 1], corners_[6 * k + 2]};
        piece->processTriangle(triangle, 0, static_cast<int>(triangle_[k]));
        triangle[0] = corners_[6 * k + 3];
        triangle[1] = corners_[6 * k + 4];
        triangle[2] = corners_[6 * k + 5];
        piece->processTriangle(triangle, 0, static_cast<int>(second_[k]));
      }
    } else if (walk.Gone(cells_x, cells_y)) {
      return;
    }
    // Everything in later cells lies beyond this one's exit.
    if (t_out >= 1.0 || result.m_closestHitFraction <= s0 + t_out * (s1 - s0)) return;
    walk.Step();
    t_in = t_out;
  }
}

}  // namespace autoscan::sim::detail

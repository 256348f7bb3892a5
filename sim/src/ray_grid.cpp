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
  long nx = 1;
  while (nx < static_cast<long>(v.size()) && v[static_cast<std::size_t>(nx)].y() == v[0].y()) {
    ++nx;
  }
  if (nx < 2 || static_cast<long>(v.size()) % nx != 0) return nullptr;
  const long ny = static_cast<long>(v.size()) / nx;
  if (ny < 2 || mesh_W.triangles.size() != static_cast<std::size_t>(2 * (nx - 1) * (ny - 1))) {
    return nullptr;
  }
  auto grid = std::unique_ptr<RayGrid>(new RayGrid);
  RayGrid& g = *grid;
  g.nx_ = nx;
  g.ny_ = ny;
  g.x0_ = v[0].x();
  g.y0_ = v[0].y();
  g.dx_ = (v[static_cast<std::size_t>(nx - 1)].x() - g.x0_) / static_cast<double>(nx - 1);
  g.dy_ = (v[static_cast<std::size_t>((ny - 1) * nx)].y() - g.y0_) / static_cast<double>(ny - 1);
  if (!(g.dx_ > 0) || !(g.dy_ > 0)) return nullptr;
  // Nodes off the grid lines by more than rounding would put triangles outside their cells.
  const double tolerance = 1e-6 * std::min(g.dx_, g.dy_);
  g.nodes_.reserve(v.size());
  for (long j = 0; j < ny; ++j) {
    for (long i = 0; i < nx; ++i) {
      const Eigen::Vector3d& p = v[static_cast<std::size_t>(j * nx + i)];
      if (std::abs(p.x() - (g.x0_ + static_cast<double>(i) * g.dx_)) > tolerance ||
          std::abs(p.y() - (g.y0_ + static_cast<double>(j) * g.dy_)) > tolerance) {
        return nullptr;
      }
      g.nodes_.emplace_back(static_cast<btScalar>(p.x()), static_cast<btScalar>(p.y()),
                            static_cast<btScalar>(p.z()));
    }
  }
  g.z_lo_.reserve(static_cast<std::size_t>((nx - 1) * (ny - 1)));
  g.z_hi_.reserve(g.z_lo_.capacity());
  for (long j = 0; j + 1 < ny; ++j) {
    for (long i = 0; i + 1 < nx; ++i) {
      const auto a = static_cast<std::uint32_t>(j * nx + i), b = a + 1,
                 c = a + static_cast<std::uint32_t>(nx), d = c + 1;
      const std::size_t k = 2 * static_cast<std::size_t>(j * (nx - 1) + i);
      const std::array<std::uint32_t, 3> first{a, b, d}, second{a, d, c};
      if (mesh_W.triangles[k] != first || mesh_W.triangles[k + 1] != second) return nullptr;
      const float za = static_cast<float>(v[a].z()), zb = static_cast<float>(v[b].z()),
                  zc = static_cast<float>(v[c].z()), zd = static_cast<float>(v[d].z());
      g.z_lo_.push_back(std::min({za, zb, zc, zd}));
      g.z_hi_.push_back(std::max({za, zb, zc, zd}));
    }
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
      if (std::max(za, zb) >= z_lo_[k] - kSlack && std::min(za, zb) <= z_hi_[k] + kSlack) {
        const auto n = static_cast<std::size_t>(walk.j * nx_ + walk.i);
        const auto up = static_cast<std::size_t>(nx_);
        btVector3 triangle[3] = {nodes_[n], nodes_[n + 1], nodes_[n + up + 1]};
        piece->processTriangle(triangle, 0, static_cast<int>(2 * k));
        triangle[1] = nodes_[n + up + 1];
        triangle[2] = nodes_[n + up];
        piece->processTriangle(triangle, 0, static_cast<int>(2 * k + 1));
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

#include "ray_convex.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace autoscan::sim::detail {
namespace {

/// How far [m] a corner may lie outside a triangle's plane in a convex mesh: float rounding of
/// world coordinates, far below anything a LiDAR resolves.
constexpr double kPlaneTolerance = 1e-5;

/// Meshes of more triangles are not checked (the check is corners times triangles).
constexpr std::size_t kMaxTriangles = 2048;

Eigen::Vector3d D(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::unique_ptr<ConvexSolid> ConvexSolid::Of(const std::vector<btVector3>& corners) {
  const std::size_t triangles = corners.size() / 3;
  if (triangles < 4 || corners.size() % 3 != 0 || triangles > kMaxTriangles) return nullptr;
  // Corners at the same position are one vertex.
  std::map<std::array<btScalar, 3>, int> vertex_of;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<int> vertex(corners.size());
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const std::array<btScalar, 3> key = {corners[k].x(), corners[k].y(), corners[k].z()};
    const auto [it, added] = vertex_of.emplace(key, static_cast<int>(vertices.size()));
    if (added) vertices.push_back(D(corners[k]));
    vertex[k] = it->second;
  }
  // Closed: each edge in exactly two triangles.
  std::map<std::pair<int, int>, int> edge_uses;
  for (std::size_t t = 0; t < triangles; ++t) {
    for (int e = 0; e < 3; ++e) {
      const int a = vertex[3 * t + static_cast<std::size_t>(e)];
      const int b = vertex[3 * t + static_cast<std::size_t>((e + 1) % 3)];
      if (a == b) return nullptr;
      ++edge_uses[std::minmax(a, b)];
    }
  }
  for (const auto& [edge, uses] : edge_uses) {
    if (uses != 2) return nullptr;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : vertices) centroid += v;
  centroid /= static_cast<double>(vertices.size());
  auto solid = std::unique_ptr<ConvexSolid>(new ConvexSolid);
  for (std::size_t t = 0; t < triangles; ++t) {
    const Eigen::Vector3d a = D(corners[3 * t]), b = D(corners[3 * t + 1]),
                          c = D(corners[3 * t + 2]);
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) return nullptr;
    n.normalize();
    double d = n.dot(a);
    // Outward: the centroid lies strictly inside a solid of some volume.
    const double centroid_side = n.dot(centroid) - d;
    if (std::abs(centroid_side) < kPlaneTolerance) return nullptr;
    if (centroid_side > 0) {
      n = -n;
      d = -d;
    }
    for (const Eigen::Vector3d& v : vertices) {
      if (n.dot(v) - d > kPlaneTolerance) return nullptr;  // a corner outside: not convex
    }
    // In a convex solid one outward direction has one supporting plane: the same face.
    const auto same =
        std::find_if(solid->planes_.begin(), solid->planes_.end(), [&](const Plane& p) {
          return p.nx * n.x() + p.ny * n.y() + p.nz * n.z() > 1.0 - 1e-9 &&
                 std::abs(p.d - d) < kPlaneTolerance;
        });
    if (same != solid->planes_.end()) continue;
    if (solid->planes_.size() == kMaxPlanes) return nullptr;
    solid->planes_.push_back({n.x(), n.y(), n.z(), d, static_cast<int>(t)});
  }
  return solid;
}

void ConvexSolid::Cast(const btVector3& from, const btVector3& to, const btCollisionObject& object,
                       btCollisionWorld::RayResultCallback& result) const {
  const double fx = from.x(), fy = from.y(), fz = from.z();
  const double ex = to.x() - fx, ey = to.y() - fy, ez = to.z() - fz;
  // The segment's part inside every plane so far: [t_in, t_out], entered through plane `in`.
  double t_in = -std::numeric_limits<double>::infinity();
  double t_out = std::numeric_limits<double>::infinity();
  const Plane* in = nullptr;
  const Plane* out = nullptr;
  const double limit = std::min(1.0, static_cast<double>(result.m_closestHitFraction));
  for (const Plane& p : planes_) {
    const double approach = p.nx * ex + p.ny * ey + p.nz * ez;       // > 0: moving outward
    const double depth = p.d - (p.nx * fx + p.ny * fy + p.nz * fz);  // > 0: start inside
    if (approach == 0.0) {
      if (depth < 0.0) return;  // parallel, outside
      continue;
    }
    const double t = depth / approach;
    if (approach < 0.0) {
      if (t > t_in) {
        t_in = t;
        in = &p;
      }
    } else if (t < t_out) {
      t_out = t;
      out = &p;
    }
    if (t_in > t_out || t_in > limit || t_out < 0.0) return;
  }
  // From outside: the entry face; from inside: the exit face, seen from within.
  const bool outside = t_in >= 0.0;
  const Plane* face = outside ? in : out;
  const double t = outside ? t_in : t_out;
  if (face == nullptr || t > limit) return;
  const auto fraction = static_cast<btScalar>(t);
  if (fraction >= result.m_closestHitFraction) return;
  const double sign = outside ? 1.0 : -1.0;
  const btVector3 normal(static_cast<btScalar>(sign * face->nx),
                         static_cast<btScalar>(sign * face->ny),
                         static_cast<btScalar>(sign * face->nz));
  btCollisionWorld::LocalShapeInfo shape_info{0, face->triangle};
  btCollisionWorld::LocalRayResult hit(&object, &shape_info, normal, fraction);
  // The identity transform: the mesh's frame is the world frame.
  result.addSingleResult(hit, true);
}

}  // namespace autoscan::sim::detail

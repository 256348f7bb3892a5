#include "ray_triangles.h"

#include <Eigen/Geometry>
#include <cmath>

namespace autoscan::sim::detail {

std::vector<btVector3> TriangleCorners(const TriangleMesh& mesh) {
  std::vector<btVector3> corners;
  corners.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (const std::uint32_t v : t) {
      corners.emplace_back(static_cast<btScalar>(mesh.vertices[v].x()),
                           static_cast<btScalar>(mesh.vertices[v].y()),
                           static_cast<btScalar>(mesh.vertices[v].z()));
    }
  }
  return corners;
}

RayTriangles::RayTriangles(const std::vector<btVector3>& corners) {
  tests_.reserve(corners.size() / 3);
  for (std::size_t t = 0; 3 * t + 2 < corners.size(); ++t) {
    const btVector3* c = &corners[3 * t];
    const Eigen::Vector3d a(c[0].x(), c[0].y(), c[0].z());
    const Eigen::Vector3d e1 = Eigen::Vector3d(c[1].x(), c[1].y(), c[1].z()) - a;
    const Eigen::Vector3d e2 = Eigen::Vector3d(c[2].x(), c[2].y(), c[2].z()) - a;
    const Eigen::Vector3d normal = e1.cross(e2);
    const double area2 = normal.squaredNorm();
    Prepared q{};
    if (area2 > 0.0) {  // a degenerate triangle keeps zero planes: no ray meets it
      const Eigen::Vector3d n = normal / std::sqrt(area2);
      const Eigen::Vector3d u = e2.cross(normal) / area2, v = normal.cross(e1) / area2;
      for (int k = 0; k < 3; ++k) {
        q.n[k] = n[k];
        q.u[k] = u[k];
        q.v[k] = v[k];
      }
      q.offset = n.dot(a);
      q.u0 = -u.dot(a);
      q.v0 = -v.dot(a);
    }
    tests_.push_back(q);
  }
}

void RayTriangles::Report(const NearestTriangle& nearest, const RaySegment& g, int index,
                          const btCollisionObject& object,
                          btCollisionWorld::RayResultCallback& result) const {
  if (!nearest.found()) return;
  const auto fraction = static_cast<btScalar>(nearest.s);
  if (!(fraction < result.m_closestHitFraction)) return;
  const Prepared& q = tests_[nearest.triangle];
  const double approach = q.n[0] * g.d[0] + q.n[1] * g.d[1] + q.n[2] * g.d[2];
  const double sign = approach < 0.0 ? 1.0 : -1.0;
  const btVector3 normal(static_cast<btScalar>(sign * q.n[0]), static_cast<btScalar>(sign * q.n[1]),
                         static_cast<btScalar>(sign * q.n[2]));
  btCollisionWorld::LocalShapeInfo shape_info{0, index};
  btCollisionWorld::LocalRayResult hit(&object, &shape_info, normal, fraction);
  // The identity transform: the triangles' frame is the world frame.
  result.addSingleResult(hit, true);
}

}  // namespace autoscan::sim::detail

#pragma once
// What the tests of the ray caster's internals share: Bullet's own BVH walk over a mesh, the
// reference the faster paths must agree with, and a callback that keeps the triangle it hit.

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "autoscan/sim/mesh.h"
#include "ray_tiles.h"
#include "ray_triangles.h"

namespace autoscan::sim::detail {

// A mesh as one Bullet BVH at the identity, the reference the faster paths must agree with.
struct BvhMesh {
  explicit BvhMesh(const TriangleMesh& mesh) {
    for (const Eigen::Vector3d& v : mesh.vertices) {
      for (int k = 0; k < 3; ++k) positions.push_back(static_cast<btScalar>(v[k]));
    }
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) indices.push_back(static_cast<int>(t[k]));
    }
    arrays = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), indices.data(), 3 * sizeof(int),
        static_cast<int>(mesh.vertices.size()), positions.data(), 3 * sizeof(btScalar));
    shape = std::make_unique<btBvhTriangleMeshShape>(arrays.get(), false, true);
    object.setCollisionShape(shape.get());
  }
  std::vector<btScalar> positions;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> arrays;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  btCollisionObject object;
};

// Keeps the triangle index of the closest hit as well.
struct Closest : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& hit, bool world) override {
    triangle = hit.m_localShapeInfo->m_triangleIndex;
    return ClosestRayResultCallback::addSingleResult(hit, world);
  }
  int triangle = -1;
};

/// The segment from -> to through Bullet's own BVH walk (performRaycast) and triangle test
/// (btTriangleRaycastCallback), reported as a hit on `object` at identity: the reference of the
/// caster's own walks and triangle tests.
inline void BulletRay(const btVector3& from, const btVector3& to, const btCollisionObject& object,
                      const btBvhTriangleMeshShape& shape,
                      btCollisionWorld::RayResultCallback& result) {
  struct Report : btTriangleRaycastCallback {
    Report(const btVector3& a, const btVector3& b, const btCollisionObject& o,
           btCollisionWorld::RayResultCallback& r)
        : btTriangleRaycastCallback(a, b, r.m_flags), object(o), closest(r) {
      m_hitFraction = closest.m_closestHitFraction;
    }
    btScalar reportHit(const btVector3& normal, btScalar fraction, int part,
                       int triangle) override {
      btCollisionWorld::LocalShapeInfo info{part, triangle};
      btCollisionWorld::LocalRayResult hit(&object, &info, normal, fraction);
      return closest.addSingleResult(hit, true);
    }
    const btCollisionObject& object;
    btCollisionWorld::RayResultCallback& closest;
  } report(from, to, object, result);
  const_cast<btBvhTriangleMeshShape&>(shape).performRaycast(&report, from, to);
}

/// The distance from p to the nearest edge of the triangles (3 corners each).
inline double DistanceToAnEdge(const std::vector<btVector3>& corners, const btVector3& p) {
  double nearest = 1e300;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const btVector3& a = corners[k];
    const btVector3& b = corners[k % 3 == 2 ? k - 2 : k + 1];
    const btVector3 e = b - a;
    const btScalar s = std::clamp((p - a).dot(e) / e.length2(), btScalar(0), btScalar(1));
    nearest = std::min(nearest, static_cast<double>((a + s * e - p).length()));
  }
  return nearest;
}

/// Whether two casts of one ray found the same face: both none, or the same normal and the hits
/// within 0.1 mm of the reference's plane (a grazing ray may meet the plane far along itself).
inline bool SameFace(const Closest& reference, const Closest& other) {
  if (reference.hasHit() != other.hasHit()) return false;
  return !reference.hasHit() ||
         ((other.m_hitNormalWorld - reference.m_hitNormalWorld).length() < 1e-5 &&
          std::abs(reference.m_hitNormalWorld.dot(other.m_hitPointWorld -
                                                  reference.m_hitPointWorld)) < 1e-4);
}

/// Whether the hit of either cast (the reference's when it has one) lies within 1 mm of an edge
/// of the triangles: where Bullet's edge tolerance lets the two ways differ.
inline bool NearAnEdge(const std::vector<btVector3>& corners, const Closest& reference,
                       const Closest& other) {
  const btVector3& p = reference.hasHit() ? reference.m_hitPointWorld : other.m_hitPointWorld;
  return DistanceToAnEdge(corners, p) < 1e-3;
}

}  // namespace autoscan::sim::detail

#pragma once
// A closed convex mesh (a box, a wall, a tree's trunk or crown, a column) cast as the planes of
// its faces: a ray is clipped against each plane in turn (Haines, "Fast ray-convex polyhedron
// intersection", Graphics Gems II, 1991), which tests one plane per face instead of Bullet's
// full triangle test for every triangle whose plane the ray crosses. The surface is the same:
// the triangles of a closed convex mesh tile the boundary of the solid their planes bound. Only
// rays grazing an edge may differ: Bullet's triangle test takes hits up to a relative 1e-4
// outside a triangle's edges, the planes none.

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

namespace autoscan::sim::detail {

class ConvexSolid {
 public:
  /// The solid whose surface the triangles are (`corners`: 3 per triangle), or null when they do
  /// not close a convex solid: every edge must be shared by exactly two triangles, no triangle
  /// may be degenerate and every corner must lie on or inside every triangle's plane (within
  /// 10 micrometres). Coplanar triangles share one plane; null past kMaxPlanes planes.
  static std::unique_ptr<ConvexSolid> Of(const std::vector<btVector3>& corners);
  static constexpr std::size_t kMaxPlanes = 64;

  /// Casts from -> to into `result`, reporting `object` and the first triangle of the face hit
  /// when closer than its closest hit so far. A ray starting inside hits the face it leaves by,
  /// as Bullet's triangle test does, with the normal facing the ray's start.
  void Cast(const btVector3& from, const btVector3& to, const btCollisionObject& object,
            btCollisionWorld::RayResultCallback& result) const;

  std::size_t Planes() const { return planes_.size(); }

 private:
  ConvexSolid() = default;
  struct Plane {
    double nx, ny, nz, d;  // outward unit normal n and offset: n . x = d on the face
    int triangle;          // the first of its triangles
  };
  std::vector<Plane> planes_;
};

}  // namespace autoscan::sim::detail

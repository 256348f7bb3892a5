#pragma once
// A bounding volume hierarchy over a static mesh's triangles for ray casts, walked front to back
// and cut short by the closest hit so far: the walk Bullet's btBvhTriangleMeshShape lacks (its
// stackless walk visits every node the whole ray's box overlaps, in storage order, and never
// shortens the ray). Candidate triangles are tested as RayTriangles (ray_triangles.h): Bullet's
// accepted region, prepared once. Node boxes are grown by the reach of that test's edge
// tolerance, so no triangle it would accept is culled.
//
// Built top-down with the surface area heuristic over 16 bins of triangle centroids (Wald,
// "On fast construction of SAH-based bounding volume hierarchies", 2007), leaves of at most
// kMaxLeaf triangles; 32-byte nodes, the two children of a node side by side.

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <vector>

#include "grid_walk.h"
#include "ray_triangles.h"

namespace autoscan::sim::detail {

/// A segment's start and the reciprocals of its direction in float, for slab tests against the
/// float boxes of a BVH, worked out once per ray. Differences to the start are taken before the
/// products, so that the rounding scales with the distance along the ray, not with the
/// coordinates' size.
struct FloatSlabs {
  explicit FloatSlabs(const RaySegment& g);
  float p[3], inverse[3];
  int near_side[3];  // per axis, whether a box's near face is its hi (1) or lo (0) face
};

class TriangleBvh {
 public:
  /// `corners`: 3 per triangle, in the frame rays are cast in; triangle t is reported as t.
  explicit TriangleBvh(const std::vector<btVector3>& corners);

  /// Tests the triangles whose boxes the segment g meets within [s0, s1] and before nearest.s,
  /// the nearer boxes first; `nearest` keeps the nearest triangle hit (in leaf order: Report
  /// gives its index in the input).
  void Cast(const RaySegment& g, const FloatSlabs& slabs, double s0, double s1,
            NearestTriangle& nearest) const;
  /// Reports the nearest triangle found by Cast to `result` as a hit on `object`.
  void Report(const NearestTriangle& nearest, const RaySegment& g, const btCollisionObject& object,
              btCollisionWorld::RayResultCallback& result) const {
    if (nearest.found()) tests_.Report(nearest, g, index_[nearest.triangle], object, result);
  }

  /// The input index of the triangle Cast found as `t`.
  int Index(std::uint32_t t) const { return index_[t]; }
  std::size_t Triangles() const { return index_.size(); }
  std::size_t Nodes() const { return nodes_.size(); }
  static constexpr int kMaxLeaf = 4;
  /// The walk's stack holds one node per level: deeper trees are built balanced instead.
  static constexpr int kMaxDepth = 96;

 private:
  struct Node {
    float lo[3];
    std::uint32_t first;  // inner node: its first child (the second follows); leaf: 1st triangle
    float hi[3];
    std::uint32_t count;  // triangles of a leaf; 0 for an inner node
  };
  struct Build;
  std::vector<Node> nodes_;
  RayTriangles tests_;      // in leaf order
  std::vector<int> index_;  // each triangle's index in the input, in leaf order
};

}  // namespace autoscan::sim::detail

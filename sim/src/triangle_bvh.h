#pragma once
// A bounding volume hierarchy over a static mesh's triangles for ray casts, walked front to back
// and cut short by the closest hit so far: the walk Bullet's btBvhTriangleMeshShape lacks (its
// stackless walk visits every node the whole ray's box overlaps, in storage order, and never
// shortens the ray). Candidate triangles go to Bullet's own triangle test
// (btTriangleRaycastCallback::processTriangle), so a hit is the one btCollisionWorld::rayTest
// reports: the same test on the same float corners. Node boxes are grown by the reach of that
// test's edge tolerance, so no triangle it would accept is culled.
//
// Built top-down with the surface area heuristic over 16 bins of triangle centroids (Wald,
// "On fast construction of SAH-based bounding volume hierarchies", 2007), leaves of at most
// kMaxLeaf triangles; 32-byte nodes, the two children of a node side by side.

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <vector>

namespace autoscan::sim::detail {

class TriangleBvh {
 public:
  /// `corners`: 3 per triangle, in the frame rays are cast in; triangle t is reported as t.
  explicit TriangleBvh(const std::vector<btVector3>& corners);

  /// Tests the triangles whose boxes the segment callback.m_from -> m_to meets before
  /// callback.m_hitFraction, the nearer boxes first.
  void Cast(btTriangleRaycastCallback& callback) const;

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
  std::vector<btVector3> corners_;  // 3 per triangle, in leaf order
  std::vector<int> index_;          // each triangle's index in the input
  struct Plane {
    double nx, ny, nz, d;  // unit normal n and offset, n . x = d on it (zero when degenerate)
  };
  std::vector<Plane> planes_;  // per triangle, in leaf order
};

}  // namespace autoscan::sim::detail

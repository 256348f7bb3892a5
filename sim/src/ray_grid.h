#pragma once
// A terrain mesh laid out on a regular height grid (a heightfield, or a mesh file of one), cast
// cell by cell: a ray piece visits the grid cells under it front to back (a 2D grid walk), skips
// those whose height range it passes above or below, hands the two triangles of each other cell
// to Bullet's triangle test and stops in the first cell it hits in. On such a terrain this takes
// the place of each tile's BVH walk, which tests a node box at every level down to the triangles
// and costs about twice as much per terrain ray.

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "autoscan/sim/mesh.h"

namespace autoscan::sim::detail {

class RayGrid {
 public:
  /// The grid of the mesh, or null when it is not laid out on one: its vertices, in any order,
  /// are the nx * ny >= 4 nodes of a regular x-y grid (constant spacings, one vertex per node),
  /// and each cell is covered by exactly two of its triangles, in any order and winding, that
  /// split it along one diagonal.
  static std::unique_ptr<RayGrid> Of(const TriangleMesh& mesh_W);

  /// Casts the piece [s0, s1] of the segment from -> to (world frame) into `result`, reporting
  /// `object` and the mesh's triangle index for a hit closer than its closest so far.
  void CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
                 const btCollisionObject& object,
                 btCollisionWorld::RayResultCallback& result) const;

 private:
  RayGrid() = default;
  long nx_ = 0, ny_ = 0;  // nodes
  double x0_ = 0, y0_ = 0, dx_ = 1, dy_ = 1;
  std::vector<btVector3> corners_;       // per cell, row-major: its two triangles' corners
  std::vector<std::uint32_t> triangle_;  // per cell: the mesh's index of its first triangle
  std::vector<std::uint32_t> second_;    // per cell: ... and of its second
  struct Heights {
    float lo, hi;
  };
  std::vector<Heights> z_;  // per cell, row-major: its nodes' height range, side by side
};

}  // namespace autoscan::sim::detail

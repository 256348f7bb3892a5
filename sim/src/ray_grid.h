#pragma once
// A terrain mesh laid out on a regular height grid (a heightfield, or a mesh file of one), cast
// cell by cell: a ray piece visits the grid cells under it front to back (a 2D grid walk), skips
// those whose height range it passes above or below, and stops in the first cell it hits in. In
// each other cell it meets the planes of the cell's two triangles, each of which covers half of
// the cell seen from above: a crossing over its half is a hit. That is the triangle test for a
// triangle whose outline from above is known, in double precision: Bullet's general test
// (btTriangleRaycastCallback) works its edges out from cross products for every triangle. On
// such a terrain this takes the place of each tile's BVH walk, which tests a node box at every
// level down to the triangles and costs about twice as much per terrain ray.

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "autoscan/sim/mesh.h"
#include "grid_walk.h"

namespace autoscan::sim::detail {

class RayGrid {
 public:
  /// The grid of the mesh, or null when it is not laid out on one: its vertices, in any order,
  /// are the nx * ny >= 4 nodes of a regular x-y grid (constant spacings, one vertex per node),
  /// and each cell is covered by exactly two of its triangles, in any order and winding, that
  /// split it along one diagonal.
  static std::unique_ptr<RayGrid> Of(const TriangleMesh& mesh_W);

  /// Casts the piece [s0, s1] of the segment from -> to (world frame) into `result`, reporting
  /// `object` and the mesh's triangle index for a hit closer than its closest so far. Cells are
  /// looked at only where the piece is within [band_lo, band_hi] in height: a caller that knows
  /// the terrain's heights there (a tile's range) saves the walk over the cells above them.
  void CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
                 const btCollisionObject& object, btCollisionWorld::RayResultCallback& result,
                 double band_lo = -std::numeric_limits<double>::infinity(),
                 double band_hi = std::numeric_limits<double>::infinity()) const;
  /// As above on a segment whose reciprocals its caller worked out once for all its pieces.
  void CastPiece(const RaySegment& segment, double s0, double s1, const btCollisionObject& object,
                 btCollisionWorld::RayResultCallback& result, double band_lo, double band_hi) const;

 private:
  RayGrid() = default;
  long nx_ = 0, ny_ = 0;  // nodes
  double x0_ = 0, y0_ = 0, dx_ = 1, dy_ = 1;
  double to_u_ = 1, to_v_ = 1;  // 1 / dx_, 1 / dy_: metres to cells
  struct Face {
    double nx, ny, nz, d;  // the triangle's plane: unit normal (upward) n, n . x = d on it
  };
  // A cell's two planes on one cache line: a ray entering the cell near the ground reads both.
  struct alignas(64) CellFaces {
    Face half[2];
  };
  std::vector<CellFaces> faces_;          // per cell, row-major: its halves 0 and 1 (split_)
  std::vector<std::uint32_t> triangles_;  // per cell, 2 per cell: the mesh's index of each half
  std::vector<std::uint8_t> split_;       // per cell: 0 along (0,0)-(1,1), 1 along (1,0)-(0,1)
  struct Heights {
    float lo, hi;
  };
  std::vector<Heights> z_;  // per cell, row-major: its nodes' height range, side by side
};

}  // namespace autoscan::sim::detail

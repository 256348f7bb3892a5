#pragma once
// A terrain mesh that lies on no exact height grid (an irregular mesh, a grid whose coordinates
// were rounded to float, a surveyed or sculpted surface) cast through a uniform grid of cells over
// its x-y extent, each listing the triangles whose outline from above reaches into it (a 2D
// separating-axis test, not the triangles' boxes), each with the height range of its part over
// the cell (the triangle clipped to the cell's column). A ray piece walks the cells under it front
// to back, skips those whose height range it passes above or below, tests the listed triangles
// whose part it does not pass above or below (RayTriangles) and stops after the first cell it
// hits in. A cell covers the area of two triangles' outlines on average (a regular grid's own
// cells), so that it lists two to four of a terrain's triangles; a cell listing more than kDense
// (a dense patch among large triangles) is cast through a TriangleBvh of its own. Measured against
// a TriangleBvh per 2.5 m tile on an irregular and a float-rounded terrain: docs/results.md.

#include <btBulletCollisionCommon.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "autoscan/sim/mesh.h"
#include "grid_walk.h"
#include "ray_triangles.h"
#include "triangle_bvh.h"

namespace autoscan::sim::detail {

class RayCells {
 public:
  /// Cells listing more triangles than this are cast through a BVH of their own.
  static constexpr std::uint32_t kDense = 16;
  /// At most this many cells: a mesh of many tiny triangles over a large extent gets larger cells.
  static constexpr long kMaxCells = 1L << 21;

  explicit RayCells(const TriangleMesh& mesh_W);
  ~RayCells();
  RayCells(const RayCells&) = delete;
  RayCells& operator=(const RayCells&) = delete;

  /// Casts the piece [s0, s1] of the segment g into `result`, reporting `object` and the mesh's
  /// triangle index for a hit closer than its closest so far; only where the piece is within
  /// [band_lo, band_hi] in height (the terrain's heights where the caller knows them).
  void CastPiece(const RaySegment& g, double s0, double s1, const btCollisionObject& object,
                 btCollisionWorld::RayResultCallback& result,
                 double band_lo = -std::numeric_limits<double>::infinity(),
                 double band_hi = std::numeric_limits<double>::infinity()) const;

  double CellSize() const { return grid_.size_x; }
  long Cells() const { return grid_.cells_x * grid_.cells_y; }
  /// The most triangles a cell lists.
  std::uint32_t MostListed() const { return most_listed_; }

 private:
  struct Cell {
    float z_lo = std::numeric_limits<float>::max(), z_hi = -std::numeric_limits<float>::max();
    std::uint32_t first = 0;  // into listed_, or into dense_ when count > kDense
    std::uint32_t count = 0;
  };
  struct Dense;  // a dense cell's BVH and its triangles' indices in the mesh
  struct Listed {
    std::uint32_t triangle;
    float z_lo, z_hi;  // the height range of its part over the cell [m]
  };
  // Triangle t listed in the cell with its corner at (cx, cy), its part over the cell grown by
  // `grow` [m].
  static Listed Entry(const std::vector<btVector3>& corners, std::uint32_t t, double cx, double cy,
                      double size, double grow);
  // The cell's triangles, the last listed, into a BVH of their own.
  void MakeDense(const std::vector<btVector3>& corners, Cell& cell);
  CellGrid grid_;
  std::vector<Cell> cells_;     // row-major
  std::vector<Listed> listed_;  // the cells' triangles, cell by cell
  RayTriangles tests_;          // the mesh's triangles, in its order
  std::vector<std::unique_ptr<Dense>> dense_;
  std::uint32_t most_listed_ = 0;
};

}  // namespace autoscan::sim::detail

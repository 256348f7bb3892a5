#pragma once
// The static world for ray casting: the terrain cut into square tiles that list the objects whose
// boxes stand on them. A ray visits the tiles under it front to back (a 2D grid walk), asking
// the objects listed there whose boxes it crosses (a closed convex one as the planes of its
// faces, ray_convex.h; a few triangles one by one; else a TriangleBvh), and stopping after the
// first tile in which it hits before leaving it. The terrain is cast in the same walk where the
// ray is within a tile's height range: cell by cell on a regular height grid (RayGrid), else
// through the cells of RayCells, each listing its few triangles (measured against a TriangleBvh
// per tile: docs/results.md). Bullet's own BVH walk has no such early exit: a long grazing ray
// walks every node its box overlaps.

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "autoscan/sim/mesh.h"
#include "ray_cells.h"
#include "ray_convex.h"
#include "ray_grid.h"
#include "ray_triangles.h"
#include "triangle_bvh.h"

namespace autoscan::sim::detail {

/// Slab tests of the segment from -> to against boxes, its inverse direction computed once (the
/// segment is tested against every box listed under it). Clip is false when the segment misses
/// the box [lo, hi], else `enter` and `exit` get the fractions along it inside the box (enter 0
/// when it starts inside). Arithmetic in S on the coordinates' differences.
template <class V, class S>
struct SegmentSlabs {
  SegmentSlabs(const V& start, const V& end) : from(start) {
    for (int k = 0; k < 3; ++k) {
      const S d = S(end[k]) - S(start[k]);
      parallel[k] = d == S(0);
      inverse[k] = parallel[k] ? S(0) : S(1) / d;
    }
  }
  /// The same tests with the reciprocals of the segment's direction given (0 along an axis it
  /// does not move along), as a RaySegment holds them.
  SegmentSlabs(const V& start, const S (&inverse_of)[3]) : from(start) {
    for (int k = 0; k < 3; ++k) {
      parallel[k] = inverse_of[k] == S(0);
      inverse[k] = inverse_of[k];
    }
  }
  bool Clip(const V& lo, const V& hi, S& enter, S& exit) const {
    enter = S(0);
    exit = S(1);
    for (int k = 0; k < 3; ++k) {
      if (parallel[k]) {
        if (from[k] < lo[k] || from[k] > hi[k]) return false;
        continue;
      }
      // Without branches on the order of a and b: which is nearer varies from box to box.
      const S a = (S(lo[k]) - S(from[k])) * inverse[k], b = (S(hi[k]) - S(from[k])) * inverse[k];
      enter = std::max(enter, std::min(a, b));
      exit = std::min(exit, std::max(a, b));
    }
    return enter <= exit;
  }
  V from;
  S inverse[3];
  bool parallel[3];
};

/// Casts the piece [s0, s1] of the segment g against a static triangle mesh in the world frame,
/// through its BVH (front to back, cut short by the closest hit), and reports a hit closer than
/// result.m_closestHitFraction at its fraction along g, as `object`.
void CastPiece(const RaySegment& g, const FloatSlabs& slabs, double s0, double s1,
               const btCollisionObject& object, const TriangleBvh& bvh,
               btCollisionWorld::RayResultCallback& result);
/// The same on the segment from -> to.
void CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
               const btCollisionObject& object, const TriangleBvh& bvh,
               btCollisionWorld::RayResultCallback& result);

/// As CastPiece, testing each triangle of a small mesh in turn, without a BVH walk.
void CastTriangles(const RaySegment& g, const btCollisionObject& object,
                   const RayTriangles& triangles, btCollisionWorld::RayResultCallback& result);
/// The same on the segment from -> to.
void CastTriangles(const btVector3& from, const btVector3& to, const btCollisionObject& object,
                   const RayTriangles& triangles, btCollisionWorld::RayResultCallback& result);

class RayTiles {
 public:
  /// The tiles' size [m]. Measured with `autoscan bench lidar` against 2.5 and 10 m, after the
  /// terrain's cells (RayCells) took the triangles out of the tiles: 5 m as fast or faster on
  /// every scene tried (docs/results.md).
  static constexpr double kTile = 5.0;
  /// Tiles of `tile` metres over the mesh's x-y bounds; hits report `user_index` as their body.
  RayTiles(const TriangleMesh& mesh_W, int user_index, double tile = kTile);
  ~RayTiles();
  RayTiles(const RayTiles&) = delete;
  RayTiles& operator=(const RayTiles&) = delete;

  /// Lists a static object in the tiles its box covers, so that Cast asks it in turn, once per
  /// ray, when the ray also crosses its box. A triangle mesh at the identity is cast by its own
  /// structures (ray_convex.h, its triangles or a TriangleBvh), any other shape by Bullet.
  void AddObject(const btCollisionObject* object, const btVector3& lo, const btVector3& hi);
  /// As AddObject for a body whose triangles (`corners`, 3 per triangle, world frame) are given;
  /// `convex`, the solid they close when the caller has found it, else looked for here.
  void AddTriangles(const btCollisionObject* object, const std::vector<btVector3>& corners,
                    const btVector3& lo, const btVector3& hi,
                    std::unique_ptr<ConvexSolid> convex = nullptr);

  /// How each body is cast, by its index (`bodies` of them): the terrain "grid" (cell by cell on
  /// its height grid) or "cells" (RayCells); an object "faces" (a convex solid's
  /// planes), "triangles" (a few, one by one), "bvh" or "bullet" (btCollisionWorld's
  /// rayTestSingle on its shape, the slow path); a body cast in pieces lists each piece's way
  /// once, joined by "+".
  std::vector<std::string> BodyPaths(std::size_t bodies) const;
  /// Lists a static body whose mesh (world frame) is `object`'s: one made of a few separate
  /// pieces (a tree's trunk and crown) is listed piece by piece, each with its own box grown by
  /// `margin`, so that a ray crossing the body's box but not a piece's skips that piece; one of
  /// many (leaf cards around a trunk) as its pieces that close convex solids and the rest.
  void AddBody(const TriangleMesh& mesh_W, const btCollisionObject* object, int user_index,
               const btVector3& lo, const btVector3& hi, double margin);

  /// What one casting thread keeps between rays: per object, the number of the last ray that
  /// asked it, so that an object standing on several of the tiles under a ray is asked once
  /// without a search. A cache line of its own: the threads' counters side by side made the line
  /// bounce between the cores on every ray.
  struct alignas(64) Asked {
    std::vector<std::uint32_t> by_ray;
    std::uint32_t ray = 0;
  };

  /// Casts from -> to (world frame) into `result`, which keeps the closest hit; `asked` is the
  /// calling thread's own.
  void Cast(const btVector3& from, const btVector3& to, btCollisionWorld::RayResultCallback& result,
            Asked& asked) const;

 private:
  struct Tile;
  // An object listed on a tile, with its box's height range: a ray passing above or below that
  // within the tile skips the object there without reading it (it is still asked in another
  // tile of its box that the ray crosses at its height).
  struct Listed {
    int object;        // index into objects_
    float z_lo, z_hi;  // its box's height range [m]
  };
  // What the grid walk reads of a tile, packed so that a ray's walk reads one small slot per
  // tile: its terrain's height range (empty: lo > hi), the objects listed on it and the height
  // range of all their boxes: a ray passing above or below that skips the list at once (most tiles
  // a ray crosses hold none of their objects at its height).
  struct Cell {
    float z_lo = std::numeric_limits<float>::max(), z_hi = -std::numeric_limits<float>::max();
    const Listed* objects = nullptr;
    int n_objects = 0;
    float objects_z_lo = std::numeric_limits<float>::max();
    float objects_z_hi = -std::numeric_limits<float>::max();
  };
  struct Object {
    const btCollisionObject* object;
    btVector3 lo, hi;
    // How it is cast, the first that is set; none: btCollisionWorld::rayTestSingle on its shape.
    std::unique_ptr<ConvexSolid> convex;  // its faces' planes when a closed convex mesh
    std::unique_ptr<RayTriangles> small;  // its triangles one by one when a few
    std::unique_ptr<TriangleBvh> bvh;     // else its triangles' BVH
  };
  // Lists object `index` (its box lo, hi) in the tiles the box covers.
  void List(int index, const btVector3& lo, const btVector3& hi);
  Tile& Make(long ix, long iy);
  std::vector<Object> objects_;
  std::vector<std::unique_ptr<btCollisionObject>> pieces_;  // what the pieces of bodies report
  std::vector<int> overhanging_;  // objects whose boxes reach past the grid: asked on leaving it
  double x0_ = 0, y0_ = 0, size_ = 5.0, inv_size_ = 0.2;  // inv_size_ = 1 / size_
  long nx_ = 0, ny_ = 0;
  std::vector<std::unique_ptr<Tile>> tiles_;  // nx * ny, null where nothing lies
  std::vector<Cell> cells_;                   // nx * ny
  std::unique_ptr<RayGrid> grid_;             // the terrain's height grid, if it is one
  std::unique_ptr<RayCells> terrain_cells_;   // else its triangles in cells
  btCollisionObject terrain_object_;          // what a hit on the terrain reports
};

}  // namespace autoscan::sim::detail

#pragma once
/// What the world really is, for metrics: the drivable ground cells of the scan region and the
/// distance to the true surfaces.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "autoscan/sim/world.h"

namespace autoscan::sim {

/// Centres of the `cell`-sized grid cells inside the world's region whose terrain is free of
/// objects up to `clearance` above it: outside every object's footprint, the convex hull of the
/// object's vertices that lie below terrain + clearance (a building's base, a trunk's foot; a
/// crown higher up is not in the way). Cells off the terrain are not drivable. The grid is
/// anchored at multiples of `cell`. Throws InputError for a non-positive cell or clearance.
std::vector<Eigen::Vector2d> DrivableCells(const World& world, double cell = 0.25,
                                           double clearance = 0.8);

/// How far the base of an object's mesh stands above the terrain at most [m]: over the vertices
/// within 1 cm of the mesh's lowest, the largest height above the terrain under them (0 when
/// none stands above it or over it). An object placed at the terrain height of its centre on a
/// slope floats where the ground falls away, and grazing rays pass under it.
double FloatingGap(const World& world, const TriangleMesh& mesh);

/// Distance from a point to the nearest triangle of any world body (terrain and objects): the
/// scanning-accuracy metric's ground truth. Triangles are bucketed in a uniform 3D grid.
class SurfaceDistance {
 public:
  /// Throws InputError for a non-positive cell.
  explicit SurfaceDistance(const World& world, double cell = 1.0);
  /// Exact point-triangle distance [m] to the nearest surface, or `max` when none is closer;
  /// `body` (may be null) gets the index into World::bodies() of that surface, or -1.
  double operator()(const Eigen::Vector3d& p, double max = 2.0, int* body = nullptr) const;

 private:
  struct Triangle {
    Eigen::Vector3d a, b, c;
    Eigen::Vector3d lo, hi;  // its bounding box
    int body;
  };
  std::uint64_t Key(long x, long y, long z) const;
  double Search(const Eigen::Vector3d& p, long reach, double best, int& body) const;
  double cell_;
  std::vector<Triangle> triangles_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace autoscan::sim

#pragma once
/// Procedural terrain: smooth random hills on a regular grid, turned into a triangle mesh.

#include <cstdint>

#include "autoscan/core/params.h"
#include "autoscan/sim/mesh.h"

namespace autoscan::sim {

/// Parameters of a procedural heightfield terrain: a world file's `terrain.heightfield`. Key,
/// unit, range, meaning and source of each: HeightfieldParamTable().
struct HeightfieldParams {
  double size_x = 60.0;
  double size_y = 60.0;
  double resolution = 0.5;
  double relief = 4.0;
  double feature_size = 20.0;
  double slope_deg = 0.0;
  std::uint64_t seed = 1;

  /// Throws InputError naming the field, its value and the rule.
  void Validate() const;
};
const core::ParamTable<HeightfieldParams>& HeightfieldParamTable();

/// Height [m] of the heightfield at (x, y), bilinear between grid nodes; the same values the
/// mesh is built from.
class Heightfield {
 public:
  explicit Heightfield(const HeightfieldParams& params);
  double HeightAt(double x, double y) const;
  /// Triangle mesh of the grid, two triangles per cell, Z up.
  TriangleMesh ToMesh() const;
  int nodes_x() const { return nx_; }
  int nodes_y() const { return ny_; }

 private:
  double Node(int i, int j) const { return heights_[static_cast<std::size_t>(j) * nx_ + i]; }
  HeightfieldParams params_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<double> heights_;  // [m], row-major in y, size nx * ny
};

}  // namespace autoscan::sim

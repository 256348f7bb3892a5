#pragma once
/// Terrain from a raster file: a GeoTIFF elevation model (or any raster GDAL reads, its
/// georeferencing giving the cell size and its values the heights in metres), or a grey height
/// image (PNG) with a stated size and height range, as Gazebo's <heightmap> takes one.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "autoscan/sim/mesh.h"

namespace autoscan::sim {

/// A world file's `terrain.heightmap` (format: docs/worlds.md).
struct HeightmapSpec {
  std::string file;                             // resolved raster file
  std::optional<Eigen::Vector2d> size;          // extent x, y [m]; else from the georeferencing
  std::optional<Eigen::Vector2d> height_range;  // heights of black and white [m], for an image
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // grid centre x, y; height offset z [m]
};

/// Heights on a regular grid of nodes: node (i, j) is at x0 + i dx, y0 + j dy.
struct HeightGrid {
  int nx = 0, ny = 0;  // nodes along x and y, each >= 2
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  std::vector<double> heights;  // [m], row-major in y (j * nx + i)
  double At(int i, int j) const { return heights[static_cast<std::size_t>(j) * nx + i]; }
};

/// Reads the raster's first band into a grid centred on `position` (x, y), raised by
/// `position.z`: an image's heights are its height_range's, a DEM's lowest node is at 0. Image rows
/// run from +y (the top row, north in a DEM) to -y. Throws InputError naming the file and the fix
/// for an unreadable file, a rotated or geographic (degrees) georeferencing, a raster without one
/// when no size is given, NoData cells, or fewer than two nodes along an axis.
HeightGrid LoadHeightmap(const HeightmapSpec& spec);

/// The same surface on nodes at most `max_spacing` [m] apart: each cell split into k x k by
/// bilinear interpolation, k the smallest integer that makes it so (k = 1 returns the grid).
HeightGrid RefineGrid(const HeightGrid& grid, double max_spacing);

/// Two triangles per cell, split along the (i, j)-(i+1, j+1) diagonal, Z up.
TriangleMesh GridMesh(const HeightGrid& grid);

}  // namespace autoscan::sim

#pragma once
/// Meshes of the kinds users bring, made from a seed, for tests and `autoscan bench lidar`:
/// an irregular terrain, a terrain grid with float noise, and a tree with leaf cards.

#include <cstdint>

#include "autoscan/sim/mesh.h"

namespace autoscan::sim {

/// A terrain mesh that is not a grid: `cells` x `cells` quads over a square of `size` metres
/// centred on the origin, every inner vertex moved by up to 0.4 of a cell in x and y, heights
/// from a few sines (`relief` metres peak to peak), and each quad split along a random diagonal.
TriangleMesh JitteredTerrain(double size, int cells, double relief, std::uint64_t seed);

/// A height grid as a mesh file exported in single precision holds it: `cells` x `cells` cells of
/// `size` / `cells` metres, every coordinate rounded to float, the last column and row of cells
/// 1 % narrower (an extent that is no whole number of cells), gentle hills of `relief` metres.
TriangleMesh FloatNoiseGrid(double size, int cells, double relief);

/// A tree as modelling tools make them: a trunk (a 12-sided cylinder, `height` * 0.45 tall) and
/// `cards` leaf cards (single quads, two triangles each, about 0.5 m, at random angles) filling
/// a crown of radius `crown_radius` from 35 % of the height to the top. Base at the origin.
TriangleMesh LeafCardTree(double height, double crown_radius, double trunk_radius, int cards,
                          std::uint64_t seed);

}  // namespace autoscan::sim

#pragma once
/// What the world really is, for metrics: the drivable ground cells of the scan region.

#include <Eigen/Core>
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

}  // namespace autoscan::sim

#pragma once
// The world's drivable ground, read from the world itself: what a planner that by design needs
// the scene known (the Fermat-spiral coverage) is given.

#include "autoscan/planner/fermat_spiral.h"
#include "autoscan/sim/vehicle_params.h"
#include "autoscan/sim/world.h"

namespace autoscan::trial {

/// The drivable cells of the metrics' ground truth (sim::DrivableCells: inside the region, on
/// the terrain, off every object's footprint) whose terrain the robot climbs: neither slope
/// across the cell (central differences a half cell either side) steeper than the drive's
/// max_slope_deg. Cells of `cell` on DrivableCells' grid.
planner::DrivableRaster KnownDrivableArea(const sim::World& world, const sim::VehicleParams& drive,
                                          double cell = 0.25);

}  // namespace autoscan::trial

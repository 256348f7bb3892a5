#pragma once
// Where the robot starts: the world's spawn checked against its region, or one drawn from a seed.

#include <cstdint>
#include <string>

#include "autoscan/core/pose.h"
#include "autoscan/sim/robot_model.h"
#include "autoscan/sim/vehicle.h"
#include "autoscan/sim/world.h"

namespace autoscan::trial {

/// How many spawns DrawSpawn draws for one seed before it gives up.
inline constexpr int kSpawnDraws = 200;

/// A spawn for `seed` > 0: a drivable 0.5 m cell of the region with drivable cells at least
/// `margin` all around it, and a heading, both drawn from the seed; drawn again (the seed's
/// sequence goes on) while the robot placed there would overlap an object or the terrain, which
/// is checked against the exact geometry (objects smaller than a cell slip between the cells).
/// Throws core::InputError naming the seed when the world has no such cell or none of
/// kSpawnDraws draws is clear. `world` is left as it was.
core::Pose2 DrawSpawn(sim::World& world, const sim::RobotModel& robot,
                      const sim::VehicleParams& drive, std::uint64_t seed, double margin = 1.5);

/// Throws core::InputError when the world's spawn lies outside its region.
void CheckSpawnInRegion(const sim::WorldSpec& spec);

}  // namespace autoscan::trial

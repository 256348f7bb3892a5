#pragma once
// Where the robot starts: the world's spawn checked against its region, or one drawn from a seed.

#include <cstdint>
#include <string>

#include "autoscan/core/pose.h"
#include "autoscan/sim/world.h"

namespace autoscan::trial {

/// A spawn for `seed` > 0: a drivable 0.5 m cell of the region with drivable cells at least
/// `margin` all around it, and a heading, both drawn from the seed. Throws core::InputError when
/// the world has no such cell.
core::Pose2 DrawSpawn(const sim::World& world, std::uint64_t seed, double margin = 1.5);

/// Throws core::InputError when the world's spawn lies outside its region.
void CheckSpawnInRegion(const sim::WorldSpec& spec);

}  // namespace autoscan::trial

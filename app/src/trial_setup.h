#pragma once
// Checks made before a trial starts: where it may write, and where the robot starts.

#include <cstdint>
#include <string>

#include "autoscan/core/pose.h"
#include "autoscan/sim/world.h"

namespace autoscan::app {

/// A trial folder is written over only when it holds a trial (a metrics.json with
/// "kind": "autoscan trial") and `force` is set; any other non-empty folder or file is refused.
/// Throws core::InputError.
void CheckTrialFolder(const std::string& dir, bool force);

/// A spawn for `seed` > 0: a drivable 0.5 m cell of the region with drivable cells at least
/// `margin` all around it, and a heading, both drawn from the seed. Throws core::InputError when
/// the world has no such cell.
core::Pose2 DrawSpawn(const sim::World& world, std::uint64_t seed, double margin = 1.5);

/// Throws core::InputError when the world's spawn lies outside its region.
void CheckSpawnInRegion(const sim::WorldSpec& spec);

}  // namespace autoscan::app

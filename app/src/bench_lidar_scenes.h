#pragma once
// The built-in scenes of `autoscan bench lidar`, each made from fixed seeds, meshes written to a
// scratch folder while the world is built.

#include <memory>
#include <string>
#include <vector>

#include "autoscan/sim/world.h"

namespace autoscan::app {

/// Names of the built-in scenes, the default first.
const std::vector<std::string>& BenchLidarSceneNames();

/// Builds a scene by name (one of BenchLidarSceneNames(); else InputError with the list) and
/// prints one line saying what it holds.
std::unique_ptr<sim::World> MakeBenchLidarScene(const std::string& name);

}  // namespace autoscan::app

#pragma once
// The project's own simple Husky visual meshes, made from primitives with Clearpath's
// published dimensions (base 0.9874 x 0.5709 x 0.2475 m, wheel radius 0.1651 m, width 0.1143 m).

#include <string>
#include <utility>
#include <vector>

#include "autoscan/sim/mesh.h"

namespace autoscan::sim {

/// (name, mesh in its link frame) for chassis, wheel, mast and lidar.
std::vector<std::pair<std::string, TriangleMesh>> HuskyVisualMeshes();

}  // namespace autoscan::sim

#pragma once
// What `autoscan world import` takes from a Gazebo world before it becomes a world file: each
// static collision with its world pose, shape and file.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "autoscan/sim/world_import.h"

namespace autoscan::sim::detail {

struct ImportedBody {
  enum class Kind { kBox, kCylinder, kSphere, kPlane, kMesh, kHeightmap };
  Kind kind = Kind::kBox;
  std::string name;      // the model's scoped name (outer/inner), with link/collision if needed
  std::string semantic;  // class name from the class table
  Eigen::Isometry3d X_W = Eigen::Isometry3d::Identity();  // the shape's own frame in the world
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   // box sizes; plane (x, y); heightmap (x, y, z)
  double radius = 0.0, length = 0.0;                // cylinder, sphere [m]
  std::string uri;                                  // mesh or heightmap URI as written
  std::string file;                                 // the absolute file it names
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // mesh
  bool y_up = false;                                // a Collada mesh that says Y_UP
  std::string node;                                 // mesh: the <submesh> to take
};

struct ImportedWorld {
  std::string name;
  std::string source;                   // the SDF file
  std::vector<std::string> model_path;  // absolute folders model:// URIs resolved in
  std::vector<ImportedBody> bodies;
};

/// Chooses the terrain (the first heightmap, else the first mesh of class ground, else the first
/// plane, else a plane under everything) and composes the world file to be written at `out`
/// (file references relative to its folder, model:// URIs kept with a model_path) into the
/// report, with its counts and terrain line.
void ComposeWorldFile(const ImportedWorld& world, const std::string& out, WorldImport& report);

}  // namespace autoscan::sim::detail

#pragma once
/// Exceptions thrown by autoscan::sim at its boundaries (files, URDF, meshes, YAML).

#include <string>
#include <utility>

#include "autoscan/core/errors.h"

namespace autoscan::sim {

/// A failure of the simulator that is not the user's input (a write that fails, Bullet state).
class SimError : public core::Error {
 public:
  using core::Error::Error;
};

/// A user-supplied input (world file, URDF, mesh, parameter) is missing or invalid: the shared
/// core::InputError, named here so the simulator's code reads as before.
using core::InputError;

/// The robot cannot be placed in the world (off the terrain, inside an object).
class SpawnError : public core::InputError {
 public:
  /// `in_the_way`: what the robot would overlap ("object 'oak_1'", "the terrain"); empty when
  /// the pose is off the terrain.
  explicit SpawnError(const std::string& message, std::string in_the_way = "")
      : core::InputError(message), in_the_way_(std::move(in_the_way)) {}
  const std::string& in_the_way() const { return in_the_way_; }

 private:
  std::string in_the_way_;
};

}  // namespace autoscan::sim

#pragma once
/// Exceptions thrown by autoscan::sim at its boundaries (files, URDF, meshes, YAML).

#include <stdexcept>
#include <string>

namespace autoscan::sim {

/// Base of every error autoscan::sim throws.
class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A user-supplied input (world file, URDF, mesh, parameter) is missing or invalid.
/// The message names the file, the element and how to fix it.
class InputError : public SimError {
 public:
  using SimError::SimError;
};

/// The robot cannot be placed in the world (off the terrain, inside an object).
class SpawnError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace autoscan::sim

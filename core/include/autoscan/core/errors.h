#pragma once
/// The errors every autoscan library throws at its boundaries (files, flags, parameters, URDF,
/// meshes, YAML, EGL set-up). The command line turns a core::InputError into one line on stderr
/// and exit code 2, any other error into exit code 1, in one place (app/src/main.cpp).

#include <stdexcept>
#include <string>

namespace autoscan::core {

/// Base of every error an autoscan library throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Input a user can fix (a file, a flag, a parameter, a world the robot cannot spawn in): the
/// message names the file, the element and the fix. Each module's input errors derive from it.
class InputError : public Error {
 public:
  using Error::Error;
};

}  // namespace autoscan::core

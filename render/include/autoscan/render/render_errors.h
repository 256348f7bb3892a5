#pragma once
/// Exceptions thrown by autoscan::render.

#include <stdexcept>

namespace autoscan::render {

/// Base of every error autoscan::render throws (EGL or GL failures).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A user-supplied value or file is invalid (size, path, camera name); the message says how to fix
/// it.
class RenderInputError : public RenderError {
 public:
  using RenderError::RenderError;
};

}  // namespace autoscan::render

#pragma once
/// Exceptions thrown by autoscan::render.

#include "autoscan/core/errors.h"

namespace autoscan::render {

/// Base of the failures autoscan::render throws (EGL or GL failures).
class RenderError : public core::Error {
 public:
  using core::Error::Error;
};

/// A user-supplied value or file is invalid (size, path, camera name); the message says how to fix
/// it.
class RenderInputError : public core::InputError {
 public:
  using core::InputError::InputError;
};

}  // namespace autoscan::render

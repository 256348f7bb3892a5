#pragma once
/// Errors the planner library throws for input it cannot use.

#include "autoscan/core/errors.h"

namespace autoscan::planner {

/// Bad input to a planner function (a malformed cost matrix, NaN points, an unknown field):
/// the message says what is wrong and how to fix it.
class PlannerInputError : public core::InputError {
 public:
  using core::InputError::InputError;
};

}  // namespace autoscan::planner

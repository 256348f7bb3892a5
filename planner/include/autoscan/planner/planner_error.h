#pragma once
/// Errors the planner library throws for input it cannot use.

#include <stdexcept>

namespace autoscan::planner {

/// Bad input to a planner function (a malformed cost matrix, NaN points, an unknown field):
/// the message says what is wrong and how to fix it.
class PlannerInputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace autoscan::planner

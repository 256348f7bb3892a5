#pragma once
/// The online TSP of Sec. IV-B: the order in which to visit sites, given the cost of every leg.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::planner {

/// cost(i, j) is the cost of the leg from node i to node j: finite and >= 0, not necessarily
/// symmetric (the planner divides geodesic length by the destination's reward).
struct TourProblem {
  Eigen::MatrixXd cost;
  int start = 0;           // the tour begins here (the robot)
  std::optional<int> end;  // none: the path may end anywhere; == start: a closed tour
};

/// The tour solver's params. Key, unit, range, meaning and source of each: TourParamTable().
struct TourParams {
  int exact_max_nodes = 14;
  int max_passes = 50;
  double time_limit_s = 1.0;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of TourParams.
const core::ParamTable<TourParams>& TourParamTable();

struct Tour {
  std::vector<int> order;    // every node once, order[0] == start; ends with end when given
  double cost = 0.0;         // sum of the legs, plus the leg back to start for a closed tour
  bool optimal = false;      // proven optimal (exact solver)
  bool time_capped = false;  // the heuristic stopped at time_limit_s (result may vary by machine)
};

/// Solves the tour exactly (Held-Karp dynamic programme) for at most exact_max_nodes nodes, else
/// by nearest neighbour construction improved with 2-opt and Or-opt moves until no move helps or
/// max_passes passes are done. Throws PlannerInputError for a non-square or empty matrix, a
/// negative or non-finite cost, or start/end out of range.
Tour SolveTour(const TourProblem& problem, const TourParams& params = {});

/// Cost of visiting `order` (and returning to order[0] when `closed`).
double TourCost(const Eigen::MatrixXd& cost, const std::vector<int>& order, bool closed);

}  // namespace autoscan::planner

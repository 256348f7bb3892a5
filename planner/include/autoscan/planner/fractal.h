#pragma once
/// Scan quality as the box-counting (fractal) dimension of each point's neighbourhood, Eq. (9):
/// D = lim log C(P, eps) / log(1 / eps), estimated as the least-squares slope of log C against
/// log(1 / eps) over a ladder of box sizes (Sec. V-A).

#include <Eigen/Core>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::core {
class ThreadPool;
}  // namespace autoscan::core

namespace autoscan::planner {

/// Box counting's params. Key, unit, range, meaning and source of each: FractalParamTable().
struct FractalParams {
  float radius = 1.0f;
  float finest_box = 0.1f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of FractalParams.
const core::ParamTable<FractalParams>& FractalParamTable();

/// The box ladder: eps_k = finest_box * 2^k for k = 0 .. K-1, with K the most levels whose
/// largest box (the neighbourhood cube, side finest_box * 2^K) fits in 2 * radius; at least 2.
/// Throws PlannerInputError for non-positive or non-finite sizes, or radius < finest_box.
int FractalLevels(const FractalParams& params);

/// Box-counting dimension of the points in the cube of side finest_box * 2^K centred on each
/// queried point, counting boxes on a grid anchored at the cube's corner, so that a plane
/// through the centre gives exactly 2, a line 1 and a filled volume 3 once sampled finer than
/// finest_box; sparse or partial surfaces fall below 2. O(k) per level for the k points in a cube.
/// Each level counts the fewest boxes over grids shifted by half a box per axis, which keeps
/// noisy surfaces at their dimension. A point with no neighbour gets 0. The points are bucketed
/// on cells of the cube's side, so a query reads the few cells its cube overlaps. Throws
/// PlannerInputError for a point that is not finite or a query that is not a point's index.
std::vector<float> BoxCountingDimension(const std::vector<Eigen::Vector3f>& points,
                                        const std::vector<std::size_t>& queries,
                                        const FractalParams& params = {});

/// The same at arbitrary centres (which need not be among the points), the centres shared among
/// the pool's threads (the result does not depend on their number).
std::vector<float> BoxCountingDimensionAt(const std::vector<Eigen::Vector3f>& points,
                                          const std::vector<Eigen::Vector3f>& centres,
                                          const FractalParams& params = {},
                                          core::ThreadPool* pool = nullptr);

/// The same for every point.
std::vector<float> BoxCountingDimension(const std::vector<Eigen::Vector3f>& points,
                                        const FractalParams& params = {});

}  // namespace autoscan::planner

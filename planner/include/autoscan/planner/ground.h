#pragma once
/// Ground and obstacle split of a world-frame cloud, robust on slopes and under canopies.
///
/// Instead of the paper's GP-INSAC, a lower envelope on a 2D grid: each cell keeps its lowest
/// return; the envelope there is the least (lowest return + tan(max_slope) x horizontal distance)
/// over the cells within `window`, and at a point the least (envelope + slope x distance) over
/// its own and the 8 neighbouring cells' lowest returns. A point is ground when it lies within
/// `tolerance` of the envelope, and nothing stands on it in its fine column up to 1 m (the foot
/// of a wall sits as low as the ground beside it; a canopy higher up leaves the ground below).
/// Canopy and walls sit above the envelope that their neighbours' visible ground sets; sloped
/// terrain up to max_slope stays under its own lowest returns.

#include <Eigen/Core>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::core {
class ThreadPool;
}  // namespace autoscan::core

namespace autoscan::planner {

/// The ground split's params. Key, unit, range, meaning and source of each: GroundParamTable().
struct GroundParams {
  float cell = 0.5f;
  float max_slope_deg = 30.0f;
  float window = 3.0f;
  /// A flat roof wider than 2 x window is its own envelope; the envelope also reaches this far
  /// on a coarse grid (cells of `window`) so that such roofs are not ground.
  float wide_window = 10.0f;
  float tolerance = 0.15f;
  float column_cell = 0.2f;
  float column_height = 0.3f;
  float step_radius = 0.4f;  // steps.h: the neighbourhood of the step test
  float drop_reach = 6.0f;   // steps.h: how far lower ground makes a drop's rim

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of GroundParams.
const core::ParamTable<GroundParams>& GroundParamTable();

/// One flag per point, true for ground, the cells and points shared among the pool's threads (the
/// result does not depend on their number). Throws PlannerInputError for non-positive sizes, a
/// slope outside (0, 89] degrees or a non-finite point.
std::vector<bool> SegmentGround(const std::vector<Eigen::Vector3f>& points_W,
                                const GroundParams& params = {}, core::ThreadPool* pool = nullptr);

}  // namespace autoscan::planner

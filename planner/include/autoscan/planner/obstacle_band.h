#pragma once
/// On a grid of the ground, what stands in the way of the robot and of the LiDAR's beams: returns
/// this far above the lowest return of their cell (a wall, a trunk, a parked car; not a kerb the
/// beams pass over, not a canopy they pass under). The next-best-view sweep and the frontier
/// explorer's projected map both use it.

namespace autoscan::planner {

inline constexpr float kObstacleBandLow = 0.3f;   // [m] above the cell's lowest return
inline constexpr float kObstacleBandHigh = 2.0f;  // [m]

}  // namespace autoscan::planner

#pragma once
/// Fermat-spiral coverage of a known drivable area (Zhao et al. 2016, "Connected Fermat spirals
/// for layered fabrication"; Wu et al. 2019, "Energy-efficient coverage path planning for general
/// terrain surfaces", the paper's [wu2019energy]): contour-parallel offsets of the area w apart
/// (Clipper), grouped into spiralable regions (chains of nested contours, each level one contour),
/// each region turned into a Fermat spiral whose start and end lie side by side on its outer
/// contour, and the regions joined through their parents into one route. The method needs the
/// scene known: it reads the drivable area, never the robot's scans. docs/planner.md#fermat-spiral.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::planner {

/// Known drivable ground on square cells.
struct DrivableRaster {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // centre of cell (0, 0), world frame [m]
  double cell = 0.25;                                // [m]
  int nx = 0, ny = 0;
  std::vector<std::uint8_t> drivable;  // nx * ny, row-major in y; nonzero: drivable

  bool At(long ix, long iy) const {
    return ix >= 0 && iy >= 0 && ix < nx && iy < ny &&
           drivable[static_cast<std::size_t>(iy * nx + ix)] != 0;
  }
  bool AnyDrivable() const {
    return std::any_of(drivable.begin(), drivable.end(), [](std::uint8_t v) { return v != 0; });
  }
  Eigen::Vector2d Centre(long ix, long iy) const {
    return origin + cell * Eigen::Vector2d(static_cast<double>(ix), static_cast<double>(iy));
  }
};

/// The Fermat-spiral coverage's params. Key, unit, range, meaning and source of each:
/// FermatSpiralParamTable().
struct FermatSpiralParams {
  float range = 12.0f;     // the LiDAR's useful range for ground coverage [m]
  float overlap = 0.3f;    // of two neighbouring passes' swaths
  float margin = 1.5f;     // the outermost contour's distance inside the area's edge [m]
  float clearance = 0.6f;  // links between contours keep the robot's centre this far in [m]
  float leg = 10.0f;       // the route is driven in legs of this length, each one target [m]

  /// The spacing w of the contours: two passes w apart see every point between them within
  /// range, their swaths overlapping by `overlap`: w = 2 x range x (1 - overlap).
  double Spacing() const { return 2.0 * range * (1.0 - overlap); }
  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of FermatSpiralParams.
const core::ParamTable<FermatSpiralParams>& FermatSpiralParamTable();

/// A coverage route and how it was made.
struct CoverageRoute {
  std::vector<Eigen::Vector2d> points;  // from the start, world frame [m]
  double length = 0.0;                  // [m]
  double spacing = 0.0;                 // w [m]
  int levels = 0;                       // offset levels with at least one contour
  int contours = 0;                     // connected offset contours over all levels
  int regions = 0;                      // spiralable regions, each one Fermat spiral
  int rerouted = 0;  // links that would leave the clearance, rerouted over the raster
  int left_out = 0;  // contours the robot cannot reach from the start, not in the route
};

/// The connected Fermat-spiral route over `area` from `start`: the region of the contour nearest
/// the start first, then the next nearest, each region's spiral entered where it comes nearest.
/// Throws PlannerInputError for bad params or an area without a drivable cell.
CoverageRoute FermatSpiralRoute(const DrivableRaster& area, const Eigen::Vector2d& start,
                                const FermatSpiralParams& params);

}  // namespace autoscan::planner

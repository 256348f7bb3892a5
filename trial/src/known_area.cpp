#include "known_area.h"

#include <cmath>
#include <optional>

#include "autoscan/sim/ground_truth.h"

namespace autoscan::trial {
namespace {

// The steeper of the terrain's slopes across the cell in x and in y [deg]; 90 off the terrain.
double SlopeDeg(const sim::World& world, const Eigen::Vector2d& c, double cell) {
  const double h = 0.5 * cell;
  const std::optional<double> east = world.TerrainHeight(c.x() + h, c.y());
  const std::optional<double> west = world.TerrainHeight(c.x() - h, c.y());
  const std::optional<double> north = world.TerrainHeight(c.x(), c.y() + h);
  const std::optional<double> south = world.TerrainHeight(c.x(), c.y() - h);
  if (!east || !west || !north || !south) return 90.0;
  const double rise = std::max(std::abs(*east - *west), std::abs(*north - *south));
  return std::atan2(rise, cell) * 180.0 / M_PI;
}

}  // namespace

planner::DrivableRaster KnownDrivableArea(const sim::World& world, const sim::VehicleParams& drive,
                                          double cell) {
  const std::vector<Eigen::Vector2d> cells = sim::DrivableCells(world, cell);
  planner::DrivableRaster area;
  area.cell = cell;
  if (cells.empty()) return area;
  Eigen::Vector2d lo = cells.front(), hi = lo;
  for (const Eigen::Vector2d& c : cells) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  area.origin = lo;
  area.nx = static_cast<int>(std::lround((hi.x() - lo.x()) / cell)) + 1;
  area.ny = static_cast<int>(std::lround((hi.y() - lo.y()) / cell)) + 1;
  area.drivable.assign(static_cast<std::size_t>(area.nx) * area.ny, 0);
  for (const Eigen::Vector2d& c : cells) {
    if (SlopeDeg(world, c, cell) > drive.max_slope_deg) continue;
    const long ix = std::lround((c.x() - lo.x()) / cell), iy = std::lround((c.y() - lo.y()) / cell);
    area.drivable[static_cast<std::size_t>(iy * area.nx + ix)] = 1;
  }
  return area;
}

}  // namespace autoscan::trial

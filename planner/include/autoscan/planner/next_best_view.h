#pragma once
/// Greedy next-best-view (Bircher et al. 2016, "Receding horizon next-best-view planner for 3D
/// exploration"): candidate views on the scanned ground, each scored by what a simulated sweep
/// from there would reveal on the planner's own map, weighted by exp(-lambda x path length).
/// The sweep model is 2D: rays over a grid of the map's points around the robot, blocked by
/// cells that hold obstacle points in the obstacle band (obstacle_band.h), counting the cells
/// with no map point at all.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/planner/scan_map.h"

namespace autoscan::planner {

/// The next-best-view rule's params. Key, unit, range, meaning and source of each:
/// NextBestViewParamTable().
struct NextBestViewParams {
  int candidates = 64;
  float radius = 15.0f;
  float range = 20.0f;
  int rays = 180;
  float cell = 0.5f;
  float lambda = 0.1f;
  int min_gain = 5;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of NextBestViewParams.
const core::ParamTable<NextBestViewParams>& NextBestViewParamTable();

/// What the map holds around a place, on square cells: nothing (unknown), something a ray passes
/// (open), or an obstacle standing in the beams' way (blocking).
class ViewGrid {
 public:
  enum State : std::uint8_t { kUnknown = 0, kOpen = 1, kBlocking = 2 };

  /// Cells of `cell` over the square of half side `half` about `centre`, from the map's points
  /// (a point the ground split has not labelled yet makes its cell open). `counts(p)` says
  /// whether an unknown cell at p is worth revealing (inside the scan region, say); all when
  /// empty.
  ViewGrid(const std::vector<MapPoint>& map, const Eigen::Vector2f& centre, float half, float cell,
           const std::function<bool(const Eigen::Vector2f&)>& counts = {});

  State At(const Eigen::Vector2f& p) const;
  /// The unknown cells worth revealing that `rays` rays out to `range` from `from` reach before
  /// a blocking cell (each counted once).
  int SweepGain(const Eigen::Vector2f& from, float range, int rays) const;

 private:
  long Index(const Eigen::Vector2f& p) const;  // -1 outside
  Eigen::Vector2f lo_;
  float cell_;
  int n_;
  std::vector<State> state_;
  std::vector<bool> worth_;                   // per cell: an unknown cell that counts
  mutable std::vector<std::uint32_t> stamp_;  // per cell: the sweep that last counted it
  mutable std::uint32_t sweep_ = 0;
};

}  // namespace autoscan::planner

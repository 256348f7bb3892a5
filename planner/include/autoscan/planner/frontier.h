#pragma once
/// What the map has seen of the ground, on a 2D grid of cells: cells holding ground points,
/// cells holding only obstacle points, and unknown cells. The frontier is the unknown cells
/// beside a ground cell. A visit site is worth its trip while frontier cells lie near it: the
/// paper's online TSP deletes sites "that are either visited or become rewardless" (abstract,
/// Sec. IV-B), and the guidance field alone (Eq. 6) does not say when a site has nothing left to
/// show, since phi depends on distances to the robot's past positions and to obstacles, not on
/// what was scanned.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::planner {

/// The frontier reward's params. Key, unit, range, meaning and source of each:
/// FrontierParamTable().
struct FrontierParams {
  float cell = 0.5f;
  float reward_radius = 6.0f;
  int min_cells = 4;
  float dismiss_radius = 3.0f;
  float min_clearance = 0.5f;
  float overhead = 2.0f;
  float range = 0.0f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of FrontierParams.
const core::ParamTable<FrontierParams>& FrontierParamTable();

/// An unknown cell beside scanned ground, and the ground cell it borders (its centre, at the
/// lowest ground height seen in it).
struct FrontierCell {
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  Eigen::Vector3f ground = Eigen::Vector3f::Zero();
};

class FrontierGrid {
 public:
  /// Throws PlannerInputError unless cell > 0.
  explicit FrontierGrid(float cell = 0.5f);

  void MarkGround(const Eigen::Vector3f& p);
  void MarkObstacle(const Eigen::Vector3f& p);
  /// Marks each point as ground (its flag set) or obstacle: the same grid as marking them one by
  /// one, with one map update per cell the batch touches. An obstacle point more than `overhead`
  /// above the lowest ground point of the batch in its cell or the 8 around it is left out (a
  /// tree's crown over ground not seen yet leaves that ground unknown; 0: none left out). Throws
  /// PlannerInputError unless there is one flag per point.
  void Mark(const std::vector<Eigen::Vector3f>& points, const std::vector<bool>& ground,
            float overhead = 0.0f);
  bool IsGround(const Eigen::Vector2f& p) const;
  bool IsKnown(const Eigen::Vector2f& p) const;

  /// The unknown cells with a ground cell among their four neighbours, for which `keep` holds
  /// (all when empty), ordered by cell (deterministic).
  std::vector<FrontierCell> Frontier(
      const std::function<bool(const Eigen::Vector2f&)>& keep = {}) const;

  float cell() const { return cell_; }
  std::size_t known_cells() const { return cells_.size(); }

 private:
  static constexpr std::uint8_t kGround = 1, kObstacle = 2;
  std::uint64_t Key(long ix, long iy) const;
  long Index(float v) const;
  void MarkOne(const Eigen::Vector3f& p, std::uint8_t flag);
  /// Per point, whether it is an obstacle point more than `overhead` above the batch's ground
  /// around it.
  std::vector<bool> Overhead(const std::vector<Eigen::Vector3f>& points,
                             const std::vector<bool>& ground, float overhead) const;
  struct Cell {
    std::uint8_t flags = 0;
    float ground_z = 0.0f;  // lowest ground point seen in the cell
  };
  /// Or-s `flags` into a cell and keeps the lower ground height (the cell's on a tie).
  static void Merge(Cell& into, std::uint8_t flags, float ground_z);
  const Cell* Find(long ix, long iy) const;
  std::uint8_t Flags(long ix, long iy) const;
  float cell_;
  std::unordered_map<std::uint64_t, Cell> cells_;
};

/// How many of `cells` lie within `radius` of p (horizontally).
int CountWithin(const std::vector<FrontierCell>& cells, const Eigen::Vector2f& p, float radius);

}  // namespace autoscan::planner

#pragma once
/// Frontier exploration on an OctoMap octree (Hornung et al. 2013, the library the paper's
/// comparison used through ROS): revolutions are inserted as rays from the sensor (free voxels
/// along each ray, the end occupied, rays capped at a range). As octomap_server's projected map
/// feeds explore_lite in a ROS setup, the octree is projected onto the ground plane, a column per
/// cell of the resolution: free where its lowest occupied voxel (the ground) has no occupied voxel
/// in the obstacle band above it (obstacle_band.h), an obstacle where it has, unknown where the
/// column holds no occupied voxel (no return has come from its ground). Frontier cells are free
/// cells with an unknown 4-neighbour, grouped 8-connected as explore_lite groups its frontiers.
/// OctoMap stays out of this header.

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <vector>

#include "autoscan/core/params.h"

namespace autoscan::planner {

/// The frontier explorer's params. Key, unit, range, meaning and source of each:
/// FrontierExplorerParamTable().
struct FrontierExplorerParams {
  float resolution = 0.4f;
  float max_range = 25.0f;
  int every = 5;
  float potential_scale = 3.0f;
  float gain_scale = 1.0f;
  float min_size = 0.75f;
  float blacklist_radius = 2.0f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of FrontierExplorerParams.
const core::ParamTable<FrontierExplorerParams>& FrontierExplorerParamTable();

/// A connected group of frontier cells on the ground plane.
struct FrontierCluster {
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // mean of its cells' ground points [m]
  float size_m = 0.0f;                                 // its cells x the resolution
  std::size_t cells = 0;
};

class OctreeFrontier {
 public:
  enum class State { kUnknown, kFree, kOccupied };
  enum class Cell { kUnknown, kFree, kObstacle };  // of the projected map

  /// Throws PlannerInputError for bad params.
  explicit OctreeFrontier(const FrontierExplorerParams& params);
  ~OctreeFrontier();
  OctreeFrontier(OctreeFrontier&&) noexcept;
  OctreeFrontier& operator=(OctreeFrontier&&) noexcept;

  /// Inserts one revolution's world points as rays from `sensor` (each cell once per scan);
  /// returns the wall time it took [ms].
  double Insert(const std::vector<Eigen::Vector3f>& points_W, const Eigen::Vector3f& sensor);
  /// The octree's voxel at p.
  State At(const Eigen::Vector3f& p) const;
  /// Projects the octree onto the ground plane (done on demand: a plan's frontier is the map's
  /// as it stands).
  void Project();
  /// The projected map's cell at (x, y), as of the last Project().
  Cell CellAt(float x, float y) const;
  /// The frontier cells' ground points (the cell's centre at its ground voxel's height), by cell.
  std::vector<Eigen::Vector3f> FrontierCells() const;
  /// Frontier cells (FrontierCells(), or some of them) grouped 8-connected; in the order of their
  /// first cell (deterministic).
  std::vector<FrontierCluster> Clusters(const std::vector<Eigen::Vector3f>& cells) const;

  std::size_t memory_bytes() const;
  std::size_t leaves() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autoscan::planner

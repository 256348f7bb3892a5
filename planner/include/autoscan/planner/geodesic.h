#pragma once
/// Geodesic paths over the scanned ground (Sec. IV-B): a kNN graph of ground points whose edges
/// keep the robot clear of obstacle points, searched with A*.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/planner/point_index.h"

namespace autoscan::planner {

/// The path graph's params. Key, unit, range, meaning and source of each: GeodesicParamTable().
struct GeodesicParams {
  int k = 8;
  float max_edge = 1.5f;
  float clearance = 1.0f;
  // What the robot drives over, set from the robot (trial::PlannerSetup::drive), not keys of the
  // table: an edge may rise or fall by max_step plus tan(max_slope) times its horizontal length.
  float max_step = 0.08f;
  float max_slope_deg = 30.0f;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of GeodesicParams.
const core::ParamTable<GeodesicParams>& GeodesicParamTable();

enum class PathStatus { kFound, kStartBlocked, kGoalBlocked, kUnreachable };
const char* PathStatusName(PathStatus status);

struct GeodesicPath {
  PathStatus status = PathStatus::kUnreachable;
  std::vector<std::size_t> nodes;       // ground point indices, start to goal
  std::vector<Eigen::Vector3f> points;  // their positions
  double length = 0.0;                  // [m]; 0 unless found
};

/// The graph, built once per planning cycle and queried for many site pairs.
class GroundGraph {
 public:
  /// Throws PlannerInputError for k < 1 or non-positive lengths.
  GroundGraph(std::vector<Eigen::Vector3f> ground, const std::vector<Eigen::Vector3f>& obstacles,
              const GeodesicParams& params = {});
  /// The same with the obstacles already indexed (a planning cycle shares one index).
  GroundGraph(std::vector<Eigen::Vector3f> ground, const PointIndex& obstacles,
              const GeodesicParams& params = {});
  ~GroundGraph();
  GroundGraph(GroundGraph&&) noexcept;

  /// Shortest path between the ground points nearest to `from` and `to` (within max_edge of
  /// each, else a blocked status). A* with the straight-line distance, which never overestimates
  /// the length of a path made of straight edges.
  GeodesicPath Find(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const;

  /// The clear node nearest to q within max_edge, or -1.
  long Attach(const Eigen::Vector3f& q) const;
  /// Dijkstra from node `source`: the geodesic length to every node (infinity where unreachable).
  std::vector<float> DistancesFrom(long source) const;
  /// The same lengths at `targets` only (infinity for a target of -1 or out of reach), the
  /// search stopping once every target is settled: what a row of the tour's costs needs.
  std::vector<float> DistancesTo(long source, const std::vector<long>& targets) const;

  std::size_t nodes() const;
  /// The nodes, indexed (node i is point i).
  const PointIndex& ground() const { return ground_; }
  std::size_t edges() const;
  /// Whether ground point i keeps the clearance.
  bool Clear(std::size_t i) const;

  struct Edge {
    std::uint32_t to;
    float length;  // [m]
  };
  /// Node i's edges, by neighbour.
  std::span<const Edge> EdgesOf(std::size_t i) const {
    return {edges_.data() + first_edge_[i], edges_.data() + first_edge_[i + 1]};
  }

 private:
  /// Dijkstra from `source` into g (sized to the nodes); with targets, only theirs are final.
  void Dijkstra(long source, const std::vector<long>& targets, std::vector<float>& g) const;
  GeodesicParams params_;
  PointIndex ground_;
  std::vector<std::uint8_t> clear_;  // per node: no obstacle point nearer than the clearance
  // Node i's edges are edges_[first_edge_[i], first_edge_[i + 1]), by neighbour.
  std::vector<std::uint32_t> first_edge_;
  std::vector<Edge> edges_;
};

}  // namespace autoscan::planner

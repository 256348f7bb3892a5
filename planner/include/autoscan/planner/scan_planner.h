#pragma once
/// Algorithm 1 of the paper: integrate scans, and on request plan the path to the next visit
/// site from the guidance field, the online TSP over the sites and the geodesic, refined path.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/fermat_spiral.h"
#include "autoscan/planner/fractal.h"
#include "autoscan/planner/frontier.h"
#include "autoscan/planner/geodesic.h"
#include "autoscan/planner/ground.h"
#include "autoscan/planner/guidance.h"
#include "autoscan/planner/next_best_view.h"
#include "autoscan/planner/octree_frontier.h"
#include "autoscan/planner/point_index.h"
#include "autoscan/planner/refine.h"
#include "autoscan/planner/route_legs.h"
#include "autoscan/planner/scan_map.h"
#include "autoscan/planner/split_cells.h"
#include "autoscan/planner/tour.h"

namespace autoscan::planner {

/// How a cycle chooses its target on the scanned ground. The planners registered beside "paper"
/// set it (their name says which; it is not a key): the rest of the cycle (map, ground split,
/// path graph, geodesic path, refinement) is the same for all, so a comparison isolates the
/// choice of where to go.
enum class TargetRule {
  kPaperTour,      // Algorithm 1: OA sites greedily, else the online TSP over BE sites
  kGreedy,         // the paper's sites, always the one of least d / max(tau floor, tau)
  kRandomWalk,     // a random reachable ground point within walk.radius, driven to, then another
  kNextBestView,   // the candidate view of the most unknown cells revealed x exp(-lambda d)
  kFrontier,       // the OctoMap frontier cluster of least potential x d - gain x size
  kCoverageRoute,  // the next leg of a route known in advance (SetRoute), driven as it is
};

/// The random walk's params. Key, unit, range, meaning and source of each: RandomWalkParamTable().
struct RandomWalkParams {
  float radius = 10.0f;
  float min_distance = 3.0f;
  std::uint64_t seed = 0;  // the trial's

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of RandomWalkParams.
const core::ParamTable<RandomWalkParams>& RandomWalkParamTable();

/// The paper's planner's params: its components' and its own. Key, unit, range, meaning and
/// source of each: PlannerParamTable(); `threads` and `region` come from the trial.
struct PlannerParams {
  MapParams map;
  float split_voxel = 0.0f;
  float planning_voxel = 0.25f;
  float obstacle_voxel = 0.2f;
  float graph_voxel = 0.7f;
  float quality_voxel = 0.75f;
  float blind_radius = 3.0f;
  float support_radius = 1.0f;
  int give_up_after = 5;
  GroundParams ground;
  GuidanceParams guidance;
  SiteParams sites;
  GeodesicParams geodesic;
  TourParams tour;
  FractalParams fractal;
  RefineParams refine;
  FrontierParams frontier;
  bool refine_path = true;
  bool smooth_paths = true;
  int history_k = 2;
  double history_spacing = 8.0;
  float reach_radius = 1.5f;
  float tau_floor = 0.5f;
  TargetRule rule = TargetRule::kPaperTour;
  RandomWalkParams walk;           // for TargetRule::kRandomWalk
  NextBestViewParams nbv;          // for TargetRule::kNextBestView
  FrontierExplorerParams explore;  // for TargetRule::kFrontier
  FermatSpiralParams fermat;       // for TargetRule::kCoverageRoute
  /// Threads for the stages that split (GHPR per viewpoint, box counting) and for the path graph,
  /// built beside the guidance field from 2 threads on: the plan is the same whatever their
  /// number.
  int threads = 1;
  /// The prescribed scan region (the paper's "prescribed region"), corners in order: sites are
  /// only proposed inside it. Empty: anywhere.
  std::vector<Eigen::Vector2f> region;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of PlannerParams.
const core::ParamTable<PlannerParams>& PlannerParamTable();
/// The same with the random walk's keys ("walk-*") added.
const core::ParamTable<PlannerParams>& RandomWalkPlannerParamTable();
/// The same with the next-best-view rule's keys ("nbv-*") added.
const core::ParamTable<PlannerParams>& NextBestViewPlannerParamTable();
/// The same with the frontier explorer's keys ("explore-*") added.
const core::ParamTable<PlannerParams>& FrontierPlannerParamTable();
/// The same with the Fermat-spiral coverage's keys ("fermat-*") added.
const core::ParamTable<PlannerParams>& FermatSpiralPlannerParamTable();

enum class PlanStatus { kPath, kDoneNoSites, kDoneBudget, kNoReachableSite };
const char* PlanStatusName(PlanStatus status);

/// Milliseconds per stage of one Plan() call (the paper's Table II). `geodesic` includes the
/// build of the path graph and the cycle's obstacle index, timed on the thread that builds them
/// beside the field's stages: with more than one thread the stages can sum to more than `total`.
struct StageTimes {
  double ground = 0, distance = 0, medial = 0, observability = 0, sites = 0, tour = 0, geodesic = 0,
         fractal = 0, refinement = 0, octree = 0, total = 0;
  /// The stages' names and values, in the order above. `octree`: the frontier explorer's
  /// insertions since the last plan (they run as scans arrive, so not inside `total`).
  static constexpr std::array<const char*, 11> kNames = {
      "ground",   "distance", "medial",     "observability", "sites", "tour",
      "geodesic", "fractal",  "refinement", "octree",        "total"};
  std::array<double, 11> Values() const {
    return {ground,   distance, medial,     observability, sites, tour,
            geodesic, fractal,  refinement, octree,        total};
  }
};

/// Milliseconds per part of the ground stage and of the path graph's build (inside `geodesic`),
/// for profiling: `autoscan bench planner` prints their medians. The ground stage's parts: the
/// envelope's split (the near filter and the moved voxels included), the step and drop tests,
/// the labels written, the frontier grid's marks and the planning area's thinning. The path
/// graph's: the labels partitioned and the obstacles thinned, the obstacle index, the support
/// grid, the nodes (thinned, supported, the blind disc) and the graph's edges.
struct PartTimes {
  static constexpr std::array<const char*, 6> kGroundNames = {"envelope", "steps",    "drops",
                                                              "labels",   "frontier", "thinning"};
  static constexpr std::array<const char*, 5> kGraphNames = {"obstacles", "obstacle index",
                                                             "support", "nodes", "edges"};
  std::array<double, kGroundNames.size()> ground{};
  std::array<double, kGraphNames.size()> graph{};
};

struct PlanResult {
  PlanStatus status = PlanStatus::kDoneNoSites;
  std::string reason;
  std::vector<Eigen::Vector3f> path;      // robot to target; empty unless kPath
  std::vector<Eigen::Vector3f> shortest;  // the geodesic before refinement, its corners cut
                                          // (as found with smooth_paths off)
  double length = 0.0;                    // of `path` [m]
  bool refined = false;                   // path: pulled toward under-scanned points
  bool smoothed = false;                  // path: the shortest's corners rounded, not pulled
  std::vector<Site> sites;                // the active set after this cycle
  std::vector<float> site_distance;       // geodesic from the robot per site; inf: unreachable
  int target = -1;                        // index into sites
  std::vector<int> tour;                  // BE visiting order (indices into sites) when the TSP ran
  bool time_capped = false;  // the tour's heuristic stopped at tour.time-limit: the plan depends
                             // on the machine's speed
  std::size_t frontier_cells = 0;         // unknown cells beside scanned ground, inside the region
  std::vector<Eigen::Vector3f> frontier;  // the ground cells they border (those that count)
  StageTimes ms;
  PartTimes parts;
  std::size_t area_ground = 0, area_obstacles = 0;  // points in the planning area
  // The map voxels the ground split labelled (near the robot) and the points its envelope ran
  // on (one per split cell, planner.split-voxel).
  std::size_t split_voxels = 0, split_points = 0;
};

/// Whether p (x, y) lies inside the region's corners by the even-odd rule; everywhere when they
/// are fewer than 3.
bool RegionContains(const std::vector<Eigen::Vector2f>& region, const Eigen::Vector3f& p);

class ScanPlanner {
 public:
  /// Throws PlannerInputError for bad params.
  explicit ScanPlanner(const PlannerParams& params = {});

  /// Adds one scan's world points, seen from `sensor` at time t.
  void Integrate(const std::vector<Eigen::Vector3f>& points_W, const Eigen::Vector3f& sensor,
                 double t);
  /// One cycle of Algorithm 1 from the robot's position: update the field and the active sites,
  /// pick the target (greedy over OA sites, else the online TSP over BE sites) and plan the
  /// path. `remaining_budget` is in metres of path; a path longer than that ends the run.
  PlanResult Plan(const Eigen::Vector3f& robot, double t, double remaining_budget);

  const ScanMap& map() const { return map_; }
  /// Confidence 1 - tau per map point (1 where no field was computed): what map.pcd carries.
  std::vector<float> Confidence() const;
  const std::vector<Eigen::Vector3f>& visited() const { return visited_; }
  /// Records a site as visited (the robot came within reach of it): no site is proposed within
  /// the reach radius of `p` again.
  void MarkVisited(const Eigen::Vector3f& p);
  /// Gives up on a site the robot could not reach (a stall): no site is proposed within half the
  /// NMS radius of `p` again, and active ones there are dropped.
  void Blacklist(const Eigen::Vector3f& p);
  const std::vector<Eigen::Vector3f>& blacklisted() const { return blacklist_; }
  /// The frontier explorer's octree (TargetRule::kFrontier), else null.
  const OctreeFrontier* octree() const { return octree_.get(); }
  /// The route TargetRule::kCoverageRoute drives, cut into legs of fermat.leg (before the first
  /// plan). Throws PlannerInputError for a route of fewer than 2 points.
  void SetRoute(std::vector<Eigen::Vector3f> route);
  /// The route being driven (TargetRule::kCoverageRoute, once set), else null.
  const RouteLegs* route() const { return route_.get(); }

 private:
  struct Cycle;       // one planning cycle's working data, passed from stage to stage
  struct CycleGraph;  // the cycle's obstacle index and path graph
  static CycleGraph BuildCycleGraph(const std::vector<std::uint8_t>& labels,
                                    const std::vector<Eigen::Vector3f>& positions,
                                    const Eigen::Vector3f& robot, const PlannerParams& params);
  // The stages of Plan(), in order.
  void SplitGround(Cycle& c, PlanResult& result);
  void MarkFrontier(const std::vector<std::size_t>& near, const std::vector<Eigen::Vector3f>& pts,
                    const std::vector<bool>& ground);
  void DistanceField(Cycle& c) const;
  void MedialField(Cycle& c);
  void ObservabilityField(Cycle& c);
  void UpdateSites(Cycle& c);
  bool Reevaluate(const Cycle& c, const core::VoxelIndex& area_cells, Site& s) const;
  void Reachability(Cycle& c, const GroundGraph& graph) const;
  void ChooseTarget(const Cycle& c, const GroundGraph& graph, PlanResult& result) const;
  std::vector<int> OnlineTour(const Cycle& c, const GroundGraph& graph, bool& time_capped) const;
  int GreedySite(const Cycle& c) const;
  static std::vector<float> SiteDistances(const Cycle& c);
  void ChooseWalkGoal(Cycle& c, const GroundGraph& graph, PlanResult& result);
  void ChooseView(Cycle& c, const GroundGraph& graph, PlanResult& result);
  void ChooseFrontier(Cycle& c, const GroundGraph& graph, PlanResult& result);
  void FollowRoute(Cycle& c, PlanResult& result);
  void AdvanceRoute(const Eigen::Vector3f& target);  // past the leg ending at target, if current
  int ScoreViews(Cycle& c, const std::vector<Eigen::Vector3f>& nodes,
                 const std::vector<std::size_t>& eligible, int& best);
  void PlanPath(const Cycle& c, const CycleGraph& built, PlanResult& result);
  bool Drivable(const CycleGraph& built, const Eigen::Vector3f& q) const;
  std::vector<Eigen::Vector3f> Shorten(const CycleGraph& built,
                                       const std::vector<Eigen::Vector3f>& geodesic) const;
  void Refine(const Cycle& c, const CycleGraph& built, PlanResult& result);
  std::vector<float> QualityNearPath(const Cycle& c, const std::vector<Eigen::Vector3f>& path,
                                     std::vector<Eigen::Vector3f>& candidates);

  PlannerParams params_;
  ScanMap map_;
  std::vector<std::pair<double, Eigen::Vector3f>> viewpoints_;  // (t, sensor position)
  std::vector<Site> active_;
  bool Blacklisted(const Eigen::Vector3f& p) const;
  /// A visited site lies within `radius` of p (horizontally).
  bool NearVisited(const Eigen::Vector3f& p, float radius) const;
  /// Sets each site's frontier count and drops those with fewer than frontier.min_cells.
  std::vector<Site> KeepRewarding(std::vector<Site> sites, const PointIndex& obstacles);
  bool InRegion(const Eigen::Vector3f& p) const;

  std::vector<Eigen::Vector3f> visited_;
  std::vector<Eigen::Vector3f> blacklist_;
  int unreachable_plans_ = 0;    // plans in a row that reached no site
  std::vector<bool> field_set_;  // per map point: tau was computed at least once
  // Per map voxel, its position (kept equal to the map's through ScanMap::TakeMoved) and its
  // label from the ground split: what a cycle's passes over the whole map read, packed.
  std::vector<Eigen::Vector3f> positions_;
  std::vector<std::uint8_t> labels_;
  std::vector<std::uint8_t> in_frontier_range_;  // per map voxel: seen from within its range
  SplitCells split_cells_;                       // the envelope's split works on one voxel per cell
  FrontierGrid frontier_;
  std::size_t frontier_cells_ = 0;
  std::vector<Eigen::Vector3f> frontier_ground_;  // the last cycle's frontier, as PlanResult's
  std::unique_ptr<core::ThreadPool> pool_;        // params_.threads in all
  std::optional<Eigen::Vector3f> walk_goal_;      // the random walk's, until reached or given up
  std::mt19937_64 walk_draws_;                    // seeded by walk.seed
  std::unique_ptr<OctreeFrontier> octree_;        // TargetRule::kFrontier only
  std::unique_ptr<RouteLegs> route_;              // TargetRule::kCoverageRoute only
  long revolutions_ = 0;                          // integrated so far
  double octree_ms_ = 0.0;                        // insertions since the last plan
};

}  // namespace autoscan::planner

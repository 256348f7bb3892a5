#include "autoscan/planner/scan_planner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <optional>
#include <utility>

#include "autoscan/core/thread_pool.h"
#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/steps.h"
#include "horizontal.h"
#include "support_grid.h"

namespace autoscan::planner {
namespace {

using core::VoxelKey;

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point since) {
  return 1e3 * std::chrono::duration<double>(Clock::now() - since).count();
}

// The wall time of consecutive parts of a stage: each call gives the milliseconds since the last
// (or since construction).
class Laps {
 public:
  double operator()() {
    const Clock::time_point now = Clock::now();
    const double ms = 1e3 * std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  Clock::time_point last_ = Clock::now();
};

// One point per voxel (the first in order): indices into `points`.
std::vector<std::size_t> Thin(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<std::size_t>& candidates, float voxel) {
  core::VoxelIndex seen;  // open addressing: no allocation per voxel
  // Room for a quarter of the candidates (the map's 0.1 m voxels thin to cells of 0.2-0.75 m):
  // the index grows a few times less on the way, without a table far larger than it needs.
  seen.Reserve(candidates.size() / 4);
  std::vector<std::uint64_t> keys(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k)
    keys[k] = VoxelKey(points[candidates[k]], voxel);
  // Each key's slot fetched a few candidates ahead, so that the lookups overlap their misses.
  constexpr std::size_t kAhead = 16;
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (k + kAhead < keys.size()) seen.Prefetch(keys[k + kAhead]);
    bool added = false;
    seen.FindOrAdd(keys[k], 0, added);
    if (added) kept.push_back(candidates[k]);
  }
  return kept;
}

}  // namespace

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kPath:
      return "path";
    case PlanStatus::kDoneNoSites:
      return "done: no sites left";
    case PlanStatus::kDoneBudget:
      return "done: budget";
    case PlanStatus::kNoReachableSite:
      return "no reachable site";
  }
  return "?";
}

namespace {

// A map voxel's label from the ground split, as the cycle copies it beside the positions.
constexpr std::uint8_t kUnlabelled = 0, kObstacle = 1, kGround = 2;

}  // namespace

// The obstacle index's leaves: it answers distances only (clearances), which no leaf size
// changes, and it is rebuilt over the whole map every cycle.
constexpr std::size_t kObstacleLeaf = 96;

// The Husky's half length [m]: the blind disc is always ground this close to the robot.
constexpr float kHalfLength = 0.7f;

// The cycle's obstacle index (frontier clearance, the path graph, the refinement) and the path
// graph over the whole scanned ground. Both depend only on the ground split, so they are built
// beside the guidance field.
struct ScanPlanner::CycleGraph {
  PointIndex obstacles;
  GroundGraph graph;
  SupportGrid support;
  double ms = 0.0;                                            // the build's own time
  std::array<double, PartTimes::kGraphNames.size()> parts{};  // and its parts'
};

ScanPlanner::CycleGraph ScanPlanner::BuildCycleGraph(const std::vector<std::uint8_t>& labels,
                                                     const std::vector<Eigen::Vector3f>& positions,
                                                     const Eigen::Vector3f& robot,
                                                     const PlannerParams& params) {
  const auto start = Clock::now();
  Laps lap;
  std::array<double, PartTimes::kGraphNames.size()> parts{};
  // Points the ground split has not seen yet (never within 1.5 sigma of the robot at a plan) are
  // neither: counted as obstacles they would fence the scanned ground's rim off.
  std::size_t grounds = 0, labelled = 0;
  for (const std::uint8_t label : labels) {
    grounds += label == kGround;
    labelled += label != kUnlabelled;
  }
  std::vector<std::size_t> all_ground(grounds), all_obstacles(labelled - grounds);
  for (std::size_t i = 0, g = 0, o = 0; i < labels.size(); ++i) {
    if (labels[i] == kGround) {
      all_ground[g++] = i;
    } else if (labels[i] != kUnlabelled) {
      all_obstacles[o++] = i;
    }
  }
  std::vector<Eigen::Vector3f> graph_obstacles;
  for (const std::size_t i : Thin(positions, all_obstacles, params.obstacle_voxel))
    graph_obstacles.push_back(positions[i]);
  parts[0] = lap();
  PointIndex obstacles(std::move(graph_obstacles), kObstacleLeaf);
  parts[1] = lap();
  SupportGrid support(positions, all_ground, params.support_radius);
  parts[2] = lap();
  // The ground under and around the robot is out of the LiDAR's view (closer than the lowest
  // beam reaches) but the robot stands on it: fill that disc with nodes at the robot's height,
  // where seen ground 1 m farther out in the same direction vouches for it (no ground past a
  // drop's rim is assumed), or within the robot's own half length. They still have to keep the
  // clearance from obstacle points.
  std::vector<Eigen::Vector3f> blind;
  const float step = support.cell();
  for (float dx = -params.blind_radius; dx <= params.blind_radius; dx += step) {
    for (float dy = -params.blind_radius; dy <= params.blind_radius; dy += step) {
      const float d = std::hypot(dx, dy);
      if (d > params.blind_radius) continue;
      const Eigen::Vector3f b = robot + Eigen::Vector3f(dx, dy, 0.0f);
      const Eigen::Vector3f out =
          d > 0 ? Eigen::Vector3f(dx / d, dy / d, 0.0f) : Eigen::Vector3f::Zero();
      if (d <= kHalfLength || support.Seen(b + out) || support.Seen(b + 1.5f * out)) {
        blind.push_back(b);
      }
    }
  }
  for (const Eigen::Vector3f& b : blind) support.Mark(b);
  std::vector<Eigen::Vector3f> graph_nodes;
  // Paths stay inside the region (the robot's centre never leaves it) and on ground scanned all
  // around (the blind disc's nodes where the robot stands, inside or not).
  for (const std::size_t i : Thin(positions, all_ground, params.graph_voxel)) {
    if (RegionContains(params.region, positions[i]) && support.Around(positions[i])) {
      graph_nodes.push_back(positions[i]);
    }
  }
  for (const Eigen::Vector3f& b : blind) {
    if (Horizontal(b, robot) <= kHalfLength || support.Around(b)) graph_nodes.push_back(b);
  }
  parts[3] = lap();
  GroundGraph graph(std::move(graph_nodes), obstacles, params.geodesic);
  parts[4] = lap();
  return {std::move(obstacles), std::move(graph), std::move(support), Ms(start), parts};
}

ScanPlanner::ScanPlanner(const PlannerParams& params)
    : params_((params.Validate(), params)),
      map_(params.map),
      split_cells_(params.split_voxel),
      frontier_(params.frontier.cell),
      pool_(std::make_unique<core::ThreadPool>(std::max(1, params.threads))),
      walk_draws_(params.walk.seed),
      octree_(params.rule == TargetRule::kFrontier
                  ? std::make_unique<OctreeFrontier>(params.explore)
                  : nullptr) {}

void ScanPlanner::Integrate(const std::vector<Eigen::Vector3f>& points_W,
                            const Eigen::Vector3f& sensor, double t) {
  if (!sensor.allFinite() || !std::isfinite(t)) {
    throw PlannerInputError("planner: the sensor position and time must be finite");
  }
  map_.Integrate(points_W, sensor, t);
  if (octree_ && revolutions_ % params_.explore.every == 0) {
    octree_ms_ += octree_->Insert(points_W, sensor);
  }
  ++revolutions_;
  field_set_.resize(map_.size(), false);
  viewpoints_.emplace_back(t, sensor);
}

std::vector<float> ScanPlanner::Confidence() const {
  std::vector<float> c(map_.size(), 1.0f);
  for (std::size_t i = 0; i < map_.size(); ++i) {
    if (i < field_set_.size() && field_set_[i]) c[i] = 1.0f - map_.points()[i].tau;
  }
  return c;
}

// What one planning cycle works on, passed from stage to stage.
struct ScanPlanner::Cycle {
  Cycle(const std::vector<Eigen::Vector3f>& p, const std::vector<std::uint8_t>& l)
      : positions(p), labels(l) {}
  Eigen::Vector3f robot = Eigen::Vector3f::Zero();
  double t = 0.0;
  double budget = 0.0;                            // remaining, as metres of path
  const std::vector<Eigen::Vector3f>& positions;  // every map voxel's position, in map order
  const std::vector<std::uint8_t>& labels;        // and its label (kUnlabelled, kObstacle, kGround)
  std::vector<std::size_t> area;          // the planning area's thinned ground (map indices)
  std::vector<std::size_t> obstacle_ids;  // thinned obstacles near it (map indices)
  std::vector<Eigen::Vector3f> ground_pts, obstacle_pts;  // their positions
  std::future<CycleGraph> graph_build;                    // the path graph, built beside the field
  GuidanceField field;
  // The path graph's view of the active sites.
  std::vector<float> from_robot;  // geodesic distance from the robot per graph node
  std::vector<long> site_node;    // per active site, its graph node (-1: none)
  std::vector<int> reachable_oa, reachable_be;
};

namespace {

constexpr std::size_t kBlock = 1 << 16;    // map voxels per block of a pass over the map
constexpr std::size_t kQueryBlock = 4096;  // points per block of nearest-point queries

// A planned path of result.length is driven (`driven` says where to), unless it costs more than
// the budget left: then the run ends.
void Judge(PlanResult& result, double budget, const char* what, std::string driven) {
  if (result.length > budget) {
    result.status = PlanStatus::kDoneBudget;
    result.reason = std::string("the next ") + what + " (" + std::to_string(result.length) +
                    " m) is longer than the remaining budget (" + std::to_string(budget) + " m)";
  } else {
    result.status = PlanStatus::kPath;
    result.reason = std::move(driven);
  }
}

// Map items with where they are and the envelope's split of each (true: ground).
struct SplitItems {
  std::vector<std::size_t> ids;
  std::vector<Eigen::Vector3f> points;
  std::vector<bool> ground;
};

// The split cells whose representative lies within `radius` of the robot (ascending), their
// representatives' positions and the envelope's split (SegmentGround) of each, on them.
SplitItems SplitCellsNear(const SplitCells& cells, const std::vector<Eigen::Vector3f>& positions,
                          const Eigen::Vector3f& robot, float radius, const GroundParams& params,
                          core::ThreadPool* pool) {
  SplitItems near;
  const HorizontalWithin within(radius);
  near.ids = core::ParallelFilter(pool, cells.cells(), kBlock, [&](std::size_t k) {
    return within(positions[cells.Representative(k)], robot);
  });
  near.points.reserve(near.ids.size());
  for (const std::size_t k : near.ids) near.points.push_back(positions[cells.Representative(k)]);
  near.ground = SegmentGround(near.points, params, pool);
  return near;
}

// Every voxel of the near cells, in map order, with its cell's split: the cells themselves when
// each voxel is a cell of its own.
SplitItems VoxelsOfCells(const SplitCells& cells, SplitItems near,
                         const std::vector<Eigen::Vector3f>& positions) {
  if (cells.EachVoxelItsOwnCell()) return near;
  std::vector<std::uint8_t> ground_cell(cells.cells(), 0);
  for (std::size_t k = 0; k < near.ids.size(); ++k) ground_cell[near.ids[k]] = near.ground[k];
  SplitItems voxels;
  voxels.ids = cells.VoxelsOf(near.ids);
  voxels.points.reserve(voxels.ids.size());
  voxels.ground.reserve(voxels.ids.size());
  for (const std::size_t i : voxels.ids) {
    voxels.points.push_back(positions[i]);
    voxels.ground.push_back(ground_cell[cells.CellOf(i)] != 0);
  }
  return voxels;
}

// Runs a stage and adds its wall time to `ms`.
template <class Stage>
void Timed(double& ms, const Stage& stage) {
  const auto start = Clock::now();
  stage();
  ms += Ms(start);
}

}  // namespace

PlanResult ScanPlanner::Plan(const Eigen::Vector3f& robot, double t, double remaining_budget) {
  if (!robot.allFinite() || !std::isfinite(t) || std::isnan(remaining_budget)) {
    throw PlannerInputError("planner: robot position, time and budget must be numbers");
  }
  const auto start = Clock::now();
  PlanResult result;
  Cycle cycle(positions_, labels_);
  cycle.robot = robot;
  cycle.t = t;
  cycle.budget = remaining_budget;
  Timed(result.ms.ground, [&] { SplitGround(cycle, result); });
  // The rules that read no guidance field skip its stages.
  result.ms.octree = std::exchange(octree_ms_, 0.0);
  if (params_.rule == TargetRule::kCoverageRoute) {
    Timed(result.ms.tour, [&] { FollowRoute(cycle, result); });
    result.ms.total = Ms(start);
    return result;
  }
  if (params_.rule == TargetRule::kRandomWalk || params_.rule == TargetRule::kNextBestView ||
      params_.rule == TargetRule::kFrontier) {
    const CycleGraph built = cycle.graph_build.get();
    result.ms.geodesic = built.ms;
    result.parts.graph = built.parts;
    Timed(result.ms.tour, [&] {
      if (params_.rule == TargetRule::kRandomWalk) {
        ChooseWalkGoal(cycle, built.graph, result);
      } else if (params_.rule == TargetRule::kNextBestView) {
        ChooseView(cycle, built.graph, result);
      } else {
        ChooseFrontier(cycle, built.graph, result);
      }
    });
    result.site_distance = SiteDistances(cycle);
    if (result.target >= 0) PlanPath(cycle, built, result);
    result.ms.total = Ms(start);
    return result;
  }
  Timed(result.ms.distance, [&] { DistanceField(cycle); });
  Timed(result.ms.medial, [&] { MedialField(cycle); });
  Timed(result.ms.observability, [&] { ObservabilityField(cycle); });
  Timed(result.ms.sites, [&] { UpdateSites(cycle); });
  const CycleGraph built = cycle.graph_build.get();
  result.parts.graph = built.parts;
  Timed(result.ms.sites, [&] {
    active_ = KeepRewarding(active_, built.obstacles);
    result.sites = active_;
    result.frontier_cells = frontier_cells_;
    result.frontier = frontier_ground_;
  });
  if (active_.empty()) {
    result.status = PlanStatus::kDoneNoSites;
    result.reason = "no visit sites left in the active set";
  } else {
    result.ms.geodesic = built.ms;
    Timed(result.ms.geodesic, [&] { Reachability(cycle, built.graph); });
    Timed(result.ms.tour, [&] { ChooseTarget(cycle, built.graph, result); });
    result.site_distance = SiteDistances(cycle);
    if (result.target >= 0) PlanPath(cycle, built, result);
    // Sites that stay out of reach plan after plan (beyond ground the robot cannot drive, a
    // drop's rim) are given up, so that the run ends instead of backing off for ever.
    unreachable_plans_ = result.status == PlanStatus::kNoReachableSite ? unreachable_plans_ + 1 : 0;
    if (unreachable_plans_ >= params_.give_up_after) {
      for (const Site& s : std::vector<Site>(active_)) Blacklist(s.p);
      unreachable_plans_ = 0;
      result.reason += "; given up after " + std::to_string(params_.give_up_after) + " plans";
    }
  }
  result.ms.total = Ms(start);
  return result;
}

// Ground split around the robot: the planning area and a margin of sigma / 2 whose obstacles
// shape phi_m at the area's rim (an obstacle farther out could only lower phi_m of rim points
// whose nearest obstacle is more than sigma / 2 away). The envelope splits the split cells whose
// representative is near (found in blocks on the planner's threads), each voxel of theirs taking
// its cell's split, and the steps and drops are found among those voxels. The path graph is
// built from the labels on a thread of its own meanwhile (inline for one thread).
void ScanPlanner::SplitGround(Cycle& c, PlanResult& result) {
  const float sigma = params_.guidance.sigma;
  Laps lap;
  std::array<double, PartTimes::kGroundNames.size()>& parts = result.parts.ground;
  std::vector<MapPoint>& mp = map_.points();
  positions_.resize(mp.size());
  labels_.resize(mp.size(), kUnlabelled);
  const float range = params_.frontier.range;  // 0: the frontier takes every return
  if (range > 0.0f) in_frontier_range_.resize(mp.size(), 0);
  for (const std::uint32_t i : map_.TakeMoved()) {
    positions_[i] = mp[i].p;
    if (range > 0.0f) in_frontier_range_[i] = mp[i].nearest <= range;  // a nearer return moves it
  }
  split_cells_.Add(positions_);
  SplitItems cells =
      SplitCellsNear(split_cells_, positions_, c.robot, 1.5f * sigma, params_.ground, pool_.get());
  result.split_points = cells.ids.size();
  SplitItems voxels = VoxelsOfCells(split_cells_, std::move(cells), c.positions);
  const std::vector<std::size_t>& near = voxels.ids;
  const std::vector<Eigen::Vector3f>& pts = voxels.points;
  std::vector<bool>& ground = voxels.ground;
  parts[0] = lap();
  // Ground on a step higher than the robot climbs, or on a drop's rim, is an obstacle: voxel by
  // voxel, as a step's edge is narrower than a split cell.
  const std::vector<bool> steps =
      FindSteps(pts, ground, params_.ground.step_radius, params_.geodesic.max_step, pool_.get());
  parts[1] = lap();
  const std::vector<bool> drops =
      FindDrops(pts, ground, params_.ground.cell, params_.ground.drop_reach,
                params_.geodesic.max_step, params_.geodesic.max_slope_deg);
  parts[2] = lap();
  std::vector<std::size_t> area_ground_all, near_obstacle_all;
  const HorizontalWithin in_area(sigma);
  for (std::size_t k = 0; k < near.size(); ++k) {
    ground[k] = ground[k] && !steps[k] && !drops[k];
    const std::size_t i = near[k];
    const std::uint8_t label = ground[k] ? kGround : kObstacle;
    if (labels_[i] != label) {  // the map's copy is written only where it changes
      mp[i].ground = ground[k];
      mp[i].labelled = true;
      labels_[i] = label;
    }
    if (!ground[k]) {
      near_obstacle_all.push_back(i);
    } else if (in_area(pts[k], c.robot)) {
      area_ground_all.push_back(i);
    }
  }
  // It reads the labels and positions, which nothing after this changes.
  // A known route asks for the path graph only to get back to it: built then, if at all.
  const bool beside = params_.threads > 1 && params_.rule != TargetRule::kCoverageRoute;
  c.graph_build = std::async(beside ? std::launch::async : std::launch::deferred, [this, &c] {
    return BuildCycleGraph(c.labels, c.positions, c.robot, params_);
  });
  parts[3] = lap();
  MarkFrontier(near, pts, ground);
  parts[4] = lap();
  c.area = Thin(c.positions, area_ground_all, params_.planning_voxel);
  c.obstacle_ids = Thin(c.positions, near_obstacle_all, params_.obstacle_voxel);
  for (const std::size_t i : c.area) c.ground_pts.push_back(c.positions[i]);
  for (const std::size_t i : c.obstacle_ids) c.obstacle_pts.push_back(c.positions[i]);
  parts[5] = lap();
  result.area_ground = c.ground_pts.size();
  result.area_obstacles = c.obstacle_pts.size();
  result.split_voxels = near.size();
}

// The split voxels mark the frontier grid, those seen only from beyond the frontier's range left
// out: ground glimpsed from afar is what the coverage metric does not count either.
void ScanPlanner::MarkFrontier(const std::vector<std::size_t>& near,
                               const std::vector<Eigen::Vector3f>& pts,
                               const std::vector<bool>& ground) {
  const auto in_range = [&](std::size_t i) { return in_frontier_range_[i] != 0; };
  if (!(params_.frontier.range > 0.0f) || std::all_of(near.begin(), near.end(), in_range)) {
    return frontier_.Mark(pts, ground, params_.frontier.overhead);
  }
  std::vector<Eigen::Vector3f> seen;
  std::vector<bool> seen_ground;
  for (std::size_t k = 0; k < near.size(); ++k) {
    if (!in_range(near[k])) continue;
    seen.push_back(pts[k]);
    seen_ground.push_back(ground[k]);
  }
  frontier_.Mark(seen, seen_ground, params_.frontier.overhead);
}

// Eq. (2): distance-based explorability.
void ScanPlanner::DistanceField(Cycle& c) const {
  c.field.phi_d = DistanceTerm(c.ground_pts, c.robot, params_.guidance.sigma);
}

// Eq. (3) and (4): medial-based explorability and phi, kept at its minimum over time.
void ScanPlanner::MedialField(Cycle& c) {
  GuidanceField& field = c.field;
  field.phi_m = MedialTerm(c.ground_pts, c.obstacle_pts, params_.guidance.sigma);
  field.phi.resize(c.ground_pts.size());
  std::vector<MapPoint>& mp = map_.points();
  for (std::size_t k = 0; k < c.area.size(); ++k) {
    const float now = Explorability(field.phi_d[k], field.phi_m[k], params_.guidance);
    MapPoint& m = mp[c.area[k]];
    m.phi = std::min(m.phi, now);
    field.phi[k] = m.phi;
  }
}

// Observability from the latest viewpoint against k past ones spaced history_spacing apart, then
// Eq. (6)'s tau.
void ScanPlanner::ObservabilityField(Cycle& c) {
  const float sigma = params_.guidance.sigma;
  const Eigen::Vector3f viewpoint = viewpoints_.empty() ? c.robot : viewpoints_.back().second;
  std::vector<Eigen::Vector3f> past;
  for (int k = 1; k <= params_.history_k && !viewpoints_.empty(); ++k) {
    const double when = c.t - k * params_.history_spacing;
    for (auto it = viewpoints_.rbegin(); it != viewpoints_.rend(); ++it) {
      if (it->first <= when) {
        past.push_back(it->second);
        break;
      }
    }
  }
  // Occluders: obstacle points within 1 m of the planning area (those farther out cannot stand
  // between a viewpoint in the area and a ground point in it, and only make the hull bigger).
  std::vector<Eigen::Vector3f> occluders;
  for (const Eigen::Vector3f& o : c.obstacle_pts) {
    if (Horizontal(o, c.robot) <= sigma + 1.0f) occluders.push_back(o);
  }
  ComputeObservability(c.ground_pts, occluders, viewpoint, past, params_.guidance, c.field,
                       pool_.get());
  ComputeTau(c.ground_pts, params_.guidance, c.field);
  std::vector<MapPoint>& mp = map_.points();
  for (std::size_t k = 0; k < c.area.size(); ++k) {
    MapPoint& m = mp[c.area[k]];
    m.rho = c.field.rho[k];
    m.rho_smooth = c.field.rho_smooth[k];
    m.tau = c.field.tau[k];
    field_set_[c.area[k]] = true;
  }
}

// Algorithm 1, lines 3-6 (Sec. IV-C): the active sites within the planning area are re-evaluated
// on the fresh field and removed once their tau falls below min_tau; sites outside it are kept;
// a fresh site (Eq. 7) is inserted where no active site lies within nms_radius; a site reached
// retires. Sites are not replaced by the fresh field's maxima, which shift as the robot moves: a
// target that moved off with them left the robot turning back and forth between the two ends of
// a loop (docs/planner.md#sites). With the frontier reward on, fresh sites are proposed whatever
// their tau: in passages narrower than about 2 sigma phi_m stays low, and once rho~ fades (the
// ground was seen from the past viewpoints) tau drops below min_tau before the robot gets there,
// so the passage beyond would never be entered (courtyard: the 5 m band behind the north wing).
void ScanPlanner::UpdateSites(Cycle& c) {
  SiteParams extract = params_.sites;
  if (params_.frontier.min_cells > 0) extract.min_tau = 0.0f;
  core::VoxelIndex area_cells;  // planning voxel -> the index in c.area of its point
  for (std::size_t k = 0; k < c.area.size(); ++k) {
    bool added = false;
    area_cells.FindOrAdd(VoxelKey(c.positions[c.area[k]], params_.planning_voxel),
                         static_cast<std::uint32_t>(k), added);
  }
  std::vector<Site> active;
  for (Site& s : active_) {
    const bool in_area = Horizontal(s.p, c.robot) <= params_.guidance.sigma;
    if (in_area && !Reevaluate(c, area_cells, s)) continue;
    active.push_back(s);
  }
  const std::size_t kept = active.size();
  for (Site& s : ExtractSites(c.ground_pts, c.field, extract)) {
    const bool near_active =
        std::any_of(active.begin(), active.begin() + static_cast<long>(kept),
                    [&](const Site& a) { return (a.p - s.p).norm() < extract.nms_radius; });
    if (near_active || Horizontal(s.p, c.robot) < params_.reach_radius ||
        NearVisited(s.p, params_.reach_radius) || Blacklisted(s.p) || !InRegion(s.p)) {
      continue;
    }
    s.point = c.area[s.point];  // from planning-area index to map index
    active.push_back(s);
  }
  for (auto it = active.begin(); it != active.end();) {
    if (Horizontal(it->p, c.robot) < params_.reach_radius) {
      visited_.push_back(it->p);
      it = active.erase(it);
    } else {
      ++it;
    }
  }
  active_ = std::move(active);
}

// A field site's values from the fresh field at the planning area's point in the site's voxel
// (the point it was extracted on, unless the thinning keeps another one of that voxel now); false
// when its tau fell below min_tau. A frontier site (no field of its own) and one whose voxel the
// area has no ground in stay as they are.
bool ScanPlanner::Reevaluate(const Cycle& c, const core::VoxelIndex& area_cells, Site& s) const {
  if (s.kind != SiteKind::kOpenArea && s.kind != SiteKind::kBranchEntry) return true;
  const std::uint32_t* k = area_cells.Find(VoxelKey(s.p, params_.planning_voxel));
  if (k == nullptr) return true;
  s.point = c.area[*k];
  s.tau = c.field.tau[*k];
  s.phi_m = c.field.phi_m[*k];
  s.rho_smooth = c.field.rho_smooth[*k];
  s.kind = ClassifySite(s, params_.sites);
  return s.tau >= params_.sites.min_tau;
}

// Geodesic distances from the robot over the graph built beside the field; which sites it
// reaches.
void ScanPlanner::Reachability(Cycle& c, const GroundGraph& graph) const {
  c.from_robot = graph.DistancesFrom(graph.Attach(c.robot));
  c.site_node.resize(active_.size());
  for (std::size_t s = 0; s < active_.size(); ++s) {
    c.site_node[s] = graph.Attach(active_[s].p);
    if (c.site_node[s] < 0 ||
        !std::isfinite(c.from_robot[static_cast<std::size_t>(c.site_node[s])])) {
      continue;
    }
    (active_[s].kind == SiteKind::kOpenArea ? c.reachable_oa : c.reachable_be)
        .push_back(static_cast<int>(s));
  }
}

// OA sites greedily (nearest by geodesic), else the online TSP over BE sites. The paper writes
// the leg cost as d / (1 - tau) (Eq. 8) while its code uses the confidence 1 - tau as the
// "value", so the effective cost is d / tau: legs to high-tau sites are cheap. We use
// d / max(tau_floor, tau) with tau_floor = 0.5. A target the remaining budget cannot reach
// gives way to the nearest site: the run ends only when no site is within the budget (the
// tour's first leg may be long while a site is close).
void ScanPlanner::ChooseTarget(const Cycle& c, const GroundGraph& graph, PlanResult& result) const {
  const auto geodesic_to = [&](int s) {
    return static_cast<double>(c.from_robot[static_cast<std::size_t>(c.site_node[s])]);
  };
  if (params_.rule == TargetRule::kGreedy) {
    result.target = GreedySite(c);
  } else if (!c.reachable_oa.empty()) {
    result.target =
        *std::min_element(c.reachable_oa.begin(), c.reachable_oa.end(),
                          [&](int a, int b) { return geodesic_to(a) < geodesic_to(b); });
  } else if (!c.reachable_be.empty()) {
    result.tour = OnlineTour(c, graph, result.time_capped);
    result.target = result.tour.front();
  }
  if (result.target < 0) {
    result.status = PlanStatus::kNoReachableSite;
    result.reason =
        std::to_string(active_.size()) + " sites, none reachable over the scanned ground";
    return;
  }
  if (geodesic_to(result.target) > c.budget) {
    int nearest = result.target;
    for (const std::vector<int>* ids : {&c.reachable_oa, &c.reachable_be}) {
      for (const int s : *ids) {
        if (geodesic_to(s) < geodesic_to(nearest)) nearest = s;
      }
    }
    if (nearest != result.target && geodesic_to(nearest) <= c.budget) {
      result.target = nearest;
      result.tour.clear();
    }
  }
}

std::vector<float> ScanPlanner::SiteDistances(const Cycle& c) {
  std::vector<float> d(c.site_node.size(), std::numeric_limits<float>::infinity());
  for (std::size_t s = 0; s < d.size(); ++s) {
    if (c.site_node[s] >= 0) d[s] = c.from_robot[static_cast<std::size_t>(c.site_node[s])];
  }
  return d;
}

// The greedy alternative of the paper's Fig. comparison: of all reachable sites, OA and BE alike,
// the one of least d / max(tau_floor, tau) (the TSP's leg cost: the most tau per metre); the
// lower index on a tie. -1 when none is reachable.
int ScanPlanner::GreedySite(const Cycle& c) const {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const std::vector<int>* ids : {&c.reachable_oa, &c.reachable_be}) {
    for (const int s : *ids) {
      const double d = c.from_robot[static_cast<std::size_t>(c.site_node[s])];
      const double cost = d / std::max(params_.tau_floor, active_[static_cast<std::size_t>(s)].tau);
      if (cost < best_cost || (cost == best_cost && s < best)) {
        best = s;
        best_cost = cost;
      }
    }
  }
  return best;
}

// The random walk: the goal is kept until reached (within the reach radius, or marked visited),
// given up (blacklisted) or cut off; then a new one is drawn, uniformly among the graph's nodes
// the robot reaches at a geodesic distance in [min_distance, radius] (anywhere it reaches when
// none is), off blacklisted ground. The draw is the seed's: mt19937_64, whose sequence the
// standard fixes, reduced by a modulo (std::uniform_int_distribution differs between standard
// libraries). The goal stands as the one active site, of kind RW.
void ScanPlanner::ChooseWalkGoal(Cycle& c, const GroundGraph& graph, PlanResult& result) {
  c.from_robot = graph.DistancesFrom(graph.Attach(c.robot));
  const auto reachable = [&](const Eigen::Vector3f& q) {
    const long node = graph.Attach(q);
    return node >= 0 && std::isfinite(c.from_robot[static_cast<std::size_t>(node)]);
  };
  if (walk_goal_ && (Horizontal(*walk_goal_, c.robot) < params_.reach_radius ||
                     NearVisited(*walk_goal_, params_.reach_radius) || Blacklisted(*walk_goal_) ||
                     !reachable(*walk_goal_))) {
    walk_goal_.reset();
  }
  if (!walk_goal_) {
    std::vector<std::size_t> near, anywhere;
    const std::vector<Eigen::Vector3f>& nodes = graph.ground().points();
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const float d = c.from_robot[n];
      if (!std::isfinite(d) || d < params_.reach_radius || Blacklisted(nodes[n])) continue;
      anywhere.push_back(n);
      if (d >= params_.walk.min_distance && d <= params_.walk.radius) near.push_back(n);
    }
    const std::vector<std::size_t>& pool = near.empty() ? anywhere : near;
    if (!pool.empty()) walk_goal_ = nodes[pool[walk_draws_() % pool.size()]];
  }
  active_.clear();
  if (!walk_goal_) {
    result.status = PlanStatus::kNoReachableSite;
    result.reason = "random walk: no ground the robot reaches";
    return;
  }
  c.site_node = {graph.Attach(*walk_goal_)};
  Site goal;
  goal.p = *walk_goal_;
  goal.tau = 1.0f;
  goal.kind = SiteKind::kWalk;
  active_.push_back(goal);
  result.sites = active_;
  result.target = 0;
}

// Greedy next-best-view: every k-th of the path graph's nodes the robot reaches within
// nbv.radius (off visited and blacklisted ground, inside the region) is a candidate; each is
// scored by the unknown cells a sweep from it would reveal on the map (ViewGrid) times
// exp(-lambda x geodesic); the best is the target. When no candidate there reveals nbv.min_gain
// cells, the candidates are drawn from all the ground it reaches (the receding horizon widened
// to the whole map, so that ground left behind is still gone back to); the run ends when none
// does. Candidates stand as sites of kind NV, their value the gain over the best's.
void ScanPlanner::ChooseView(Cycle& c, const GroundGraph& graph, PlanResult& result) {
  const NextBestViewParams& nbv = params_.nbv;
  c.from_robot = graph.DistancesFrom(graph.Attach(c.robot));
  const std::vector<Eigen::Vector3f>& nodes = graph.ground().points();
  const auto eligible_within = [&](float radius) {
    std::vector<std::size_t> eligible;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const float d = c.from_robot[n];
      if (!std::isfinite(d) || d > radius || !InRegion(nodes[n]) || Blacklisted(nodes[n]) ||
          NearVisited(nodes[n], 0.5f * params_.sites.nms_radius)) {
        continue;
      }
      eligible.push_back(n);
    }
    return eligible;
  };
  int best = -1, best_gain = 0;
  for (const float radius : {nbv.radius, std::numeric_limits<float>::infinity()}) {
    const std::vector<std::size_t> eligible = eligible_within(radius);
    best_gain = ScoreViews(c, nodes, eligible, best);
    if (best_gain >= nbv.min_gain) break;
  }
  result.sites = active_;
  if (active_.empty()) {
    result.status = PlanStatus::kNoReachableSite;
    result.reason = "next-best-view: no candidate view the robot reaches";
  } else if (best_gain < nbv.min_gain) {
    result.status = PlanStatus::kDoneNoSites;
    result.reason = "next-best-view: the best of " + std::to_string(active_.size()) +
                    " views reveals " + std::to_string(best_gain) + " unknown cells, below " +
                    std::to_string(nbv.min_gain);
  } else {
    result.target = best;
  }
}

// Frontier exploration as explore_lite chooses (potential x distance - gain x size) on the
// octree's projected map: its frontier cells inside the region, clustered; clusters smaller than
// explore.min_size, near a given-up goal or within the dismiss radius of a reached one are
// skipped. Each cluster's goal is the reachable graph node nearest its centroid; the cluster of
// least potential_scale x geodesic - gain_scale x size is the target. None left: the run ends.
void ScanPlanner::ChooseFrontier(Cycle& c, const GroundGraph& graph, PlanResult& result) {
  const FrontierExplorerParams& ex = params_.explore;
  c.from_robot = graph.DistancesFrom(graph.Attach(c.robot));
  const std::vector<Eigen::Vector3f>& nodes = graph.ground().points();
  std::vector<std::size_t> reachable;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (std::isfinite(c.from_robot[n])) reachable.push_back(n);
  }
  octree_->Project();
  active_.clear();
  c.site_node.clear();
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  float largest = 0.0f;
  std::vector<Eigen::Vector3f> frontier = octree_->FrontierCells();
  result.frontier_cells = frontier.size();
  std::erase_if(frontier, [&](const Eigen::Vector3f& p) { return !InRegion(p); });
  for (const FrontierCluster& cluster : octree_->Clusters(frontier)) {
    if (cluster.size_m < ex.min_size || reachable.empty() ||
        NearVisited(cluster.centroid, params_.frontier.dismiss_radius) ||
        std::any_of(blacklist_.begin(), blacklist_.end(), [&](const Eigen::Vector3f& b) {
          return Horizontal(b, cluster.centroid) < ex.blacklist_radius;
        })) {
      continue;
    }
    const std::size_t goal =
        *std::min_element(reachable.begin(), reachable.end(), [&](std::size_t a, std::size_t b) {
          return Horizontal(nodes[a], cluster.centroid) < Horizontal(nodes[b], cluster.centroid);
        });
    if (Blacklisted(nodes[goal]) || NearVisited(nodes[goal], params_.reach_radius)) continue;
    const double cost = ex.potential_scale * c.from_robot[goal] -
                        static_cast<double>(ex.gain_scale) * cluster.size_m;
    Site s;
    s.p = nodes[goal];
    s.kind = SiteKind::kExplore;
    s.tau = cluster.size_m;  // normalised below
    s.frontier = static_cast<int>(cluster.cells);
    active_.push_back(s);
    c.site_node.push_back(static_cast<long>(goal));
    largest = std::max(largest, cluster.size_m);
    if (cost < best_cost) {
      best_cost = cost;
      best = static_cast<int>(active_.size()) - 1;
    }
  }
  for (Site& s : active_) s.tau /= largest;
  result.sites = active_;
  if (best < 0) {
    result.status = PlanStatus::kDoneNoSites;
    result.reason = "frontier: no frontier cluster left to explore";
    return;
  }
  result.target = best;
}

// A known route's legs in order: the target is the current leg's end, the path the route from the
// robot's place on it (not the geodesic: the route is the method's path). The next legs' ends
// stand as sites of kind FS. A leg longer than the budget left ends the run, as a path does.
void ScanPlanner::FollowRoute(Cycle& c, PlanResult& result) {
  if (!route_) throw PlannerInputError("planner: the coverage route was not set before planning");
  const std::optional<RouteLegs::Leg> leg = route_->Current(c.robot, params_.reach_radius);
  active_.clear();
  if (!leg) {
    result.status = PlanStatus::kDoneNoSites;
    result.reason = "fermat-spiral: the route is driven to its end (" +
                    std::to_string(route_->legs()) + " legs)";
    return;
  }
  constexpr std::size_t kShown = 5;  // leg ends drawn ahead
  for (const Eigen::Vector3f& end : route_->Upcoming(kShown)) {
    Site s;
    s.p = end;
    s.tau = 1.0f;
    s.kind = SiteKind::kRoute;
    active_.push_back(s);
  }
  result.sites = active_;
  result.target = 0;
  result.path = leg->path;
  result.length = leg->length;
  // Off the route (backed off, or round a stretch it could not drive): back onto it by the
  // geodesic over the scanned ground, as the other rules' paths go.
  constexpr float kRejoin = 2.0f;  // [m] farther from the route than this
  if (Horizontal(result.path[0], result.path[1]) > kRejoin) {
    Timed(result.ms.geodesic, [&] {
      const CycleGraph built = c.graph_build.get();
      const GeodesicPath back = built.graph.Find(c.robot, result.path[1]);
      if (back.status != PathStatus::kFound) return;
      std::vector<Eigen::Vector3f> path = Shorten(built, back.points);
      path.insert(path.end(), leg->path.begin() + 2, leg->path.end());
      result.path = std::move(path);
      result.length = PolylineLength(result.path);
    });
  }
  result.shortest = result.path;
  Judge(result, c.budget, "leg",
        "leg " + std::to_string(route_->driven() + 1) + " of " + std::to_string(route_->legs()));
}

void ScanPlanner::AdvanceRoute(const Eigen::Vector3f& target) {
  if (!route_) return;
  const std::vector<Eigen::Vector3f> end = route_->Upcoming(1);
  if (!end.empty() && Horizontal(end.front(), target) < params_.reach_radius) route_->Advance();
}

void ScanPlanner::MarkVisited(const Eigen::Vector3f& p) {
  visited_.push_back(p);
  AdvanceRoute(p);
}

void ScanPlanner::SetRoute(std::vector<Eigen::Vector3f> route) {
  route_ = std::make_unique<RouteLegs>(std::move(route), params_.fermat.leg);
}

// Every k-th of `eligible` (at most nbv.candidates) as the active sites, scored on a ViewGrid over
// them and the sweep's reach; sets `best` to the site of the best score, returns the most
// unknown cells any of them reveals.
int ScanPlanner::ScoreViews(Cycle& c, const std::vector<Eigen::Vector3f>& nodes,
                            const std::vector<std::size_t>& eligible, int& best) {
  const NextBestViewParams& nbv = params_.nbv;
  active_.clear();
  c.site_node.clear();
  best = -1;
  if (eligible.empty()) return 0;
  const std::size_t stride =
      (eligible.size() + static_cast<std::size_t>(nbv.candidates) - 1) / nbv.candidates;
  Eigen::Vector2f lo = nodes[eligible.front()].head<2>(), hi = lo;
  for (std::size_t k = 0; k < eligible.size(); k += stride) {
    lo = lo.cwiseMin(nodes[eligible[k]].head<2>());
    hi = hi.cwiseMax(nodes[eligible[k]].head<2>());
  }
  const ViewGrid grid(map_.points(), 0.5f * (lo + hi), 0.5f * (hi - lo).maxCoeff() + nbv.range,
                      nbv.cell, [&](const Eigen::Vector2f& p) {
                        return InRegion({p.x(), p.y(), 0.0f});
                      });
  std::vector<int> gains;
  int best_gain = 0;
  double best_score = -1.0;
  for (std::size_t k = 0; k < eligible.size(); k += stride) {
    const std::size_t n = eligible[k];
    const int gain = grid.SweepGain(nodes[n].head<2>(), nbv.range, nbv.rays);
    const double score = gain * std::exp(-static_cast<double>(nbv.lambda) * c.from_robot[n]);
    Site s;
    s.p = nodes[n];
    s.kind = SiteKind::kView;
    active_.push_back(s);
    c.site_node.push_back(static_cast<long>(n));
    gains.push_back(gain);
    if (score > best_score) {
      best_score = score;
      best = static_cast<int>(active_.size()) - 1;
    }
    best_gain = std::max(best_gain, gain);
  }
  for (std::size_t s = 0; s < active_.size(); ++s) {
    active_[s].tau = best_gain > 0 ? static_cast<float>(gains[s]) / best_gain : 0.0f;
  }
  return best_gain;
}

// The online TSP over the reachable BE sites from the robot (node 0), legs of Eq. (8)'s cost;
// the visiting order as indices into the active sites.
std::vector<int> ScanPlanner::OnlineTour(const Cycle& c, const GroundGraph& graph,
                                         bool& time_capped) const {
  const auto leg = [&](float d, int to) {
    return static_cast<double>(d) /
           std::max(params_.tau_floor, active_[static_cast<std::size_t>(to)].tau);
  };
  const std::vector<int>& be = c.reachable_be;
  const int n = static_cast<int>(be.size()) + 1;
  TourProblem problem;
  problem.cost = Eigen::MatrixXd::Zero(n, n);
  for (int j = 1; j < n; ++j) {
    problem.cost(0, j) =
        leg(c.from_robot[static_cast<std::size_t>(c.site_node[be[j - 1]])], be[j - 1]);
  }
  // One Dijkstra per site, each filling its own row and stopping once it has every site's length.
  std::vector<long> site_nodes;
  for (const int s : be) site_nodes.push_back(c.site_node[s]);
  core::ParallelFor(pool_.get(), n - 1, [&](int row) {
    const int i = row + 1;
    const std::vector<float> from = graph.DistancesTo(site_nodes[i - 1], site_nodes);
    for (int j = 1; j < n; ++j) {
      if (i != j) problem.cost(i, j) = leg(from[j - 1], be[j - 1]);
    }
  });
  const Tour tour = SolveTour(problem, params_.tour);
  time_capped = tour.time_capped;
  std::vector<int> order;
  for (std::size_t k = 1; k < tour.order.size(); ++k) order.push_back(be[tour.order[k] - 1]);
  return order;
}

// The geodesic to the target, refined (Sec. V), and whether the budget pays for it.
void ScanPlanner::PlanPath(const Cycle& c, const CycleGraph& built, PlanResult& result) {
  GeodesicPath shortest;
  Timed(result.ms.geodesic, [&] {
    shortest = built.graph.Find(c.robot, active_[static_cast<std::size_t>(result.target)].p);
  });
  if (shortest.status != PathStatus::kFound) {
    result.status = PlanStatus::kNoReachableSite;
    result.reason = std::string("path to the target: ") + PathStatusName(shortest.status);
    return;
  }
  Timed(result.ms.geodesic, [&] { result.shortest = Shorten(built, shortest.points); });
  result.path = result.shortest;
  result.length = PolylineLength(result.shortest);
  if (params_.refine_path && shortest.points.size() >= 2) Refine(c, built, result);
  Judge(result, c.budget, "path",
        std::string("to ") + SiteKindName(active_[static_cast<std::size_t>(result.target)].kind) +
            " site " + std::to_string(result.target));
}

// Corners cut where the straight line stays drivable: the geodesic's own shortening, kept by
// the "without refinement" ablation; with smooth_paths off, the graph's polyline as found.
std::vector<Eigen::Vector3f> ScanPlanner::Shorten(
    const CycleGraph& built, const std::vector<Eigen::Vector3f>& geodesic) const {
  if (!params_.smooth_paths) return geodesic;
  return Shortcut(geodesic, params_.refine.sample_step,
                  [&](const Eigen::Vector3f& q) { return Drivable(built, q); });
}

// Whether the robot's centre may pass `q`, as it may a graph node: over ground scanned all
// around, within reach of the graph's ground and keeping the clearance from obstacles.
bool ScanPlanner::Drivable(const CycleGraph& built, const Eigen::Vector3f& q) const {
  float to_obstacle = std::numeric_limits<float>::infinity(), to_ground = to_obstacle;
  if (built.obstacles.size() > 0) built.obstacles.Nearest(q, &to_obstacle);
  if (built.graph.ground().size() > 0) built.graph.ground().Nearest(q, &to_ground);
  return to_obstacle >= params_.geodesic.clearance && to_ground <= params_.refine.ground_reach &&
         built.support.Around(q);
}

// Scan quality near the path (Sec. V-A), then the quality-driven refinement (Sec. V-B).
void ScanPlanner::Refine(const Cycle& c, const CycleGraph& built, PlanResult& result) {
  std::vector<Eigen::Vector3f> candidates;
  std::vector<float> dimension;
  Timed(result.ms.fractal, [&] { dimension = QualityNearPath(c, result.shortest, candidates); });
  Timed(result.ms.refinement, [&] {
    // The curve must stand on ground scanned all around as the graph's nodes do.
    const RefinedPath refined = RefinePath(
        result.shortest, candidates, dimension, built.obstacles, built.graph.ground(),
        params_.refine, [&](const Eigen::Vector3f& q) { return built.support.Around(q); });
    // Rounded only, not pulled: the paper's path stays when smooth_paths is off.
    if (!refined.refined && (!refined.smoothed || !params_.smooth_paths)) return;
    result.path = refined.points;
    result.length = refined.length;
    result.refined = refined.refined;
    result.smoothed = refined.smoothed;
  });
}

// The box-counting dimension at the candidates near the path: the planning area's thinned ground
// and obstacle points within the band around it, one per quality voxel, their neighbourhoods
// counted on the map's own voxels. Sets each candidate's map point's dimension.
std::vector<float> ScanPlanner::QualityNearPath(const Cycle& c,
                                                const std::vector<Eigen::Vector3f>& path,
                                                std::vector<Eigen::Vector3f>& candidates) {
  const std::vector<Eigen::Vector3f>& positions = c.positions;
  const float band = params_.refine.search_radius;
  const PointIndex path_index(path);
  std::vector<std::size_t> area_and_obstacles = c.area;
  area_and_obstacles.insert(area_and_obstacles.end(), c.obstacle_ids.begin(), c.obstacle_ids.end());
  std::vector<std::size_t> near_path_ids =
      core::ParallelFilter(pool_.get(), area_and_obstacles.size(), kQueryBlock, [&](std::size_t k) {
        float d = 0.0f;
        path_index.Nearest(positions[area_and_obstacles[k]], &d);
        return d <= band;
      });
  for (std::size_t& k : near_path_ids) k = area_and_obstacles[k];
  const std::vector<std::size_t> query_ids = Thin(positions, near_path_ids, params_.quality_voxel);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const std::size_t i : query_ids) {
    candidates.push_back(positions[i]);
    lo = lo.cwiseMin(positions[i]);
    hi = hi.cwiseMax(positions[i]);
  }
  // A query's cube reaches finest_box 2^(K-1) sqrt(3) from its centre.
  const float reach = params_.fractal.finest_box *
                      std::ldexp(1.0f, FractalLevels(params_.fractal) - 1) * std::sqrt(3.0f);
  lo.array() -= reach;
  hi.array() += reach;
  std::vector<Eigen::Vector3f> local;  // map voxels that shape the dimensions
  for (const std::size_t i :
       core::ParallelFilter(pool_.get(), positions.size(), kBlock, [&](std::size_t i) {
         const Eigen::Vector3f& q = positions[i];
         return (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all();
       })) {
    local.push_back(positions[i]);
  }
  const std::vector<float> dimension =
      BoxCountingDimensionAt(local, candidates, params_.fractal, pool_.get());
  std::vector<MapPoint>& mp = map_.points();
  for (std::size_t q = 0; q < query_ids.size(); ++q) mp[query_ids[q]].dimension = dimension[q];
  return dimension;
}

std::vector<Site> ScanPlanner::KeepRewarding(std::vector<Site> sites, const PointIndex& obstacles) {
  // Unknown cells near a site the robot reached are out of the LiDAR's view from there (under or
  // inside an obstacle), and those at an obstacle's foot, closer to it than min_clearance, are
  // mostly shadow the robot cannot get into: neither rewards anything.
  std::vector<FrontierCell> frontier = frontier_.Frontier([&](const Eigen::Vector2f& c) {
    const Eigen::Vector3f p(c.x(), c.y(), 0.0f);
    return InRegion(p) && !NearVisited(p, params_.frontier.dismiss_radius);
  });
  std::vector<float> clearance(frontier.size(), std::numeric_limits<float>::infinity());
  if (obstacles.size() > 0) {
    for (std::size_t k = 0; k < frontier.size(); ++k)
      obstacles.Nearest(frontier[k].ground, &clearance[k]);
  }
  {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < frontier.size(); ++k) {
      if (clearance[k] < params_.frontier.min_clearance) continue;
      frontier[kept] = frontier[k];
      clearance[kept++] = clearance[k];
    }
    frontier.resize(kept);
    clearance.resize(kept);
  }
  frontier_cells_ = frontier.size();
  frontier_ground_.clear();
  for (const FrontierCell& c : frontier) frontier_ground_.push_back(c.ground);
  const float radius = params_.frontier.reward_radius;
  for (Site& s : sites) s.frontier = CountWithin(frontier, s.p.head<2>(), radius);
  if (params_.frontier.min_cells == 0) return sites;
  std::erase_if(sites, [&](const Site& s) { return s.frontier < params_.frontier.min_cells; });
  // Frontier that no site is near gets its own, on the ground cell it borders: the guidance
  // field only proposes sites within sigma of the robot, so ground first seen from farther away
  // (beyond a corner, along a passage) would otherwise be left behind for good. Not where the
  // robot could not stand: closer to an obstacle than the path clearance.
  for (std::size_t k = 0; k < frontier.size(); ++k) {
    const FrontierCell& c = frontier[k];
    const bool covered = std::any_of(sites.begin(), sites.end(), [&](const Site& s) {
      return (s.p.head<2>() - c.centre).norm() <= radius;
    });
    if (covered || clearance[k] < params_.geodesic.clearance || Blacklisted(c.ground) ||
        NearVisited(c.ground, params_.reach_radius)) {
      continue;
    }
    Site s;
    s.p = c.ground;
    s.kind = SiteKind::kFrontier;
    s.frontier = CountWithin(frontier, s.p.head<2>(), radius);
    if (s.frontier >= params_.frontier.min_cells) sites.push_back(s);
  }
  return sites;
}

void ScanPlanner::Blacklist(const Eigen::Vector3f& p) {
  blacklist_.push_back(p);
  AdvanceRoute(p);
  active_.erase(std::remove_if(active_.begin(), active_.end(),
                               [&](const Site& s) { return Blacklisted(s.p); }),
                active_.end());
}

bool ScanPlanner::InRegion(const Eigen::Vector3f& p) const {
  return RegionContains(params_.region, p);
}

bool RegionContains(const std::vector<Eigen::Vector2f>& r, const Eigen::Vector3f& p) {
  if (r.size() < 3) return true;
  bool inside = false;  // even-odd rule
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    if ((r[i].y() > p.y()) != (r[j].y() > p.y()) &&
        p.x() < (r[j].x() - r[i].x()) * (p.y() - r[i].y()) / (r[j].y() - r[i].y()) + r[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

bool ScanPlanner::NearVisited(const Eigen::Vector3f& p, float radius) const {
  return std::any_of(visited_.begin(), visited_.end(),
                     [&](const Eigen::Vector3f& v) { return Horizontal(v, p) < radius; });
}

bool ScanPlanner::Blacklisted(const Eigen::Vector3f& p) const {
  const float radius = 0.5f * params_.sites.nms_radius;
  return std::any_of(blacklist_.begin(), blacklist_.end(),
                     [&](const Eigen::Vector3f& b) { return Horizontal(b, p) < radius; });
}

}  // namespace autoscan::planner

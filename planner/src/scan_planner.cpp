#include "autoscan/planner/scan_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>

#include "autoscan/core/thread_pool.h"
#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

using core::VoxelKey;

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point since) {
  return 1e3 * std::chrono::duration<double>(Clock::now() - since).count();
}

// One point per voxel (the first in order): indices into `points`.
std::vector<std::size_t> Thin(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<std::size_t>& candidates, float voxel) {
  core::VoxelIndex seen;  // open addressing: no allocation per voxel
  std::vector<std::size_t> kept;
  for (const std::size_t i : candidates) {
    bool added = false;
    seen.FindOrAdd(VoxelKey(points[i], voxel), 0, added);
    if (added) kept.push_back(i);
  }
  return kept;
}

float Horizontal(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  return (a - b).head<2>().norm();
}

// The cycle's obstacle index (frontier clearance, the path graph, the refinement) and the path
// graph over the whole scanned ground. Both depend only on the ground split, so they are built
// beside the guidance field.
struct CycleGraph {
  PointIndex obstacles;
  GroundGraph graph;
  double ms = 0.0;  // the build's own time
};

CycleGraph BuildCycleGraph(const std::vector<MapPoint>& mp,
                           const std::vector<Eigen::Vector3f>& positions,
                           const Eigen::Vector3f& robot, const PlannerParams& params) {
  const auto start = Clock::now();
  // Points the ground split has not seen yet (never within 1.5 sigma of the robot at a plan) are
  // neither: counted as obstacles they would fence the scanned ground's rim off.
  std::vector<std::size_t> all_ground, all_obstacles;
  for (std::size_t i = 0; i < mp.size(); ++i) {
    if (mp[i].labelled) (mp[i].ground ? all_ground : all_obstacles).push_back(i);
  }
  std::vector<Eigen::Vector3f> graph_obstacles;
  for (const std::size_t i : Thin(positions, all_obstacles, params.obstacle_voxel))
    graph_obstacles.push_back(positions[i]);
  PointIndex obstacles(std::move(graph_obstacles));
  std::vector<Eigen::Vector3f> graph_nodes;
  for (const std::size_t i : Thin(positions, all_ground, params.graph_voxel))
    graph_nodes.push_back(positions[i]);
  // The ground under and around the robot is out of the LiDAR's view (closer than the lowest
  // beam reaches) but the robot stands on it: fill that disc with nodes at the robot's height.
  // They still have to keep the clearance from obstacle points.
  for (float dx = -params.blind_radius; dx <= params.blind_radius; dx += params.graph_voxel) {
    for (float dy = -params.blind_radius; dy <= params.blind_radius; dy += params.graph_voxel) {
      if (std::hypot(dx, dy) <= params.blind_radius)
        graph_nodes.push_back(robot + Eigen::Vector3f(dx, dy, 0.0f));
    }
  }
  GroundGraph graph(std::move(graph_nodes), obstacles, params.geodesic);
  return {std::move(obstacles), std::move(graph), Ms(start)};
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

ScanPlanner::ScanPlanner(const PlannerParams& params)
    : params_((params.Validate(), params)),
      map_(params.map),
      frontier_(params.frontier.cell),
      pool_(std::make_unique<core::ThreadPool>(std::max(1, params.threads))) {}

void ScanPlanner::Integrate(const std::vector<Eigen::Vector3f>& points_W,
                            const Eigen::Vector3f& sensor, double t) {
  if (!sensor.allFinite() || !std::isfinite(t)) {
    throw PlannerInputError("planner: the sensor position and time must be finite");
  }
  map_.Integrate(points_W, t);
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

PlanResult ScanPlanner::Plan(const Eigen::Vector3f& robot, double t, double remaining_budget) {
  if (!robot.allFinite() || !std::isfinite(t) || std::isnan(remaining_budget)) {
    throw PlannerInputError("planner: robot position, time and budget must be numbers");
  }
  const auto start = Clock::now();
  PlanResult result;
  const float sigma = params_.guidance.sigma;
  std::vector<MapPoint>& mp = map_.points();

  // Ground split around the robot: the planning area and a margin of sigma / 2 whose obstacles
  // shape phi_m at the area's rim (an obstacle farther out could only lower phi_m of rim points
  // whose nearest obstacle is more than sigma / 2 away). Every voxel's position and those near,
  // in map order, from blocks of the map on the planner's threads.
  auto stage = Clock::now();
  constexpr std::size_t kBlock = 1 << 16;    // map voxels per block of a pass over the map
  constexpr std::size_t kQueryBlock = 4096;  // points per block of nearest-point queries
  std::vector<Eigen::Vector3f> positions(mp.size());
  const std::vector<std::size_t> near =
      core::ParallelFilter(pool_.get(), mp.size(), kBlock, [&](std::size_t i) {
        positions[i] = mp[i].p;
        return Horizontal(positions[i], robot) <= 1.5f * sigma;
      });
  std::future<CycleGraph> graph_build;
  {
    std::vector<Eigen::Vector3f> pts;
    pts.reserve(near.size());
    for (const std::size_t i : near) pts.push_back(positions[i]);
    const std::vector<bool> ground = SegmentGround(pts, params_.ground, pool_.get());
    for (std::size_t k = 0; k < near.size(); ++k) {
      mp[near[k]].ground = ground[k];
      mp[near[k]].labelled = true;
    }
    // The graph on a thread of its own from here on, while the planning area is gathered and the
    // field computed (inline for one thread). It reads the labels and positions, which nothing
    // after this changes.
    graph_build = std::async(params_.threads > 1 ? std::launch::async : std::launch::deferred,
                             [&] { return BuildCycleGraph(mp, positions, robot, params_); });
    frontier_.Mark(pts, ground);
  }
  std::vector<std::size_t> area_ground_all, near_obstacle_all;
  for (const std::size_t i : near) {
    if (mp[i].ground && Horizontal(positions[i], robot) <= sigma) area_ground_all.push_back(i);
    if (!mp[i].ground) near_obstacle_all.push_back(i);
  }
  const std::vector<std::size_t> area = Thin(positions, area_ground_all, params_.planning_voxel);
  const std::vector<std::size_t> obstacle_ids =
      Thin(positions, near_obstacle_all, params_.obstacle_voxel);
  std::vector<Eigen::Vector3f> ground_pts, obstacle_pts;
  for (const std::size_t i : area) ground_pts.push_back(positions[i]);
  for (const std::size_t i : obstacle_ids) obstacle_pts.push_back(positions[i]);
  result.area_ground = ground_pts.size();
  result.area_obstacles = obstacle_pts.size();
  result.ms.ground = Ms(stage);

  // Guidance field: Eq. (2), (3), (4) with phi kept at its minimum over time.
  GuidanceField field;
  stage = Clock::now();
  field.phi_d = DistanceTerm(ground_pts, robot, sigma);
  result.ms.distance = Ms(stage);
  stage = Clock::now();
  field.phi_m = MedialTerm(ground_pts, obstacle_pts, sigma);
  field.phi.resize(ground_pts.size());
  for (std::size_t k = 0; k < area.size(); ++k) {
    const float now =
        params_.guidance.omega * field.phi_d[k] + (1.0f - params_.guidance.omega) * field.phi_m[k];
    MapPoint& m = mp[area[k]];
    m.phi = std::min(m.phi, now);
    field.phi[k] = m.phi;
  }
  result.ms.medial = Ms(stage);

  // Observability from the latest viewpoint against k past ones spaced history_spacing apart.
  stage = Clock::now();
  const Eigen::Vector3f viewpoint = viewpoints_.empty() ? robot : viewpoints_.back().second;
  std::vector<Eigen::Vector3f> past;
  for (int k = 1; k <= params_.history_k && !viewpoints_.empty(); ++k) {
    const double when = t - k * params_.history_spacing;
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
  for (const Eigen::Vector3f& o : obstacle_pts) {
    if (Horizontal(o, robot) <= sigma + 1.0f) occluders.push_back(o);
  }
  ComputeObservability(ground_pts, occluders, viewpoint, past, params_.guidance, field,
                       pool_.get());
  ComputeTau(ground_pts, params_.guidance, field);
  for (std::size_t k = 0; k < area.size(); ++k) {
    MapPoint& m = mp[area[k]];
    m.rho = field.rho[k];
    m.rho_smooth = field.rho_smooth[k];
    m.tau = field.tau[k];
    field_set_[area[k]] = true;
  }
  result.ms.observability = Ms(stage);

  // Sites: re-evaluated inside the planning area, kept outside it, retired once reached.
  stage = Clock::now();
  // With the frontier reward on, a site lives while it has unscanned ground near it, whatever its
  // tau: in passages narrower than about 2 sigma phi_m stays low, and once rho~ fades (the ground
  // was seen from the past viewpoints) tau drops below min_tau before the robot gets there, so
  // the passage beyond is never entered (courtyard: the 5 m band behind the north wing).
  SiteParams extract = params_.sites;
  if (params_.frontier.min_cells > 0) extract.min_tau = 0.0f;
  std::vector<Site> fresh = ExtractSites(ground_pts, field, extract);
  std::vector<Site> active;
  for (const Site& s : active_) {
    if (Horizontal(s.p, robot) > sigma) active.push_back(s);
  }
  for (Site& s : fresh) {
    if (Horizontal(s.p, robot) < params_.reach_radius || NearVisited(s.p, params_.reach_radius) ||
        Blacklisted(s.p) || !InRegion(s.p)) {
      continue;
    }
    s.point = area[s.point];  // from planning-area index to map index
    active.push_back(s);
  }
  for (auto it = active.begin(); it != active.end();) {
    if (Horizontal(it->p, robot) < params_.reach_radius) {
      visited_.push_back(it->p);
      it = active.erase(it);
    } else {
      ++it;
    }
  }
  result.ms.sites = Ms(stage);
  const CycleGraph built = graph_build.get();
  const PointIndex& obstacle_index = built.obstacles;
  const GroundGraph& graph = built.graph;
  stage = Clock::now();
  active_ = KeepRewarding(active, obstacle_index);
  result.sites = active_;
  result.frontier_cells = frontier_cells_;
  result.ms.sites += Ms(stage);
  if (active_.empty()) {
    result.status = PlanStatus::kDoneNoSites;
    result.reason = "no visit sites left in the active set";
    result.ms.total = Ms(start);
    return result;
  }

  // Geodesic distances from the robot over the graph built beside the field.
  stage = Clock::now();
  const long robot_node = graph.Attach(robot);
  const std::vector<float> from_robot = graph.DistancesFrom(robot_node);
  std::vector<long> site_node(active_.size());
  std::vector<int> reachable_oa, reachable_be;
  for (std::size_t s = 0; s < active_.size(); ++s) {
    site_node[s] = graph.Attach(active_[s].p);
    if (site_node[s] < 0 || !std::isfinite(from_robot[static_cast<std::size_t>(site_node[s])]))
      continue;
    (active_[s].kind == SiteKind::kOpenArea ? reachable_oa : reachable_be)
        .push_back(static_cast<int>(s));
  }
  result.ms.geodesic = built.ms + Ms(stage);

  // OA sites greedily (nearest by geodesic), else the online TSP over BE sites. The paper writes
  // the leg cost as d / (1 - tau) (Eq. 8) while its code uses the confidence 1 - tau as the
  // "value", so the effective cost is d / tau: legs to high-tau sites are cheap. We use
  // d / max(tau_floor, tau) with tau_floor = 0.5.
  stage = Clock::now();
  auto leg = [&](float d, int to) {
    return static_cast<double>(d) /
           std::max(params_.tau_floor, active_[static_cast<std::size_t>(to)].tau);
  };
  if (!reachable_oa.empty()) {
    result.target = *std::min_element(reachable_oa.begin(), reachable_oa.end(), [&](int a, int b) {
      return from_robot[static_cast<std::size_t>(site_node[a])] <
             from_robot[static_cast<std::size_t>(site_node[b])];
    });
  } else if (!reachable_be.empty()) {
    const int n = static_cast<int>(reachable_be.size()) + 1;
    TourProblem problem;
    problem.cost = Eigen::MatrixXd::Zero(n, n);
    for (int j = 1; j < n; ++j) {
      problem.cost(0, j) = leg(from_robot[static_cast<std::size_t>(site_node[reachable_be[j - 1]])],
                               reachable_be[j - 1]);
    }
    // One Dijkstra per site, each filling its own row.
    core::ParallelFor(pool_.get(), n - 1, [&](int row) {
      const int i = row + 1;
      const std::vector<float> from = graph.DistancesFrom(site_node[reachable_be[i - 1]]);
      for (int j = 1; j < n; ++j) {
        if (i == j) continue;
        problem.cost(i, j) = leg(from[static_cast<std::size_t>(site_node[reachable_be[j - 1]])],
                                 reachable_be[j - 1]);
      }
    });
    const Tour tour = SolveTour(problem, params_.tour);
    for (std::size_t k = 1; k < tour.order.size(); ++k)
      result.tour.push_back(reachable_be[tour.order[k] - 1]);
    result.target = result.tour.front();
  }
  result.ms.tour = Ms(stage);
  if (result.target < 0) {
    result.status = PlanStatus::kNoReachableSite;
    result.reason =
        std::to_string(active_.size()) + " sites, none reachable over the scanned ground";
    result.ms.total = Ms(start);
    return result;
  }
  // A target the remaining budget cannot reach gives way to the nearest site: the run ends only
  // when no site is within the budget (the tour's first leg may be long while a site is close).
  const auto geodesic_to = [&](int s) {
    return static_cast<double>(from_robot[static_cast<std::size_t>(site_node[s])]);
  };
  if (geodesic_to(result.target) > remaining_budget) {
    int nearest = result.target;
    for (const std::vector<int>* ids : {&reachable_oa, &reachable_be}) {
      for (const int s : *ids) {
        if (geodesic_to(s) < geodesic_to(nearest)) nearest = s;
      }
    }
    if (nearest != result.target && geodesic_to(nearest) <= remaining_budget) {
      result.target = nearest;
      result.tour.clear();
    }
  }

  stage = Clock::now();
  const GeodesicPath shortest =
      graph.Find(robot, active_[static_cast<std::size_t>(result.target)].p);
  result.ms.geodesic += Ms(stage);
  if (shortest.status != PathStatus::kFound) {
    result.status = PlanStatus::kNoReachableSite;
    result.reason = std::string("path to the target: ") + PathStatusName(shortest.status);
    result.ms.total = Ms(start);
    return result;
  }
  result.shortest = shortest.points;
  result.path = shortest.points;
  result.length = shortest.length;

  if (params_.refine_path && shortest.points.size() >= 2) {
    // Scan quality near the path (Sec. V-A): candidates are the planning area's thinned ground
    // and obstacle points within the band around the path, one per quality voxel; their
    // neighbourhoods are counted on the map's own voxels.
    stage = Clock::now();
    const float band = params_.refine.search_radius;
    const PointIndex path_index(shortest.points);
    std::vector<std::size_t> area_and_obstacles = area;
    area_and_obstacles.insert(area_and_obstacles.end(), obstacle_ids.begin(), obstacle_ids.end());
    std::vector<std::size_t> near_path_ids = core::ParallelFilter(
        pool_.get(), area_and_obstacles.size(), kQueryBlock, [&](std::size_t k) {
          float d = 0.0f;
          path_index.Nearest(positions[area_and_obstacles[k]], &d);
          return d <= band;
        });
    for (std::size_t& k : near_path_ids) k = area_and_obstacles[k];
    std::vector<std::size_t> query_ids = Thin(positions, near_path_ids, params_.quality_voxel);
    std::vector<Eigen::Vector3f> candidates;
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
    for (std::size_t q = 0; q < query_ids.size(); ++q) mp[query_ids[q]].dimension = dimension[q];
    result.ms.fractal = Ms(stage);
    stage = Clock::now();
    const RefinedPath refined = RefinePath(shortest.points, candidates, dimension, obstacle_index,
                                           graph.ground(), params_.refine);
    result.path = refined.points;
    result.length = refined.length;
    result.refined = refined.refined;
    result.ms.refinement = Ms(stage);
  }

  if (result.length > remaining_budget) {
    result.status = PlanStatus::kDoneBudget;
    result.reason = "the next path (" + std::to_string(result.length) +
                    " m) is longer than the remaining budget (" + std::to_string(remaining_budget) +
                    " m)";
  } else {
    result.status = PlanStatus::kPath;
    result.reason = std::string("to ") +
                    SiteKindName(active_[static_cast<std::size_t>(result.target)].kind) + " site " +
                    std::to_string(result.target);
  }
  result.ms.total = Ms(start);
  return result;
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
  active_.erase(std::remove_if(active_.begin(), active_.end(),
                               [&](const Site& s) { return Blacklisted(s.p); }),
                active_.end());
}

bool ScanPlanner::InRegion(const Eigen::Vector3f& p) const {
  const std::vector<Eigen::Vector2f>& r = params_.region;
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

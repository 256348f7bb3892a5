// The paper's planner (planner::ScanPlanner, Algorithm 1) behind the planner interface, keys
// "planner.*": registered as "paper", and with its target rule swapped as the baselines that
// share the rest of its cycle ("greedy", "random-walk", "nbv", "frontier", "fermat-spiral").

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>

#include "autoscan/core/errors.h"
#include "autoscan/planner/scan_planner.h"
#include "autoscan/trial/scene.h"
#include "autoscan/trial/supervisor.h"
#include "builtins.h"
#include "known_area.h"
#include "param_overrides.h"

namespace autoscan::trial {
namespace {

constexpr char kPrefix[] = "planner.";

using Table = core::ParamTable<planner::PlannerParams>;

planner::PlannerParams ParamsFrom(const Table& table, planner::TargetRule rule,
                                  const ParamOverrides& overrides) {
  planner::PlannerParams p = ApplyOverrides(table, kPrefix, overrides);
  p.rule = rule;
  return p;
}

// A route known in advance (TargetRule::kCoverageRoute), made from the robot's start at the first
// plan, with what to report of it under metrics.json's "sites".
struct PlannedRoute {
  std::vector<Eigen::Vector3f> points;
  std::map<std::string, long> counters;
};
using RouteMaker = std::function<PlannedRoute(const Eigen::Vector3f& start)>;

class PaperPlanner final : public ScanningPlanner {
 public:
  PaperPlanner(const PlannerSetup& setup, const planner::PlannerParams& params,
               RouteMaker make_route = {})
      : params_(WithSetup(params, setup)), planner_(params_), make_route_(std::move(make_route)) {}

  void Integrate(const Revolution& r) override {
    planner_.Integrate(r.points_W, r.X_WL.translation().cast<float>(), r.t);
  }

  PlanOutcome Plan(const PlanRequest& request) override {
    double route_ms = 0.0;  // planning the route in advance, at the first plan
    if (make_route_) {
      const auto start = std::chrono::steady_clock::now();
      PlannedRoute route =
          std::exchange(make_route_, nullptr)(request.X_WR.translation().cast<float>());
      route_counters_ = std::move(route.counters);
      planner_.SetRoute(std::move(route.points));
      route_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count();
    }
    const planner::PlanResult r =
        planner_.Plan(request.X_WR.translation().cast<float>(), request.t, request.budget_left_m);
    PlanOutcome out;
    out.status = StatusOf(r.status);
    out.status_name = planner::PlanStatusName(r.status);
    out.reason = r.reason;
    out.path = r.path;
    out.length = r.length;
    out.refined = r.refined;
    out.smoothed = r.smoothed;
    out.time_capped = r.time_capped;
    out.target = r.target;
    out.sites.reserve(r.sites.size());
    for (std::size_t k = 0; k < r.sites.size(); ++k) {
      const planner::Site& s = r.sites[k];
      // The supervisor weighs plans as the tour does: length / max(tau floor, tau).
      PlannerSite site{s.p, s.tau, std::max<double>(params_.tau_floor, s.tau),
                       planner::SiteKindName(s.kind)};
      if (k < r.site_distance.size()) site.path_m = r.site_distance[k];
      out.sites.push_back(site);
    }
    // The frontier the sites are rewarded by, magenta as FR sites are drawn; a route planned in
    // advance, coral as its legs' ends.
    out.layers.push_back({"frontier", r.frontier, SiteColor("FR")});
    if (const planner::RouteLegs* route = planner_.route()) {
      out.layers.push_back({"route", route->points(), SiteColor("FS")});
    }
    const auto ms = r.ms.Values();
    for (std::size_t k = 0; k < ms.size(); ++k) {
      // A planner with a route planned in advance shows that as a stage of its first plan.
      if (k + 1 == ms.size() && planner_.route()) out.stage_ms.push_back({"route", route_ms});
      out.stage_ms.push_back(
          {planner::StageTimes::kNames[k], ms[k] + (k + 1 == ms.size() ? route_ms : 0.0)});
    }
    return out;
  }

  void TargetReached(const Eigen::Vector3f& target) override { planner_.MarkVisited(target); }
  void TargetAbandoned(const Eigen::Vector3f& target) override { planner_.Blacklist(target); }
  double reach_radius() const override { return params_.reach_radius; }
  // Sites move a little between cycles as the field changes: within half the NMS radius of
  // each other they are the same site.
  double same_target_radius() const override { return 0.5 * params_.sites.nms_radius; }
  std::vector<Eigen::Vector3f> Visited() const override { return planner_.visited(); }

  std::vector<Eigen::Vector3f> ObstaclesNear(const Eigen::Vector3f& robot, double radius,
                                             float below, double above) const override {
    std::vector<Eigen::Vector3f> obstacles;
    for (const planner::MapPoint& m : planner_.map().points()) {
      if (m.ground || Horizontal(m.p, robot) > radius) continue;
      const float dz = m.p.z() - robot.z();
      if (dz < -below || dz > static_cast<float>(above)) continue;
      obstacles.emplace_back(m.p.x(), m.p.y(), 0.0f);
    }
    return obstacles;
  }

  sim::FieldCloud Map() const override {
    sim::FieldCloud cloud;
    const planner::ScanMap& map = planner_.map();
    std::vector<float> ground, hits, scans;
    for (const planner::MapPoint& m : map.points()) {
      cloud.points.push_back(m.p);
      ground.push_back(m.ground ? 1.0f : 0.0f);
      hits.push_back(static_cast<float>(m.hits));
      scans.push_back(static_cast<float>(m.scans));
    }
    cloud.Set("confidence", planner_.Confidence());
    cloud.Set("ground", std::move(ground));
    cloud.Set("hits", std::move(hits));
    cloud.Set("scans", std::move(scans));
    return cloud;
  }

  std::pair<std::vector<Eigen::Vector3f>, std::size_t> MapSample(
      std::size_t at_most) const override {
    const std::vector<planner::MapPoint>& points = planner_.map().points();
    return {EveryKth(points, at_most, [](const planner::MapPoint& m) { return m.p; }),
            points.size()};
  }

  std::vector<Eigen::Vector3f> KnownRoute() const override {
    const planner::RouteLegs* route = planner_.route();
    return route ? route->points() : std::vector<Eigen::Vector3f>{};
  }

  std::map<std::string, long> Counters() const override {
    std::map<std::string, long> counters = {
        {"visited", static_cast<long>(planner_.visited().size())},
        {"blacklisted", static_cast<long>(planner_.blacklisted().size())}};
    if (const planner::OctreeFrontier* octree = planner_.octree()) {
      counters["octree_bytes"] = static_cast<long>(octree->memory_bytes());
      counters["octree_leaves"] = static_cast<long>(octree->leaves());
    }
    if (const planner::RouteLegs* route = planner_.route()) {
      counters.insert(route_counters_.begin(), route_counters_.end());
      counters["route_legs"] = static_cast<long>(route->legs());
      counters["route_legs_driven"] = static_cast<long>(route->driven());
    }
    return counters;
  }

 private:
  static planner::PlannerParams WithSetup(planner::PlannerParams p, const PlannerSetup& setup) {
    p.region = setup.region;
    p.threads = setup.threads;
    p.geodesic.max_step = static_cast<float>(setup.drive.max_step);
    p.geodesic.max_slope_deg = static_cast<float>(setup.drive.max_slope_deg);
    p.walk.seed = setup.seed;
    return p;
  }
  static PlanOutcome::Status StatusOf(planner::PlanStatus s) {
    switch (s) {
      case planner::PlanStatus::kPath:
        return PlanOutcome::Status::kPath;
      case planner::PlanStatus::kDoneNoSites:
        return PlanOutcome::Status::kDone;
      case planner::PlanStatus::kDoneBudget:
        return PlanOutcome::Status::kOverBudget;
      case planner::PlanStatus::kNoReachableSite:
        return PlanOutcome::Status::kNoReachable;
    }
    return PlanOutcome::Status::kDone;
  }

  planner::PlannerParams params_;
  planner::ScanPlanner planner_;
  RouteMaker make_route_;
  std::map<std::string, long> route_counters_;
};

// The Fermat-spiral route over the world's drivable area from `start`, on the terrain.
PlannedRoute FermatRoute(const sim::World& world, const planner::DrivableRaster& area,
                         const planner::FermatSpiralParams& params, const Eigen::Vector3f& start) {
  const planner::CoverageRoute route =
      planner::FermatSpiralRoute(area, start.head<2>().cast<double>(), params);
  PlannedRoute known;
  for (const Eigen::Vector2d& q : route.points) {
    const std::optional<double> z = world.TerrainHeight(q.x(), q.y());
    known.points.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()),
                              z ? static_cast<float>(*z) : start.z());
  }
  if (known.points.size() < 2) known.points.push_back(start);
  known.counters = {{"route_length_m", std::lround(route.length)},
                    {"route_spacing_mm", std::lround(1000.0 * route.spacing)},
                    {"route_levels", route.levels},
                    {"route_contours", route.contours},
                    {"route_regions", route.regions},
                    {"route_rerouted_links", route.rerouted},
                    {"route_contours_left_out", route.left_out}};
  return known;
}

// An entry for ScanPlanner with `rule`, its keys those of `table` under "planner.".
PlannerEntry ScanPlannerEntry(std::string name, std::string description, planner::TargetRule rule,
                              const Table& table) {
  PlannerEntry e;
  e.name = std::move(name);
  e.description = std::move(description);
  e.prefix = kPrefix;
  e.docs = [&table] { return table.Docs(kPrefix); };
  e.resolve = [&table, rule](const ParamOverrides& o) {
    return table.Values(ParamsFrom(table, rule, o), kPrefix);
  };
  e.make = [&table, rule](const PlannerSetup& setup, const ParamOverrides& o) {
    return std::make_unique<PaperPlanner>(setup, ParamsFrom(table, rule, o));
  };
  return e;
}

}  // namespace

PlannerEntry FermatSpiralPlannerEntry() {
  const Table& table = planner::FermatSpiralPlannerParamTable();
  constexpr planner::TargetRule kRule = planner::TargetRule::kCoverageRoute;
  PlannerEntry e = ScanPlannerEntry(
      "fermat-spiral",
      "Fermat-spiral coverage (Zhao et al. 2016, Wu et al. 2019) of the drivable area read from "
      "the world (the method needs the scene known): contour-parallel offsets, spiralled and "
      "joined into one route, driven leg by leg",
      kRule, table);
  e.needs_known_scene = true;
  e.make = [&table](const PlannerSetup& setup, const ParamOverrides& o) {
    const planner::PlannerParams params = ParamsFrom(table, kRule, o);
    if (!setup.known_scene) {
      throw core::InputError(
          "fermat-spiral: the planner needs the scene known (PlannerSetup::"
          "known_scene), as its entry's needs_known_scene says");
    }
    const sim::World& world = *setup.known_scene;
    planner::DrivableRaster area = KnownDrivableArea(world, setup.drive);
    if (!area.AnyDrivable()) {
      throw core::InputError(world.spec().file +
                             ": region: no drivable ground for the fermat-spiral planner "
                             "(inside the region, off the objects and within the drive's "
                             "max_slope_deg); widen the region or pick another planner");
    }
    RouteMaker make_route = [&world, area = std::move(area),
                             fermat = params.fermat](const Eigen::Vector3f& start) {
      return FermatRoute(world, area, fermat, start);
    };
    return std::make_unique<PaperPlanner>(setup, params, std::move(make_route));
  };
  return e;
}

PlannerEntry PaperPlannerEntry() {
  return ScanPlannerEntry("paper",
                          "the paper's Algorithm 1: guidance field, visit sites, online TSP, "
                          "geodesic path, B-spline refinement",
                          planner::TargetRule::kPaperTour, planner::PlannerParamTable());
}

PlannerEntry GreedyPlannerEntry() {
  return ScanPlannerEntry("greedy",
                          "the paper's sites without the online TSP: always the site of the most "
                          "tau per metre of geodesic (the paper's greedy alternative)",
                          planner::TargetRule::kGreedy, planner::PlannerParamTable());
}

PlannerEntry RandomWalkPlannerEntry() {
  return ScanPlannerEntry("random-walk",
                          "a random reachable ground point within planner.walk-radius, driven to, "
                          "then another (deterministic per seed)",
                          planner::TargetRule::kRandomWalk, planner::RandomWalkPlannerParamTable());
}

PlannerEntry NextBestViewPlannerEntry() {
  return ScanPlannerEntry("nbv",
                          "greedy next-best-view (Bircher et al. 2016): candidate views on the "
                          "scanned ground scored by the unknown cells a simulated sweep on the "
                          "map reveals x exp(-lambda x path length)",
                          planner::TargetRule::kNextBestView,
                          planner::NextBestViewPlannerParamTable());
}

PlannerEntry FrontierPlannerEntry() {
  return ScanPlannerEntry("frontier",
                          "frontier exploration on an OctoMap octree (the paper's ROS comparison; "
                          "explore_lite's cost: potential x distance - gain x size)",
                          planner::TargetRule::kFrontier, planner::FrontierPlannerParamTable());
}

}  // namespace autoscan::trial

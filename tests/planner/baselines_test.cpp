// The baselines that share the paper planner's cycle (greedy, random walk) and the paper's
// ablation switches (docs/planner.md#baselines-and-ablations).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "autoscan/planner/next_best_view.h"
#include "autoscan/planner/octree_frontier.h"
#include "autoscan/planner/planner_error.h"
#include "autoscan/planner/scan_planner.h"
#include "synthetic_scenes.h"

namespace autoscan::planner {
namespace {

const test::WallScene& Scene() {
  static const test::WallScene scene;
  return scene;
}

const Eigen::Vector3f kSensor(0, 0, 1.2f);

// One scan from 1.2 m above the origin into `planner`, one plan from the origin.
PlanResult ScanAndPlan(ScanPlanner& planner) {
  planner.Integrate(Scene().Scan(kSensor), kSensor, 0.0);
  return planner.Plan({0, 0, 0}, 0.0, 1000.0);
}

// Per map point after one plan: phi, rho and rho~.
struct Fields {
  std::vector<float> phi, rho, rho_smooth;
};

Fields FieldsAfterOnePlan(const PlannerParams& params) {
  ScanPlanner planner(params);
  (void)ScanAndPlan(planner);
  Fields f;
  for (const MapPoint& m : planner.map().points()) {
    f.phi.push_back(m.phi);
    f.rho.push_back(m.rho);
    f.rho_smooth.push_back(m.rho_smooth);
  }
  return f;
}

TEST(PlannerAblations, EachSwitchRemovesItsTermAndNothingElse) {
  const Fields all = FieldsAfterOnePlan({});
  const auto with = [](auto set) {
    PlannerParams p;
    set(p.guidance);
    return FieldsAfterOnePlan(p);
  };
  const Fields no_distance = with([](GuidanceParams& g) { g.distance_term = false; });
  const Fields medial_only = with([](GuidanceParams& g) { g.omega = 0.0f; });
  const Fields no_medial = with([](GuidanceParams& g) { g.medial_term = false; });
  const Fields distance_only = with([](GuidanceParams& g) { g.omega = 1.0f; });
  // phi is the other term alone, bit for bit; the observability is untouched.
  EXPECT_EQ(no_distance.phi, medial_only.phi);
  EXPECT_EQ(no_medial.phi, distance_only.phi);
  for (const Fields* ablated : {&no_distance, &no_medial}) {
    EXPECT_NE(ablated->phi, all.phi);
    EXPECT_EQ(ablated->rho, all.rho);
    EXPECT_EQ(ablated->rho_smooth, all.rho_smooth);
  }
  PlannerParams none;
  none.guidance.distance_term = none.guidance.medial_term = false;
  try {
    ScanPlanner planner(none);
    FAIL() << "both terms off was accepted";
  } catch (const PlannerInputError& e) {
    EXPECT_NE(std::string(e.what()).find("phi-d = 0: must be 1"), std::string::npos) << e.what();
  }
}

// The cost the greedy rule minimises: geodesic / max(tau floor, tau).
double GreedyCost(const PlanResult& r, std::size_t s, float tau_floor) {
  return r.site_distance[s] / std::max(tau_floor, r.sites[s].tau);
}

// 2 m in front of the wall at x = 6: the nearest sites lie beside the wall (phi_m low, tau about
// 0.5), the open ground west is farther and richer (tau about 0.87).
TEST(GreedyPlanner, TakesTheReachableSiteOfTheMostTauPerMetre) {
  const Eigen::Vector3f robot(4, 0, 0), sensor = robot + Eigen::Vector3f(0, 0, 1.2f);
  const auto plan = [&](TargetRule rule) {
    PlannerParams params;
    params.rule = rule;
    ScanPlanner planner(params);
    planner.Integrate(Scene().Scan(sensor), sensor, 0.0);
    return planner.Plan(robot, 0.0, 1000.0);
  };
  const PlanResult r = plan(TargetRule::kGreedy);
  ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
  ASSERT_EQ(r.site_distance.size(), r.sites.size());
  const auto target = static_cast<std::size_t>(r.target);
  const float floor = PlannerParams{}.tau_floor;
  std::size_t nearest = target;
  for (std::size_t s = 0; s < r.sites.size(); ++s) {
    if (!std::isfinite(r.site_distance[s])) continue;
    EXPECT_LE(GreedyCost(r, target, floor), GreedyCost(r, s, floor)) << s;
    if (r.site_distance[s] < r.site_distance[nearest]) nearest = s;
  }
  EXPECT_LT(r.sites[target].p.x(), 0.0f);  // the open branch
  EXPECT_GT(r.sites[target].tau, r.sites[nearest].tau);
  EXPECT_LT((r.path.back() - r.sites[target].p).norm(), 1.0f);
  // The paper's rule on the same input takes the nearest OA site, the one beside the wall.
  const PlanResult p = plan(TargetRule::kPaperTour);
  ASSERT_EQ(p.status, PlanStatus::kPath) << p.reason;
  const Site& paper_target = p.sites[static_cast<std::size_t>(p.target)];
  EXPECT_EQ(paper_target.kind, SiteKind::kOpenArea);
  EXPECT_GT(paper_target.p.x(), 0.0f);
  EXPECT_LT((paper_target.p - r.sites[nearest].p).norm(), 1e-3f);
}

PlannerParams WalkParams(std::uint64_t seed) {
  PlannerParams params;
  params.rule = TargetRule::kRandomWalk;
  params.walk.seed = seed;
  return params;
}

// The goals of `draws` plans from the origin, each marked visited before the next.
std::vector<Eigen::Vector3f> WalkGoals(std::uint64_t seed, int draws) {
  ScanPlanner planner(WalkParams(seed));
  std::vector<Eigen::Vector3f> goals;
  for (int k = 0; k < draws; ++k) {
    const PlanResult r = ScanAndPlan(planner);
    EXPECT_EQ(r.status, PlanStatus::kPath) << r.reason;
    if (r.target < 0) break;
    goals.push_back(r.sites[static_cast<std::size_t>(r.target)].p);
    planner.MarkVisited(goals.back());
  }
  return goals;
}

TEST(RandomWalkPlanner, TheSeedDecidesTheGoals) {
  const std::vector<Eigen::Vector3f> a = WalkGoals(1, 6);
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(WalkGoals(1, 6), a);
  EXPECT_NE(WalkGoals(2, 6), a);
  // Six draws from one place are not all the same goal.
  int distinct = 0;
  for (std::size_t k = 1; k < a.size(); ++k) distinct += (a[k] - a[0]).norm() > 1.0f;
  EXPECT_GE(distinct, 4);
}

TEST(RandomWalkPlanner, KeepsItsGoalUntilReachedAndDrawsWithinTheRadius) {
  const PlannerParams params = WalkParams(7);
  ScanPlanner planner(params);
  const PlanResult first = ScanAndPlan(planner);
  ASSERT_EQ(first.status, PlanStatus::kPath) << first.reason;
  ASSERT_EQ(first.sites.size(), 1u);
  EXPECT_EQ(SiteKindName(first.sites[0].kind), "RW");
  const Eigen::Vector3f goal = first.sites[0].p;
  EXPECT_GE(first.site_distance[0], params.walk.min_distance);
  EXPECT_LE(first.site_distance[0], params.walk.radius);
  // The path keeps the clearance from the wall at x = 6, |y| <= 4.
  for (const Eigen::Vector3f& q : first.path) {
    const float dy = std::max(0.0f, std::abs(q.y()) - 4.0f);
    EXPECT_GE(std::hypot(q.x() - 6.0f, dy), params.geodesic.clearance - 0.05f) << q.transpose();
  }
  // The next plan keeps it; once given up, no goal near it is drawn again.
  EXPECT_EQ(ScanAndPlan(planner).sites[0].p, goal);
  planner.Blacklist(goal);
  for (int k = 0; k < 5; ++k) {
    const PlanResult r = ScanAndPlan(planner);
    ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
    EXPECT_GT((r.sites[0].p - goal).head<2>().norm(), 0.5f * params.sites.nms_radius);
    planner.MarkVisited(r.sites[0].p);
  }
}

}  // namespace
}  // namespace autoscan::planner

namespace autoscan::planner {
namespace {

// A corridor along x in [-10, 10], 5 m wide between walls 2 m high at y = +-2.5, closed by a
// wall at x = 10 and open at x = -10 onto ground never scanned: every point of it, as one scan
// from above (x0, 0).
std::vector<Eigen::Vector3f> Corridor() {
  std::vector<Eigen::Vector3f> points;
  for (float x = -10; x <= 10; x += 0.1f) {
    for (float y = -2.4f; y <= 2.4f; y += 0.1f) points.emplace_back(x, y, 0.0f);
    for (float z = 0.05f; z <= 2.0f; z += 0.1f) {
      points.emplace_back(x, -2.5f, z);
      points.emplace_back(x, 2.5f, z);
    }
  }
  for (float y = -2.5f; y <= 2.5f; y += 0.1f) {
    for (float z = 0.05f; z <= 2.0f; z += 0.1f) points.emplace_back(10.0f, y, z);
  }
  return points;
}

PlanResult PlanInCorridor(PlannerParams params, float x0) {
  params.rule = TargetRule::kNextBestView;
  ScanPlanner planner(params);
  const Eigen::Vector3f sensor(x0, 0, 1.2f);
  planner.Integrate(Corridor(), sensor, 0.0);
  return planner.Plan({x0, 0, 0}, 0.0, 1000.0);
}

TEST(ViewGrid, ASweepCountsTheUnknownCellsItReachesOnceAndStopsAtAWall) {
  // Known open ground over [-5, 5]^2 but for an unknown 2 x 2 m patch at x in [2, 4], y in
  // [-1, 1]; a wall (obstacle points 1 m up on the ground) at x in [-3.5, -3] across it, and a
  // kerb (0.1 m up) at x in [1, 1.5] that rays pass over.
  std::vector<MapPoint> map;
  const auto add = [&](float x, float y, float z, bool ground) {
    MapPoint m;
    m.p = {x, y, z};
    m.ground = ground;
    m.labelled = true;
    map.push_back(m);
  };
  for (float x = -4.95f; x < 5; x += 0.1f) {
    for (float y = -4.95f; y < 5; y += 0.1f) {
      const bool patch = x > 2 && x < 4 && y > -1 && y < 1;
      if (!patch) add(x, y, 0.0f, true);
      if (x > -3.5f && x < -3.0f) add(x, y, 1.0f, false);
      if (x > 1.0f && x < 1.5f) add(x, y, 0.1f, false);
    }
  }
  const ViewGrid grid(map, {0, 0}, 5.0f, 0.5f);
  EXPECT_EQ(grid.At({3, 0}), ViewGrid::kUnknown);
  EXPECT_EQ(grid.At({-3.25f, 0}), ViewGrid::kBlocking);
  EXPECT_EQ(grid.At({0, 0}), ViewGrid::kOpen);
  EXPECT_EQ(grid.At({1.25f, 0}), ViewGrid::kOpen);
  // From (0, 0) the patch (16 cells) is in view; from behind the wall it is not.
  EXPECT_EQ(grid.SweepGain({0, 0}, 8.0f, 720), 16);
  EXPECT_EQ(grid.SweepGain({0, 0}, 8.0f, 720), 16);  // a second sweep counts afresh
  EXPECT_EQ(grid.SweepGain({-4, 0}, 8.0f, 720), 0);
  EXPECT_EQ(grid.SweepGain({0, 0}, 1.5f, 720), 0);  // out of reach
  // A region that leaves the patch out leaves nothing to reveal.
  const ViewGrid outside(map, {0, 0}, 5.0f, 0.5f,
                         [](const Eigen::Vector2f& p) { return p.x() < 0; });
  EXPECT_EQ(outside.SweepGain({0, 0}, 8.0f, 720), 0);
}

TEST(NextBestViewPlanner, GoesToTheOpenEndNotTheNearerClosedOne) {
  const PlanResult r = PlanInCorridor({}, 4.0f);
  ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
  ASSERT_GE(r.target, 0);
  const Site& target = r.sites[static_cast<std::size_t>(r.target)];
  EXPECT_EQ(SiteKindName(target.kind), "NV");
  EXPECT_EQ(target.tau, 1.0f);  // the most revealing view
  EXPECT_LT(target.p.x(), -4.0f) << target.p.transpose();
  EXPECT_LE(r.sites.size(), static_cast<std::size_t>(PlannerParams{}.nbv.candidates));
  EXPECT_GE(r.sites.size(), 10u);
  // Views at the closed end reveal less than those at the open one.
  float closed_end = 0.0f, open_end = 0.0f;
  for (const Site& s : r.sites) {
    if (s.p.x() > 6.0f) closed_end = std::max(closed_end, s.tau);
    if (s.p.x() < -6.0f) open_end = std::max(open_end, s.tau);
  }
  EXPECT_LT(closed_end, open_end);
}

TEST(NextBestViewPlanner, EndsWhenNoViewRevealsEnough) {
  // The region is the corridor itself: all of it scanned, nothing inside left to reveal.
  PlannerParams params;
  params.region = {{-10, -2.5f}, {10, -2.5f}, {10, 2.5f}, {-10, 2.5f}};
  const PlanResult r = PlanInCorridor(params, 4.0f);
  EXPECT_EQ(r.status, PlanStatus::kDoneNoSites) << r.reason;
  EXPECT_NE(r.reason.find("below 5"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace autoscan::planner

namespace autoscan::planner {
namespace {

TEST(OctreeFrontier, ARayMarksItsWayFreeAndItsEndOccupied) {
  FrontierExplorerParams params;
  OctreeFrontier octree(params);
  const Eigen::Vector3f sensor(0.1f, 0.1f, 0.1f);
  octree.Insert({{5.1f, 0.1f, 0.1f}, {40.1f, 3.1f, 0.1f}}, sensor);
  EXPECT_EQ(octree.At({2.5f, 0.1f, 0.1f}), OctreeFrontier::State::kFree);
  EXPECT_EQ(octree.At({5.1f, 0.1f, 0.1f}), OctreeFrontier::State::kOccupied);
  EXPECT_EQ(octree.At({0.1f, 3.1f, 0.1f}), OctreeFrontier::State::kUnknown);
  // A return beyond max_range: free up to it, nothing known beyond, no end voxel.
  const Eigen::Vector3f dir = (Eigen::Vector3f(40.1f, 3.1f, 0.1f) - sensor).normalized();
  EXPECT_EQ(octree.At(sensor + (params.max_range - 1.0f) * dir), OctreeFrontier::State::kFree);
  EXPECT_EQ(octree.At(sensor + (params.max_range + 1.0f) * dir), OctreeFrontier::State::kUnknown);
  EXPECT_EQ(octree.At({40.1f, 3.1f, 0.1f}), OctreeFrontier::State::kUnknown);
  EXPECT_GT(octree.memory_bytes(), 0u);
  EXPECT_GT(octree.leaves(), 10u);
}

TEST(OctreeFrontier, TheProjectedMapsFrontierIsTheRimOfTheGroundSeen) {
  FrontierExplorerParams params;
  OctreeFrontier octree(params);
  // Ground over x in [-4, 4], |y| <= 4, and a wall 1.5 m high along x = 2.05, |y| <= 1.
  std::vector<Eigen::Vector3f> points;
  for (float x = -3.95f; x < 4; x += 0.1f) {
    for (float y = -3.95f; y < 4; y += 0.1f) points.emplace_back(x, y, 0.05f);
  }
  for (float y = -0.95f; y < 1; y += 0.1f) {
    for (float z = 0.15f; z < 1.5f; z += 0.1f) points.emplace_back(2.05f, y, z);
  }
  octree.Insert(points, {0, 0, 1.0f});
  octree.Project();
  EXPECT_EQ(octree.CellAt(-1.0f, 0.5f), OctreeFrontier::Cell::kFree);
  EXPECT_EQ(octree.CellAt(2.1f, 0.1f), OctreeFrontier::Cell::kObstacle);
  EXPECT_EQ(octree.CellAt(6.0f, 0.0f), OctreeFrontier::Cell::kUnknown);
  // The frontier: free cells on the square's rim, at the ground's height.
  const std::vector<Eigen::Vector3f> frontier = octree.FrontierCells();
  EXPECT_GT(frontier.size(), 40u);
  for (const Eigen::Vector3f& c : frontier) {
    EXPECT_GT(c.head<2>().cwiseAbs().maxCoeff(), 3.5f) << c.transpose();
    EXPECT_NEAR(c.z(), 0.2f, 0.21f);
    EXPECT_EQ(octree.CellAt(c.x(), c.y()), OctreeFrontier::Cell::kFree);
  }
  // The rim is one ring; the half of it with x < 0 is one arc.
  EXPECT_EQ(octree.Clusters(frontier).size(), 1u);
  std::vector<Eigen::Vector3f> west_cells = frontier;
  std::erase_if(west_cells, [](const Eigen::Vector3f& c) { return c.x() >= 0; });
  const std::vector<FrontierCluster> west = octree.Clusters(west_cells);
  ASSERT_EQ(west.size(), 1u);
  EXPECT_LT(west[0].centroid.x(), -1.0f);
  EXPECT_NEAR(west[0].size_m, static_cast<float>(west[0].cells) * params.resolution, 1e-4f);
  EXPECT_TRUE(octree.Clusters({}).empty());
}

PlanResult ExploreCorridor(ScanPlanner& planner, float x0) {
  const Eigen::Vector3f sensor(x0, 0, 1.2f);
  planner.Integrate(Corridor(), sensor, 0.0);
  return planner.Plan({x0, 0, 0}, 0.0, 1000.0);
}

PlannerParams FrontierParams() {
  PlannerParams params;
  params.rule = TargetRule::kFrontier;
  return params;
}

TEST(FrontierPlanner, FirstGoesToTheUnexploredSideAndNeverBackToAGivenUpGoal) {
  ScanPlanner planner(FrontierParams());
  const PlanResult r = ExploreCorridor(planner, 4.0f);
  ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
  const Site& target = r.sites[static_cast<std::size_t>(r.target)];
  EXPECT_EQ(SiteKindName(target.kind), "EX");
  EXPECT_LT(target.p.x(), -6.0f) << target.p.transpose();  // the open end, not the closed one
  EXPECT_GT(r.frontier_cells, 0u);
  EXPECT_GT(r.ms.octree, 0.0);
  // Given up, that goal's cluster is not chosen again.
  planner.Blacklist(target.p);
  const PlanResult next = ExploreCorridor(planner, 4.0f);
  if (next.target >= 0) {
    const Site& again = next.sites[static_cast<std::size_t>(next.target)];
    EXPECT_GT((again.p - target.p).head<2>().norm(), FrontierExplorerParams{}.blacklist_radius);
  }
}

}  // namespace
}  // namespace autoscan::planner

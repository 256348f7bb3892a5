// Algorithm 1 end to end on a synthetic scene: scans in, a path to a visit site out.

#include "autoscan/planner/scan_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "autoscan/planner/planner_error.h"
#include "synthetic_scenes.h"

namespace autoscan::planner {
namespace {

const test::WallScene& TheScene() {
  static const test::WallScene scene;
  return scene;
}

TEST(ScanPlanner, PlansAClearPathToASite) {
  ScanPlanner planner;
  const Eigen::Vector3f sensor(0, 0, 1.2f), robot(0, 0, 0);
  planner.Integrate(TheScene().Scan(sensor), sensor, 0.0);
  const PlanResult r = planner.Plan(robot, 0.0, 1000.0);
  ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
  ASSERT_FALSE(r.sites.empty());
  ASSERT_GE(r.target, 0);
  EXPECT_GT(r.area_ground, 1000u);
  EXPECT_GT(r.area_obstacles, 100u);
  EXPECT_LT((r.path.front() - robot).norm(), 1.0f);
  EXPECT_LT((r.path.back() - r.sites[static_cast<std::size_t>(r.target)].p).norm(), 1.0f);
  // 1 m from the wall all along.
  for (const Eigen::Vector3f& q : r.path) {
    const float dy = std::max(0.0f, std::abs(q.y()) - 4.0f);
    EXPECT_GE(std::hypot(q.x() - 6.0f, dy), 0.95f) << q.transpose();
  }
  EXPECT_NEAR(r.length, PolylineLength(r.path), 1e-3);
  std::printf(
      "plan: %zu sites, target %d (%s), %.1f m%s; ms ground %.1f distance %.1f medial %.1f "
      "observability %.1f sites %.1f geodesic %.1f tour %.1f fractal %.1f refinement %.1f "
      "total %.1f\n",
      r.sites.size(), r.target, r.reason.c_str(), r.length, r.refined ? " refined" : "",
      r.ms.ground, r.ms.distance, r.ms.medial, r.ms.observability, r.ms.sites, r.ms.geodesic,
      r.ms.tour, r.ms.fractal, r.ms.refinement, r.ms.total);
  for (const double ms : {r.ms.ground, r.ms.distance, r.ms.medial, r.ms.observability, r.ms.sites,
                          r.ms.tour, r.ms.geodesic, r.ms.fractal, r.ms.refinement})
    EXPECT_GE(ms, 0.0);
  EXPECT_GE(r.ms.total, r.ms.observability);
  // The parts of the ground stage and of the path graph's build lie within their stages.
  double ground_parts = 0, graph_parts = 0;
  for (const double ms : r.parts.ground) {
    EXPECT_GE(ms, 0.0);
    ground_parts += ms;
  }
  for (const double ms : r.parts.graph) {
    EXPECT_GE(ms, 0.0);
    graph_parts += ms;
  }
  EXPECT_GT(ground_parts, 0.0);
  EXPECT_GT(graph_parts, 0.0);
  EXPECT_LE(ground_parts, r.ms.ground + 1e-6);
  EXPECT_LE(graph_parts, r.ms.geodesic + 1e-6);
  // Confidence is 1 - tau where the field was computed.
  const std::vector<float> confidence = planner.Confidence();
  ASSERT_EQ(confidence.size(), planner.map().size());
  int computed = 0;
  for (std::size_t i = 0; i < confidence.size(); ++i) {
    EXPECT_GE(confidence[i], 0.0f);
    EXPECT_LE(confidence[i], 1.0f);
    computed += confidence[i] < 1.0f;
  }
  EXPECT_GT(computed, 1000);
}

// The same scans give the same plan, bit for bit, on one thread (every stage in turn) or
// several (the hulls, the box counting and the path graph beside the field).
// Ground the robot cannot drive: the planner labels it an obstacle and its path keeps off it
// (docs/planner.md#steps-and-drop-offs). Ground every 0.1 m over x in [-2, 15], y in [-6, 6],
// the robot at the near end, a change at x = 4.
struct DriveScene {
  std::vector<Eigen::Vector3f> points;
  template <class Height>
  explicit DriveScene(Height height) {
    for (float x = -2; x <= 15; x += 0.1f) {
      for (float y = -6; y <= 6; y += 0.1f) {
        const float z = height(x, y);
        if (std::isfinite(z)) points.emplace_back(x, y, z);
      }
    }
  }
  // One scan from 0.77 m above `robot` (15 m range), then a plan.
  PlanResult PlanFrom(ScanPlanner& planner, const Eigen::Vector3f& robot) const {
    const Eigen::Vector3f sensor = robot + Eigen::Vector3f(0, 0, 0.77f);
    std::vector<Eigen::Vector3f> seen;
    for (const auto& p : points) {
      if ((p - sensor).norm() <= 15.0f) seen.push_back(p);
    }
    planner.Integrate(seen, sensor, 0.0);
    return planner.Plan(robot, 0.0, 1000.0);
  }
};

// Map points inside the box [lo, hi] the ground split labelled, and of those how many ground.
std::pair<int, int> Labels(const ScanPlanner& planner, const Eigen::Vector3f& lo,
                           const Eigen::Vector3f& hi) {
  int labelled = 0, ground = 0;
  for (const MapPoint& m : planner.map().points()) {
    if (!m.labelled || (m.p.array() < lo.array()).any() || (m.p.array() > hi.array()).any()) {
      continue;
    }
    ++labelled;
    ground += m.ground;
  }
  return {labelled, ground};
}

TEST(ScanPlanner, DoesNotTryToClimbAKerb) {
  // A 15 cm kerb at x = 4 (the Husky climbs 8 cm): its edge is an obstacle, the path stays 1 m
  // off it; a 5 cm one is ground, driven over.
  const DriveScene kerb([](float x, float) { return x > 4.0f ? 0.15f : 0.0f; });
  ScanPlanner high;
  for (const Eigen::Vector3f& q : kerb.PlanFrom(high, {0, 0, 0}).path) {
    EXPECT_LT(q.x(), 3.4f) << q.transpose();
  }
  const auto [edge, edge_ground] = Labels(high, {3.85f, -4, -1}, {4.15f, 4, 1});
  EXPECT_GT(edge, 100);
  EXPECT_LT(edge_ground, edge / 4);
  const DriveScene low([](float x, float) { return x > 4.0f ? 0.05f : 0.0f; });
  ScanPlanner over;
  EXPECT_EQ(low.PlanFrom(over, {0, 0, 0}).status, PlanStatus::kPath);
  const auto [low_edge, low_ground] = Labels(over, {3.85f, -4, -1}, {4.15f, 4, 1});
  EXPECT_EQ(low_ground, low_edge);
}

TEST(ScanPlanner, KeepsOffARootRingAroundATrunk) {
  // A ring of roots 13 cm high, 20 cm wide, 1.5 m from a trunk at (5, 0), points on the trunk.
  DriveScene roots([](float x, float y) {
    const float r = std::hypot(x - 5.0f, y);
    return std::abs(r - 1.5f) < 0.1f ? 0.13f : 0.0f;
  });
  for (float a = 0; a < 6.3f; a += 0.1f) {
    for (float z = 0.1f; z < 3.0f; z += 0.1f) {
      roots.points.emplace_back(5.0f + 0.3f * std::cos(a), 0.3f * std::sin(a), z);
    }
  }
  ScanPlanner planner;
  const PlanResult r = roots.PlanFrom(planner, {0, 0, 0});
  ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
  for (const Eigen::Vector3f& q : r.path) {
    EXPECT_GT(std::abs(std::hypot(q.x() - 5.0f, q.y()) - 1.5f), 0.9f) << q.transpose();
  }
  // The ring's near side, in front of the robot: root tops are obstacles.
  const auto [top, top_ground] = Labels(planner, {3.4f, -0.5f, 0.1f}, {3.6f, 0.5f, 0.2f});
  EXPECT_GT(top, 5);
  EXPECT_EQ(top_ground, 0);
}

TEST(ScanPlanner, PlansAlongACliffEdgeButNeverOverIt) {
  // A 2.5 m drop at x = 4 whose face and foot are hidden from above: the lower ground, at
  // z = -2.5, is seen from 6 m out. The path stays half a Husky length back from the rim.
  const DriveScene cliff([](float x, float) {
    if (x <= 4.0f) return 0.0f;
    return x < 10.0f ? std::numeric_limits<float>::quiet_NaN() : -2.5f;
  });
  for (const Eigen::Vector3f& robot : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(2.5f, -5, 0)}) {
    ScanPlanner planner;
    const PlanResult r = cliff.PlanFrom(planner, robot);
    ASSERT_FALSE(r.path.empty()) << r.reason;
    for (const Eigen::Vector3f& q : r.path) {
      EXPECT_LT(q.x(), 4.0f - 0.49f) << q.transpose();
      EXPECT_GT(q.z(), -0.5f) << q.transpose();
    }
  }
}

// The envelope's split runs on one map voxel per split cell and the cell's other voxels take
// its split (docs/planner.md#ground-split); the steps stay voxel by voxel. Along a 15 cm kerb the
// split cells of 0.2 m give the envelope about a quarter of the voxels, the labels agree with
// the split voxel by voxel (split-voxel 0) on all but a few voxels, and 3 threads give the same
// labels as 1.
TEST(ScanPlanner, TheEnvelopeSplitsOneVoxelPerSplitCell) {
  const DriveScene kerb([](float x, float) { return x > 4.0f ? 0.15f : 0.0f; });
  const auto plan = [&](float split_voxel, PlanResult& r, int threads = 1) {
    PlannerParams params;
    params.split_voxel = split_voxel;
    params.threads = threads;
    auto planner = std::make_unique<ScanPlanner>(params);
    r = kerb.PlanFrom(*planner, {0, 0, 0});
    return planner;
  };
  PlanResult by_cell, by_voxel, by_cell_threads;
  const auto cells = plan(0.2f, by_cell), voxels = plan(0.0f, by_voxel);
  const auto cells_threads = plan(0.2f, by_cell_threads, 3);
  EXPECT_GT(by_cell.split_voxels, 10000u);
  EXPECT_EQ(by_cell.split_voxels, by_voxel.split_voxels);
  EXPECT_EQ(by_voxel.split_points, by_voxel.split_voxels);
  EXPECT_LT(by_cell.split_points, by_cell.split_voxels / 3);
  EXPECT_GT(by_cell.split_points, by_cell.split_voxels / 6);
  const std::vector<MapPoint>& a = cells->map().points();
  const std::vector<MapPoint>& b = voxels->map().points();
  ASSERT_EQ(a.size(), b.size());
  std::size_t labelled = 0, differ = 0, kerb_edge = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].labelled, b[i].labelled);
    labelled += a[i].labelled;
    differ += a[i].labelled && a[i].ground != b[i].ground;
    kerb_edge += a[i].labelled && !a[i].ground && std::abs(a[i].p.x() - 4.0f) < 0.15f;
  }
  EXPECT_EQ(labelled, by_cell.split_voxels);
  // The same labels whatever the planner's threads.
  const std::vector<MapPoint>& c = cells_threads->map().points();
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(c[i].labelled, a[i].labelled);
    ASSERT_EQ(c[i].ground, a[i].ground) << i;
  }
  EXPECT_EQ(by_cell_threads.split_points, by_cell.split_points);
  EXPECT_LT(differ, labelled / 100) << differ << " of " << labelled;
  EXPECT_GT(kerb_edge, 100u);  // the step found voxel by voxel
}

TEST(ScanPlanner, SameInputsGiveTheSamePlanWhateverTheThreads) {
  auto run = [](int threads) {
    PlannerParams params;
    params.threads = threads;
    ScanPlanner planner(params);
    std::vector<PlanResult> plans;
    for (const float x : {0.0f, 2.0f, 4.0f}) {
      const Eigen::Vector3f sensor(x, 1.0f, 1.2f);
      planner.Integrate(TheScene().Scan(sensor), sensor, x * 4.0);
      plans.push_back(planner.Plan({x, 1.0f, 0.0f}, x * 4.0, 1000.0));
    }
    return plans;
  };
  const std::vector<PlanResult> one = run(1);
  for (const int threads : {1, 2, 3}) {
    const std::vector<PlanResult> other = run(threads);
    ASSERT_EQ(other.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      ASSERT_EQ(one[k].status, PlanStatus::kPath) << k;
      EXPECT_EQ(other[k].status, one[k].status) << threads << " threads, cycle " << k;
      EXPECT_EQ(other[k].path, one[k].path) << threads << " threads, cycle " << k;
      EXPECT_EQ(other[k].shortest, one[k].shortest) << threads << " threads, cycle " << k;
      EXPECT_EQ(other[k].target, one[k].target) << threads << " threads, cycle " << k;
      ASSERT_EQ(other[k].sites.size(), one[k].sites.size()) << threads << " threads, cycle " << k;
      for (std::size_t s = 0; s < one[k].sites.size(); ++s) {
        EXPECT_EQ(other[k].sites[s].p, one[k].sites[s].p);
        EXPECT_EQ(other[k].sites[s].frontier, one[k].sites[s].frontier);
      }
    }
  }
}

TEST(ScanPlanner, BudgetAndEmptyMapEndTheRun) {
  ScanPlanner planner;
  const Eigen::Vector3f sensor(0, 0, 1.2f);
  planner.Integrate(TheScene().Scan(sensor), sensor, 0.0);
  const PlanResult r = planner.Plan({0, 0, 0}, 0.0, 0.5);
  EXPECT_EQ(r.status, PlanStatus::kDoneBudget) << r.reason;
  EXPECT_NE(r.reason.find("remaining budget"), std::string::npos);
  ScanPlanner empty;
  const PlanResult none = empty.Plan({0, 0, 0}, 0.0, 100.0);
  EXPECT_EQ(none.status, PlanStatus::kDoneNoSites);
  EXPECT_STREQ(PlanStatusName(none.status), "done: no sites left");
  EXPECT_THROW(empty.Plan({NAN, 0, 0}, 0.0, 1.0), PlannerInputError);
  EXPECT_THROW(empty.Integrate({}, {0, 0, NAN}, 0.0), PlannerInputError);
  PlannerParams bad;
  bad.planning_voxel = 0.0f;
  EXPECT_THROW(ScanPlanner{bad}, PlannerInputError);
}

// One scan from 1.2 m above the origin, one plan from the origin.
PlanResult PlanOnce(const PlannerParams& params) {
  const Eigen::Vector3f sensor(0, 0, 1.2f);
  ScanPlanner planner(params);
  planner.Integrate(TheScene().Scan(sensor), sensor, 0.0);
  return planner.Plan({0, 0, 0}, 0.0, 1000.0);
}

// With smooth_paths off the plan drives the graph's polyline as found (the paper's paths): the
// same target, more vertices and no shorter; no rounding unless the refinement pulled it.
TEST(ScanPlanner, SmoothPathsOffKeepsTheGraphsPolyline) {
  const PlanResult smooth = PlanOnce(PlannerParams{});
  PlannerParams off;
  off.smooth_paths = false;
  const PlanResult paper = PlanOnce(off);
  ASSERT_EQ(smooth.status, PlanStatus::kPath) << smooth.reason;
  ASSERT_EQ(paper.status, PlanStatus::kPath) << paper.reason;
  EXPECT_EQ(paper.target, smooth.target);
  EXPECT_GT(paper.shortest.size(), smooth.shortest.size() + 2);
  EXPECT_GE(PolylineLength(paper.shortest), PolylineLength(smooth.shortest) - 1e-4);
  EXPECT_EQ(paper.shortest.front(), smooth.shortest.front());
  EXPECT_EQ(paper.shortest.back(), smooth.shortest.back());
  EXPECT_FALSE(paper.smoothed);
  if (!paper.refined) {
    EXPECT_EQ(paper.path, paper.shortest);
  }
}

// The region x in [-10, 5], |y| <= 10 lies within the sensor's 15 m from the origin and in front
// of the wall: one scan sees all of it, so no site has unscanned ground near it.
TEST(ScanPlanner, SitesRetireOnceTheirGroundIsScanned) {
  PlannerParams params;
  params.region = {{-10, -10}, {5, -10}, {5, 10}, {-10, 10}};
  const PlanResult r = PlanOnce(params);
  EXPECT_EQ(r.status, PlanStatus::kDoneNoSites) << r.reason;
  EXPECT_EQ(r.frontier_cells, 0u);
  // The paper's rule alone (tau >= min_tau) keeps sites there.
  params.frontier.min_cells = 0;
  const PlanResult p = PlanOnce(params);
  EXPECT_EQ(p.status, PlanStatus::kPath) << p.reason;
  EXPECT_FALSE(p.sites.empty());
}

// The same region seen from the origin, but with the frontier's range cut to 8 m: the ground
// farther out, seen only from 8-15 m, does not count as seen, so its rim is frontier and sites
// stay; a range of 0 (the default) counts every return.
TEST(ScanPlanner, GroundSeenOnlyFromBeyondTheFrontierRangeStaysFrontier) {
  PlannerParams params;
  params.region = {{-10, -10}, {5, -10}, {5, 10}, {-10, 10}};
  params.frontier.range = 8.0f;
  const PlanResult near = PlanOnce(params);
  EXPECT_EQ(near.status, PlanStatus::kPath) << near.reason;
  EXPECT_GT(near.frontier_cells, 50u);
  for (const Site& s : near.sites) {
    if (s.kind != SiteKind::kFrontier) continue;
    EXPECT_LT(s.p.head<2>().norm(), 8.5f) << s.p.transpose();
  }
  params.frontier.range = 0.0f;
  EXPECT_EQ(PlanOnce(params).status, PlanStatus::kDoneNoSites);
}

// A plan from the origin, then a scan and a plan from 2 m on: how many of the first plan's field
// sites within sigma of the second position the second plan still has, each where it was, with
// its tau of the new field (at least min_tau) and no fresh site within nms_radius of it.
int SitesKeptDrivingOn(const PlannerParams& params) {
  ScanPlanner planner(params);
  const auto plan_from = [&](const Eigen::Vector3f& robot, double t) {
    const Eigen::Vector3f sensor = robot + Eigen::Vector3f(0, 0, 1.2f);
    planner.Integrate(TheScene().Scan(sensor), sensor, t);
    return planner.Plan(robot, t, 1000.0);
  };
  const PlanResult first = plan_from({0, 0, 0}, 0.0);
  const Eigen::Vector3f robot(-2, 0, 0);
  const PlanResult second = plan_from(robot, 1.0);
  EXPECT_EQ(second.status, PlanStatus::kPath) << second.reason;
  const auto field_site = [](const Site& s) { return s.kind != SiteKind::kFrontier; };
  const auto find = [](const std::vector<Site>& sites, const Eigen::Vector3f& p) {
    return std::find_if(sites.begin(), sites.end(), [&](const Site& s) { return s.p == p; });
  };
  int kept_in_area = 0, reevaluated = 0;
  for (const Site& s : first.sites) {
    const auto now = find(second.sites, s.p);
    if (!field_site(s) || now == second.sites.end()) continue;  // or retired
    if ((s.p - robot).head<2>().norm() > params.guidance.sigma) continue;
    ++kept_in_area;
    reevaluated += now->tau != s.tau;
    EXPECT_GE(now->tau, params.sites.min_tau);
    for (const Site& t : second.sites) {
      if (field_site(t) && find(first.sites, t.p) == first.sites.end()) {
        EXPECT_GE((t.p - s.p).norm(), params.sites.nms_radius)
            << "a fresh site at " << t.p.transpose() << " beside " << s.p.transpose();
      }
    }
  }
  EXPECT_EQ(reevaluated > 0, kept_in_area > 0);
  return kept_in_area;
}

// Algorithm 1's active set (Sec. IV-C): a site within the planning area is re-evaluated on the
// fresh field, and removed once its tau falls below min_tau, instead of making way for the fresh
// field's maxima, which move with the robot (a target that moved with them had the robot turning
// back and forth between the two ends of a loop).
TEST(ScanPlanner, SitesStayWhereTheyWereAsTheRobotDrivesOn) {
  PlannerParams params;
  const int kept = SitesKeptDrivingOn(params);
  EXPECT_GE(kept, 3);
  // A higher min_tau retires more of them (the frontier rule still proposes fresh sites of any
  // tau).
  params.sites.min_tau = 0.95f;
  EXPECT_LT(SitesKeptDrivingOn(params), kept);
}

// Guidance sites lie within sigma = 12 m of the robot; with a 2 m reward radius none of them
// reaches the rim of what the 15 m sensor saw, which gets frontier sites of its own, on scanned
// ground.
TEST(ScanPlanner, FrontierFarFromEveryGuidanceSiteGetsItsOwnSite) {
  PlannerParams params;
  params.frontier.reward_radius = 2.0f;
  params.frontier.min_cells = 1;
  const PlanResult r = PlanOnce(params);
  ASSERT_EQ(r.status, PlanStatus::kPath) << r.reason;
  EXPECT_GT(r.frontier_cells, 100u);
  int frontier_sites = 0;
  for (const Site& s : r.sites) {
    EXPECT_GE(s.frontier, params.frontier.min_cells);
    if (s.kind != SiteKind::kFrontier) {
      EXPECT_LE(s.p.head<2>().norm(), 12.0f + 1e-3f);
      continue;
    }
    ++frontier_sites;
    EXPECT_STREQ(SiteKindName(s.kind).c_str(), "FR");
    // Beside unscanned ground: at the rim of the 15 m disc, or the wall's shadow.
    const bool rim = s.p.head<2>().norm() > 13.0f && s.p.head<2>().norm() < 15.5f;
    const bool shadow = s.p.x() > 6.0f && std::abs(s.p.y()) < 8.0f;
    EXPECT_TRUE(rim || shadow) << s.p.transpose();
    EXPECT_NEAR(s.p.z(), 0.0f, 1e-4f);
  }
  EXPECT_GE(frontier_sites, 20);  // the rim is 94 m long, one site per 4 m of it at most
}

}  // namespace
}  // namespace autoscan::planner

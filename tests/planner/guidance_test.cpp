// The guidance field (Eq. 2-6) and visit sites (Eq. 7) on scenes whose answers are known.

#include "autoscan/planner/guidance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "autoscan/core/thread_pool.h"
#include "autoscan/planner/planner_error.h"
#include "synthetic_scenes.h"

namespace autoscan::planner {
namespace {

TEST(Guidance, ExplorabilityFollowsEquationsTwoToFour) {
  const std::vector<Eigen::Vector3f> ground = {{0, 0, 0}, {12, 0, 0}, {0, 3, 0}, {-30, 0, 0}};
  const std::vector<Eigen::Vector3f> obstacles = {{0, 6, 0}};
  GuidanceField f;
  ComputeExplorability(ground, obstacles, {0, 0, 0}, {}, f);
  EXPECT_FLOAT_EQ(f.phi_d[0], 0.0f);
  EXPECT_NEAR(f.phi_d[1], 1.0f - std::exp(-1.0f), 1e-6f);  // at sigma = 12 m
  EXPECT_NEAR(f.phi_m[2], 3.0f / 12.0f, 1e-6f);            // 3 m from the obstacle
  EXPECT_FLOAT_EQ(f.phi_m[3], 1.0f);                       // farther than sigma: capped
  for (std::size_t i = 0; i < ground.size(); ++i)
    EXPECT_NEAR(f.phi[i], 0.5f * f.phi_d[i] + 0.5f * f.phi_m[i], 1e-6f);
  ComputeExplorability(ground, {}, {0, 0, 0}, {}, f);
  EXPECT_FLOAT_EQ(f.phi_m[2], 1.0f);  // no obstacles: open everywhere
}

// phi_m on a cloud of many ground and obstacle points: each point's nearest obstacle by brute
// force (the tree's float metric, summed axis by axis), whatever order the points are searched in.
TEST(Guidance, TheMedialTermTakesEachPointsNearestObstacle) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-20.0f, 20.0f);
  std::vector<Eigen::Vector3f> ground(3000), obstacles(800);
  for (Eigen::Vector3f& g : ground) g = {2.0f * u(rng), u(rng), 0.05f * u(rng)};
  for (Eigen::Vector3f& o : obstacles) o = {0.5f * u(rng), u(rng), 0.1f * std::abs(u(rng))};
  const float sigma = 12.0f;
  const std::vector<float> phi_m = MedialTerm(ground, obstacles, sigma);
  int capped = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    float least = std::numeric_limits<float>::infinity();
    for (const Eigen::Vector3f& o : obstacles) {
      float d2 = 0.0f;
      for (int a = 0; a < 3; ++a) d2 += (ground[i][a] - o[a]) * (ground[i][a] - o[a]);
      least = std::min(least, d2);
    }
    EXPECT_EQ(phi_m[i], std::min(1.0f, std::sqrt(least) / sigma)) << i;
    capped += phi_m[i] == 1.0f;
  }
  EXPECT_TRUE(MedialTerm({}, obstacles, sigma).empty());
  EXPECT_GT(capped, 0);  // some ground lies farther than sigma from every obstacle
  EXPECT_LT(capped, 1500);
}

// A wall at x = 5 (|y| <= 3): first seen from the origin, then from (8, 6), which looks behind it.
TEST(Guidance, ObservabilityMarksWhatIsNewlySeen) {
  const std::vector<Eigen::Vector3f> ground = test::FlatGrid(12.0f, 0.25f);
  std::vector<Eigen::Vector3f> wall;
  for (float y = -3; y <= 3; y += 0.1f)
    for (float z = 0.05f; z <= 2.5f; z += 0.1f) wall.emplace_back(5.0f, y, z);
  GuidanceField f;
  ComputeObservability(ground, wall, {8, 6, 1.8f}, {{0, 0, 1.8f}}, {}, f);
  double behind = 0, behind_n = 0, front = 0, front_n = 0;
  for (std::size_t i = 0; i < ground.size(); ++i) {
    const Eigen::Vector3f& p = ground[i];
    if (p.x() > 6.5f && p.x() < 9.0f && std::abs(p.y()) < 2.0f) {  // the old shadow, now in view
      behind += f.rho[i];
      ++behind_n;
    }
    if (p.x() < 3.0f && p.norm() < 8.0f) {  // seen from both
      front += f.rho[i];
      ++front_n;
    }
  }
  EXPECT_GT(behind / behind_n, 0.5) << "the uncovered shadow is mostly new";
  EXPECT_LT(front / front_n, 0.1) << "what was seen before is not";
  // The hulls on several threads, and a second past viewpoint: rho the same, bit for bit.
  for (const int threads : {1, 2, 3}) {
    GuidanceField a, b;
    core::ThreadPool pool(threads);
    ComputeObservability(ground, wall, {8, 6, 1.8f}, {{0, 0, 1.8f}, {-4, 2, 1.8f}}, {}, a);
    ComputeObservability(ground, wall, {8, 6, 1.8f}, {{0, 0, 1.8f}, {-4, 2, 1.8f}}, {}, b, &pool);
    EXPECT_EQ(a.rho, b.rho) << threads;
    double fewer = 0;
    for (std::size_t i = 0; i < ground.size(); ++i) fewer += f.rho[i] - a.rho[i];
    EXPECT_GE(fewer, 0.0) << "a further past viewpoint can only take away new points";
  }
  // With no past viewpoint, whatever is visible is new.
  ComputeObservability(ground, wall, {0, 0, 1.8f}, {}, {}, f);
  double seen = 0;
  for (const float r : f.rho) seen += r;
  EXPECT_GT(seen / ground.size(), 0.8);
}

TEST(Guidance, TauBlendsPhiAndSmoothedRho) {
  const std::vector<Eigen::Vector3f> ground = test::FlatGrid(5.0f, 0.5f);
  GuidanceField f;
  f.phi.assign(ground.size(), 0.4f);
  f.rho.assign(ground.size(), 0.0f);
  for (std::size_t i = 0; i < ground.size(); ++i) f.rho[i] = ground[i].x() > 0 ? 1.0f : 0.0f;
  ComputeTau(ground, {}, f);
  for (std::size_t i = 0; i < ground.size(); ++i) {
    EXPECT_GE(f.rho_smooth[i], 0.0f);
    EXPECT_LE(f.rho_smooth[i], 1.0f);
    EXPECT_NEAR(f.tau[i], 0.7f * 0.4f + 0.3f * f.rho_smooth[i], 1e-6f);
    if (ground[i].x() > 3) {
      EXPECT_GT(f.rho_smooth[i], 0.99f);
    } else if (ground[i].x() < -3) {
      EXPECT_LT(f.rho_smooth[i], 0.01f);
    } else if (std::abs(ground[i].x()) < 0.3f) {
      EXPECT_NEAR(f.rho_smooth[i], 0.5f, 0.25f);  // the edge blurs
    }
  }
}

TEST(Sites, NonMaximumSuppressionKeepsPeaksFartherThanTheRadius) {
  const std::vector<Eigen::Vector3f> ground = test::FlatGrid(15.0f, 0.5f);
  GuidanceField f;
  const Eigen::Vector3f a(-8, 0, 0), b(8, 0, 0), c(-8, 3, 0);  // c is within 6 m of a
  for (const Eigen::Vector3f& p : ground) {
    const float peak = std::max({0.9f * std::exp(-(p - a).squaredNorm() / 4),
                                 0.8f * std::exp(-(p - b).squaredNorm() / 4),
                                 0.85f * std::exp(-(p - c).squaredNorm() / 4)});
    f.tau.push_back(peak);
    f.phi_m.push_back(p.x() > 0 ? 0.9f : 0.2f);
    f.rho_smooth.push_back(0.0f);
  }
  const std::vector<Site> sites = ExtractSites(ground, f);
  ASSERT_EQ(sites.size(), 2u);
  EXPECT_EQ(sites[0].p, a);  // highest first
  EXPECT_EQ(sites[1].p, b);
  EXPECT_EQ(sites[0].kind, SiteKind::kBranchEntry);
  EXPECT_EQ(sites[1].kind, SiteKind::kOpenArea);  // phi_m > 0.8
  EXPECT_EQ(sites[0].neighbours, std::vector<std::size_t>{1});
  EXPECT_EQ(SiteKindName(sites[1].kind), "OA");
  // Below min_tau there are no sites at all.
  for (float& t : f.tau) t *= 0.3f;
  EXPECT_TRUE(ExtractSites(ground, f).empty());
}

// Points 10 m apart (none suppresses another), taus with ties, zeros of both signs and a
// negative one: the sites come by tau, highest first, equal taus in point order (a stable sort).
TEST(Sites, SitesComeByTauHighestFirstAndEqualOnesInPointOrder) {
  const std::vector<float> tau = {0.5f, 0.9f, 0.5f, 0.0f, -0.0f, 0.9f, 0.25f, -0.2f, 0.0f, 0.5f};
  std::vector<Eigen::Vector3f> ground;
  GuidanceField f;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    ground.emplace_back(10.0f * static_cast<float>(i), 0.0f, 0.0f);
    f.tau.push_back(tau[i]);
    f.phi_m.push_back(0.5f);
    f.rho_smooth.push_back(0.0f);
  }
  std::vector<std::size_t> expected(tau.size());
  std::iota(expected.begin(), expected.end(), std::size_t{0});
  std::stable_sort(expected.begin(), expected.end(),
                   [&](std::size_t a, std::size_t b) { return tau[a] > tau[b]; });
  expected.pop_back();  // below min_tau: the negative one
  const std::vector<Site> sites = ExtractSites(ground, f, {.min_tau = 0.0f});
  std::vector<std::size_t> got;
  for (const Site& s : sites) got.push_back(s.point);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(got.front(), 1u);
  EXPECT_EQ(got[3], 2u);  // the second 0.5, after the first
}

TEST(Guidance, BadInputIsRejected) {
  GuidanceField f;
  EXPECT_THROW(ComputeExplorability({{0, 0, 0}}, {}, {NAN, 0, 0}, {}, f), PlannerInputError);
  GuidanceParams heavy;
  heavy.omega = 2.0f;
  EXPECT_THROW(ComputeExplorability({{0, 0, 0}}, {}, {0, 0, 0}, heavy, f), PlannerInputError);
  EXPECT_THROW(ComputeExplorability({{0, NAN, 0}}, {}, {0, 0, 0}, {}, f), PlannerInputError);
  EXPECT_THROW(ComputeTau({{0, 0, 0}}, {}, f), PlannerInputError);  // no rho yet
  EXPECT_THROW(ExtractSites({{0, 0, 0}}, f), PlannerInputError);
  const GuidanceField empty = ComputeGuidance({}, {}, {0, 0, 0}, {0, 0, 1}, {});
  EXPECT_TRUE(empty.tau.empty());
}

}  // namespace
}  // namespace autoscan::planner

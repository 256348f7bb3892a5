// The tour solver against brute force on random instances.

#include "autoscan/planner/tour.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

Eigen::MatrixXd RandomCosts(int n, std::mt19937& rng, bool symmetric) {
  std::uniform_real_distribution<double> u(0.0, 10.0);
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) c(i, j) = i == j ? 0.0 : u(rng);
  }
  if (symmetric) c = (0.5 * (c + c.transpose())).eval();
  return c;
}

// Planar points: costs that obey the triangle inequality, as geodesic lengths do.
Eigen::MatrixXd EuclideanCosts(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 50.0);
  std::vector<Eigen::Vector2d> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c(i, j) = (p[i] - p[j]).norm();
  return c;
}

double BruteForce(const TourProblem& p) {
  const int n = static_cast<int>(p.cost.rows());
  const bool closed = p.end && *p.end == p.start;
  std::vector<int> rest;
  for (int i = 0; i < n; ++i)
    if (i != p.start) rest.push_back(i);
  double best = 1e300;
  do {
    if (p.end && !closed && !rest.empty() && rest.back() != *p.end) continue;
    std::vector<int> order = {p.start};
    order.insert(order.end(), rest.begin(), rest.end());
    best = std::min(best, TourCost(p.cost, order, closed));
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

void ExpectValid(const Tour& t, const TourProblem& p) {
  const int n = static_cast<int>(p.cost.rows());
  ASSERT_EQ(static_cast<int>(t.order.size()), n);
  EXPECT_EQ(t.order.front(), p.start);
  if (p.end && *p.end != p.start) {
    EXPECT_EQ(t.order.back(), *p.end);
  }
  std::vector<int> sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(sorted, all);
  EXPECT_NEAR(t.cost, TourCost(p.cost, t.order, p.end && *p.end == p.start), 1e-9);
}

TEST(Tour, ExactMatchesBruteForceOpenClosedAndFixedEnd) {
  std::mt19937 rng(11);
  int instances = 0;
  for (int n = 1; n <= 9; ++n) {
    for (int trial = 0; trial < 12; ++trial) {
      TourProblem p;
      p.cost = RandomCosts(n, rng, trial % 2 == 0);
      p.start = static_cast<int>(rng() % n);
      const int mode = trial % 3;
      if (mode == 1) p.end = p.start;
      if (mode == 2) p.end = static_cast<int>(rng() % n);
      const Tour t = SolveTour(p);
      ExpectValid(t, p);
      EXPECT_TRUE(t.optimal);
      EXPECT_NEAR(t.cost, BruteForce(p), 1e-9) << "n " << n << " trial " << trial;
      ++instances;
    }
  }
  EXPECT_EQ(instances, 108);
}

TEST(Tour, TheRobotAndThirteenSitesAreSolvedExactly) {
  std::mt19937 rng(3);
  TourProblem p;
  p.cost = EuclideanCosts(14, rng);
  const Tour t = SolveTour(p);
  ExpectValid(t, p);
  EXPECT_TRUE(t.optimal);
  // Any other order costs at least as much: spot-check against random permutations.
  std::vector<int> order = t.order;
  for (int k = 0; k < 2000; ++k) {
    std::shuffle(order.begin() + 1, order.end(), rng);
    EXPECT_GE(TourCost(p.cost, order, false), t.cost - 1e-9);
  }
}

TEST(Tour, HeuristicIsCloseToOptimalWhereExactIsKnown) {
  std::mt19937 rng(5);
  double ratio_sum = 0.0;
  const int trials = 30;
  for (int trial = 0; trial < trials; ++trial) {
    TourProblem p;
    p.cost = EuclideanCosts(10, rng);
    if (trial % 2) p.end = p.start;
    const Tour exact = SolveTour(p);
    const Tour heuristic = SolveTour(p, {.exact_max_nodes = 0});
    ExpectValid(heuristic, p);
    EXPECT_FALSE(heuristic.optimal);
    EXPECT_GE(heuristic.cost, exact.cost - 1e-9);
    ratio_sum += heuristic.cost / exact.cost;
  }
  EXPECT_LT(ratio_sum / trials, 1.05);  // within 5 % on average
}

TEST(Tour, HeuristicHandlesLargeInstancesAndIsDeterministic) {
  std::mt19937 rng(9);
  TourProblem p;
  p.cost = EuclideanCosts(60, rng);
  p.end = 7;
  const Tour a = SolveTour(p), b = SolveTour(p);
  ExpectValid(a, p);
  EXPECT_EQ(a.order, b.order);
  // Better than the nearest-neighbour start it improved on: 2-opt removes crossings, so it beats
  // the plain visiting order by a wide margin on random points.
  std::vector<int> identity(60);
  std::iota(identity.begin(), identity.end(), 0);
  std::swap(identity[7], identity.back());
  EXPECT_LT(a.cost, 0.5 * TourCost(p.cost, identity, false));
}

// The least cost of moving a run of 1 to 3 nodes of seq elsewhere (the first node, and the last
// when `last_fixed`, staying put), tried one by one and summed in full.
double BestRunMove(const Eigen::MatrixXd& cost, const std::vector<int>& seq, bool last_fixed) {
  const int size = static_cast<int>(seq.size());
  const int hi = size - (last_fixed ? 2 : 1);
  double best = std::numeric_limits<double>::infinity();
  for (int len = 1; len <= 3; ++len) {
    for (int i = 1; i + len - 1 <= hi; ++i) {
      std::vector<int> rest(seq.begin(), seq.begin() + i);
      rest.insert(rest.end(), seq.begin() + i + len, seq.end());
      for (int at = 1; at <= static_cast<int>(rest.size()) - (last_fixed ? 1 : 0); ++at) {
        std::vector<int> moved(rest.begin(), rest.begin() + at);
        moved.insert(moved.end(), seq.begin() + i, seq.begin() + i + len);
        moved.insert(moved.end(), rest.begin() + at, rest.end());
        best = std::min(best, TourCost(cost, moved, false));
      }
    }
  }
  return best;
}

TEST(Tour, HeuristicStopsWhereNoRunMoveImproves) {
  // Whole-number costs tie often, so many moves change the cost by nothing at all: the
  // heuristic's quick test of a move must still find every move that improves.
  std::mt19937 rng(21);
  std::uniform_int_distribution<int> whole(1, 9);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 20 + trial;
    TourProblem p;
    p.cost = trial % 2 == 0 ? RandomCosts(n, rng, false) : Eigen::MatrixXd(n, n);
    if (trial % 2 == 1) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) p.cost(i, j) = i == j ? 0.0 : whole(rng);
    }
    if (trial % 3 == 1) p.end = p.start;
    if (trial % 3 == 2) p.end = n - 1;
    const Tour t = SolveTour(p, {.exact_max_nodes = 0, .max_passes = 100000, .time_limit_s = 1e6});
    ExpectValid(t, p);
    ASSERT_FALSE(t.time_capped);
    const bool closed = p.end && *p.end == p.start;
    std::vector<int> seq = t.order;
    if (closed) seq.push_back(p.start);
    const double now = TourCost(p.cost, seq, false);
    EXPECT_GE(BestRunMove(p.cost, seq, p.end.has_value()), now - 1e-12) << "trial " << trial;
  }
}

TEST(Tour, AHeuristicTheTimeLimitStopsSaysSo) {
  std::mt19937 rng(9);
  TourProblem p;
  p.cost = EuclideanCosts(60, rng);
  EXPECT_FALSE(SolveTour(p).time_capped);
  // The nearest-neighbour start is improved on, and the first improving pass overruns this.
  const Tour t = SolveTour(p, {.time_limit_s = 1e-9});
  ExpectValid(t, p);
  EXPECT_TRUE(t.time_capped);
}

TEST(Tour, BadMatricesAreRejected) {
  TourProblem p;
  EXPECT_THROW(SolveTour(p), PlannerInputError);  // empty
  p.cost = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_THROW(SolveTour(p), PlannerInputError);
  p.cost = Eigen::MatrixXd::Ones(3, 3);
  p.cost(1, 2) = -1;
  EXPECT_THROW(SolveTour(p), PlannerInputError);
  p.cost(1, 2) = NAN;
  EXPECT_THROW(SolveTour(p), PlannerInputError);
  p.cost(1, 2) = 1;
  p.start = 3;
  EXPECT_THROW(SolveTour(p), PlannerInputError);
  p.start = 0;
  p.end = -1;
  EXPECT_THROW(SolveTour(p), PlannerInputError);
}

}  // namespace
}  // namespace autoscan::planner

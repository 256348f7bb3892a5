// The trial's metrics and budget on hand-made inputs with known answers.

#include "autoscan/trial/metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_spec.h"
#include "autoscan/trial/budget.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

sim::LidarPoint Return(double x, double y, sim::SemanticClass label, float range = 5.0f) {
  sim::LidarPoint p;
  p.p_W = Eigen::Vector3f(static_cast<float>(x), static_cast<float>(y), 0.0f);
  p.label = label;
  p.range = range;
  return p;
}

TEST(Coverage, CountsGroundReturnsInDrivableCells) {
  const sim::World world(sim::LoadWorldSpec(test::SourcePath("tests/data/trial_yard.yaml")));
  Coverage coverage(world, 0.5, 30.0);
  ASSERT_GT(coverage.truth_cells(), 1000u);
  EXPECT_EQ(coverage.Fraction(), 0.0);
  std::vector<sim::LidarPoint> points;
  // Every drivable cell once, through its centre, plus returns that must not count: a building,
  // a return beyond the range, one outside the region.
  for (const Eigen::Vector2d& c : sim::DrivableCells(world, 0.5)) {
    points.push_back(Return(c.x(), c.y(), sim::SemanticClass::kGround));
  }
  const std::size_t half = points.size() / 2;
  std::vector<sim::LidarPoint> first(points.begin(), points.begin() + static_cast<long>(half));
  first.push_back(Return(20.0, 0.0, sim::SemanticClass::kGround));  // outside the disc
  first.push_back(Return(points.back().p_W.x(), points.back().p_W.y(),
                         sim::SemanticClass::kBuilding));  // not ground
  first.push_back(Return(points.back().p_W.x(), points.back().p_W.y(), sim::SemanticClass::kGround,
                         40.0f));  // too far
  coverage.Add(first);
  EXPECT_NEAR(coverage.Fraction(), static_cast<double>(half) / coverage.truth_cells(), 1e-12);
  // The cells left are the second half's, each at its cell's centre.
  const std::vector<Eigen::Vector2d> left = coverage.Unscanned();
  ASSERT_EQ(left.size(), coverage.truth_cells() - half);
  std::vector<Eigen::Vector2d> expected;
  for (std::size_t k = half; k < points.size(); ++k) {
    expected.emplace_back((std::floor(points[k].p_W.x() / 0.5) + 0.5) * 0.5,
                          (std::floor(points[k].p_W.y() / 0.5) + 0.5) * 0.5);
  }
  const auto by_row = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
  };
  std::sort(expected.begin(), expected.end(), by_row);
  for (std::size_t k = 0; k < left.size(); ++k) {
    EXPECT_NEAR(left[k].x(), expected[k].x(), 1e-9) << k;
    EXPECT_NEAR(left[k].y(), expected[k].y(), 1e-9) << k;
  }
  EXPECT_NEAR(coverage.IoU(), coverage.Fraction(), 1e-12);
  coverage.Add(points);
  EXPECT_DOUBLE_EQ(coverage.Fraction(), 1.0);
  EXPECT_TRUE(coverage.Unscanned().empty());
  EXPECT_DOUBLE_EQ(coverage.IoU(), 1.0);
  // Ground under a shed (not drivable) counts as scanned: IoU drops below the fraction.
  coverage.Add({Return(0.1, 7.1, sim::SemanticClass::kGround)});
  EXPECT_DOUBLE_EQ(coverage.Fraction(), 1.0);
  EXPECT_LT(coverage.IoU(), 1.0);
}

TEST(ScanAccuracy, SummarisesDistancesToTheSurface) {
  const sim::World world(sim::LoadWorldSpec(test::SourcePath("tests/data/trial_yard.yaml")));
  const sim::SurfaceDistance truth(world);
  // 100 points over the open plane at heights 0.001 .. 0.100 m.
  std::vector<Eigen::Vector3f> points;
  for (int i = 1; i <= 100; ++i) points.emplace_back(2.0f, 0.05f * i - 3.0f, 0.001f * i);
  std::vector<int> bodies;
  const Accuracy a = ScanAccuracy(points, truth, 2.0, &bodies);
  EXPECT_EQ(a.points, 100u);
  EXPECT_NEAR(a.hausdorff, 0.100, 1e-6);
  EXPECT_NEAR(a.p95, 0.095, 1e-6);
  EXPECT_NEAR(a.mean, 0.0505, 1e-6);
  double sum2 = 0;
  for (int i = 1; i <= 100; ++i) sum2 += 1e-6 * i * i;
  EXPECT_NEAR(a.rmse, std::sqrt(sum2 / 100), 1e-6);
  EXPECT_EQ(bodies.front(), 0);
  // Found on 3 threads: the same figures, bit for bit.
  std::vector<int> bodies3;
  const Accuracy b = ScanAccuracy(points, truth, 2.0, &bodies3, 3);
  EXPECT_EQ(b.hausdorff, a.hausdorff);
  EXPECT_EQ(b.p95, a.p95);
  EXPECT_EQ(b.mean, a.mean);
  EXPECT_EQ(b.rmse, a.rmse);
  EXPECT_EQ(bodies3, bodies);
}

// Per path the turning over the length, the median over paths, and the sharp vertices: an L
// of two 5 m legs turns pi/2 over 10 m at one sharp vertex; a straight line not at all; a
// repeated vertex adds nothing.
TEST(TurnsOf, IsThePlannedPathsTurningPerMetre) {
  const std::vector<Eigen::Vector3f> ell = {{0, 0, 0}, {5, 0, 0}, {5, 0, 0}, {5, 5, 0}};
  const std::vector<Eigen::Vector3f> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<Eigen::Vector3f> gentle = {{0, 0, 0}, {1, 0, 0}, {2, 0.1f, 0}};
  const PathTurns one = TurnsOf({ell});
  EXPECT_NEAR(one.median_rad_per_m, std::numbers::pi / 2 / 10, 1e-6);
  EXPECT_EQ(one.sharp, 1);
  EXPECT_EQ(one.vertices, 1);
  const PathTurns three = TurnsOf({ell, line, gentle});
  EXPECT_NEAR(three.median_rad_per_m, std::atan(0.1) / (1.0 + std::hypot(1.0, 0.1)), 1e-6);
  EXPECT_EQ(three.sharp, 1);
  EXPECT_EQ(three.vertices, 3);
  EXPECT_EQ(TurnsOf({}).median_rad_per_m, 0.0);
}

TEST(IntegratedCurvature, IsTheTurningOfTheDrivenPath) {
  std::vector<Eigen::Vector2d> line, circle, corner;
  for (int i = 0; i <= 1000; ++i) line.emplace_back(0.01 * i, 0.0);
  EXPECT_NEAR(IntegratedCurvature(line), 0.0, 1e-12);
  for (int i = 0; i <= 4000; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 4000.0;
    circle.emplace_back(5.0 * std::cos(a), 5.0 * std::sin(a));
  }
  // Chords of 0.25 m: the first and the last differ by a full turn less one chord's angle.
  EXPECT_NEAR(IntegratedCurvature(circle), 2.0 * std::numbers::pi - 0.25 / 5.0, 0.005);
  for (int i = 0; i <= 100; ++i) corner.emplace_back(0.05 * i, 0.0);
  for (int i = 1; i <= 100; ++i) corner.emplace_back(5.0, 0.05 * i);  // a 90 degree corner
  EXPECT_NEAR(IntegratedCurvature(corner), std::numbers::pi / 2, 1e-9);
}

TEST(BudgetMeter, MeasuresEachKindAndConvertsToMetres) {
  BudgetMeter time({BudgetKind::kTime, 100.0}, 60.0);
  time.Update(40.0, 20.0, 1000.0);
  EXPECT_DOUBLE_EQ(time.used(), 40.0);
  EXPECT_DOUBLE_EQ(time.RemainingMetres(), 60.0 / 2.0);  // 2 s per metre so far
  EXPECT_FALSE(time.exhausted());
  BudgetMeter distance({BudgetKind::kDistance, 50.0}, 60.0);
  distance.Update(40.0, 50.0, 1000.0);
  EXPECT_TRUE(distance.exhausted());
  EXPECT_DOUBLE_EQ(distance.RemainingMetres(), 0.0);
  BudgetMeter energy({BudgetKind::kEnergy, 2.0}, 60.0);
  energy.Update(60.0, 30.0, 1800.0);  // 1800 J motors + 3600 J idle = 1.5 Wh
  EXPECT_DOUBLE_EQ(energy.energy_j(), 5400.0);
  EXPECT_DOUBLE_EQ(energy.used(), 1.5);
  EXPECT_NEAR(energy.RemainingMetres(), 0.5 / (1.5 / 30.0), 1e-9);
  EXPECT_THROW(BudgetMeter({BudgetKind::kTime, 0.0}, 60.0), core::InputError);
  EXPECT_THROW(BudgetMeter({BudgetKind::kEnergy, -1.0}, 60.0), core::InputError);
  EXPECT_THROW(BudgetMeter({BudgetKind::kDistance, NAN}, 60.0), core::InputError);
}

}  // namespace
}  // namespace autoscan::trial

#include "autoscan/trial/localization.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "autoscan/core/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/simulation.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

constexpr double kDt = 1.0 / 240.0;

LocalizationParams Perfect() {
  LocalizationParams p;
  p.mode = LocalizationMode::kOdometry;
  p.gyro_noise_density = 0.0;
  p.gyro_bias_walk = 0.0;
  p.gyro_turn_on_bias = 0.0;
  return p;
}

Eigen::Isometry3d Pose(double x, double y, double z, double yaw, double pitch = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return X;
}

// With perfect sensors the belief follows the truth: a quarter circle at 1 m/s and 0.5 rad/s.
TEST(DeadReckoning, PerfectSensorsFollowTheTruthAroundATurn) {
  const double v = 1.0, w = 0.5;
  DeadReckoning dr(Pose(2, 3, 0.5, 0.3), Perfect(), 1);
  double yaw = 0.3;
  Eigen::Vector3d p(2, 3, 0.5);
  const int steps = static_cast<int>(std::numbers::pi / 2 / w / kDt);
  for (int i = 0; i < steps; ++i) {
    const double mid = yaw + 0.5 * w * kDt;
    p += Eigen::Vector3d(std::cos(mid), std::sin(mid), 0) * v * kDt;
    yaw += w * kDt;
    dr.Step(v, w, Pose(p.x(), p.y(), p.z(), yaw), kDt);
  }
  EXPECT_LT((dr.X_WR().translation() - p).norm(), 1e-9);
  EXPECT_NEAR(std::atan2(dr.X_WR().linear()(1, 0), dr.X_WR().linear()(0, 0)), yaw, 1e-9);
}

// Up a 20 degree slope the rim speed climbs with the robot: roll and pitch come from the AHRS.
TEST(DeadReckoning, FollowsTheWheelsUpASlope) {
  const double pitch = -20.0 * std::numbers::pi / 180.0;  // nose up (y axis to the left)
  DeadReckoning dr(Pose(0, 0, 0, 0, pitch), Perfect(), 1);
  for (int i = 0; i < 240; ++i) dr.Step(1.0, 0.0, Pose(0, 0, 0, 0, pitch), kDt);
  const Eigen::Vector3d p = dr.X_WR().translation();
  EXPECT_NEAR(p.x(), std::cos(pitch), 1e-9);
  EXPECT_NEAR(p.z(), -std::sin(pitch), 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
}

// A gyro bias turns the belief away at bias x t, the path's end off by about v b t^2 / 2; the
// draws are the seed's alone.
TEST(DeadReckoning, AGyroBiasBendsTheBeliefAndTheSeedFixesTheDraws) {
  LocalizationParams biased = Perfect();
  biased.gyro_turn_on_bias = 0.01;  // [rad/s], sigma
  DeadReckoning a(Pose(0, 0, 0, 0), biased, 7), b(Pose(0, 0, 0, 0), biased, 7);
  DeadReckoning c(Pose(0, 0, 0, 0), biased, 8);
  const double bias = a.gyro_bias();
  ASSERT_NE(bias, 0.0);
  EXPECT_EQ(bias, b.gyro_bias());
  EXPECT_NE(bias, c.gyro_bias());
  const int steps = 20 * 240;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Isometry3d X = Pose((i + 1) * kDt, 0, 0, 0);
    a.Step(1.0, 0.0, X, kDt);
    b.Step(1.0, 0.0, X, kDt);
  }
  const double t = steps * kDt;
  EXPECT_NEAR(a.X_WR().translation().y(), 0.5 * bias * t * t, 0.02 * std::abs(bias) * t * t);
  EXPECT_EQ(a.X_WR().matrix(), b.X_WR().matrix());
  // White rate noise alone: a random walk of the heading, about density x sqrt(t).
  LocalizationParams noisy = Perfect();
  noisy.gyro_noise_density = 0.01;
  DeadReckoning n(Pose(0, 0, 0, 0), noisy, 3);
  for (int i = 0; i < steps; ++i) n.Step(0.0, 0.0, Pose(0, 0, 0, 0), kDt);
  const double yaw = std::atan2(n.X_WR().linear()(1, 0), n.X_WR().linear()(0, 0));
  EXPECT_GT(std::abs(yaw), 1e-4);
  EXPECT_LT(std::abs(yaw), 5 * 0.01 * std::sqrt(t));
}

// A straight 20 m of truth with a belief drifting sideways to 1 m at the end.
TEST(CompareTrajectories, AteRpeAndDriftOfALinearDrift) {
  std::vector<Eigen::Isometry3d> truth, believed;
  for (int i = 0; i <= 160; ++i) {
    const double x = 0.125 * i;  // exact sums of path length
    truth.push_back(Pose(x, 0, 0, 0));
    believed.push_back(Pose(x, x / 20.0, 0, 0));
  }
  const LocalizationError e = CompareTrajectories(truth, believed);
  double sum = 0;
  for (int i = 0; i <= 160; ++i) sum += std::pow(0.125 * i / 20.0, 2);
  EXPECT_NEAR(e.ate_rmse_m, std::sqrt(sum / 161), 1e-12);
  EXPECT_NEAR(e.ate_max_m, 1.0, 1e-12);
  EXPECT_NEAR(e.drift_percent, 5.0, 1e-9);
  ASSERT_TRUE(e.rpe_10m_m.has_value());
  EXPECT_NEAR(*e.rpe_10m_m, 0.5, 1e-12);  // 10 m of path, half a metre more sideways
  // The same trajectory: no error; shorter than 10 m: no relative error.
  const LocalizationError none = CompareTrajectories(truth, truth);
  EXPECT_EQ(none.ate_max_m, 0.0);
  EXPECT_EQ(*none.rpe_10m_m, 0.0);
  const std::vector<Eigen::Isometry3d> short_truth(truth.begin(), truth.begin() + 40);
  EXPECT_FALSE(CompareTrajectories(short_truth, short_truth).rpe_10m_m.has_value());
  EXPECT_THROW(CompareTrajectories(truth, short_truth), core::Error);
}

// Per revolution of a drive on trial_yard with a strongly biased gyro: the LiDAR odometry's
// correction of dead reckoning (its belief against that of dead reckoning on the same draws).
std::vector<Eigen::Isometry3d> LidarCorrections(int latency, int threads) {
  const sim::WorldSpec world = sim::LoadWorldSpec(test::SourcePath("tests/data/trial_yard.yaml"));
  sim::Simulation simulation(world);
  simulation.Settle();
  const sim::LidarSpec spec = sim::SensorFor(world);
  sim::Lidar lidar(simulation.world(), spec, threads);
  const Eigen::Isometry3d X_RL = sim::LidarMount(spec, simulation.vehicle().model());
  LocalizationParams p;
  p.gyro_turn_on_bias = 0.02;
  p.mode = LocalizationMode::kOdometry;
  Localizer odometry(simulation.vehicle(), p, 1, X_RL);
  p.mode = LocalizationMode::kLidar;
  p.register_every = 4;
  p.latency = latency;
  Localizer lidar_odometry(simulation.vehicle(), p, 1, X_RL);
  simulation.vehicle().SetCommand({0.6, 0.15});
  std::vector<Eigen::Isometry3d> corrections;
  lidar.Update(simulation.vehicle().state().X_WR * X_RL, simulation.time());
  while (corrections.size() < 60) {
    simulation.Step();
    odometry.Step(simulation.time(), simulation.world().step());
    lidar_odometry.Step(simulation.time(), simulation.world().step());
    if (!lidar.Update(simulation.vehicle().state().X_WR * X_RL, simulation.time())) continue;
    odometry.OnRevolution(lidar.revolution(), simulation.time());
    lidar_odometry.OnRevolution(lidar.revolution(), simulation.time());
    corrections.push_back(lidar_odometry.X_WR() * odometry.X_WR().inverse());
  }
  return corrections;
}

// The registration runs beside the simulation: its result reaches the belief at the end of the
// revolution localization.latency after its scan's, and never in between, whatever the number of
// threads. Scans 0, 4, 8, ... are registered (scan 0 makes the submap).
TEST(Localizer, LiDARCorrectionsLandLatencyRevolutionsAfterTheirScan) {
  for (const int latency : {1, 3}) {
    const std::vector<Eigen::Isometry3d> c = LidarCorrections(latency, 2);
    int landed = 0, due = 0;
    for (std::size_t r = 1; r < c.size(); ++r) {
      const bool changed = !c[r].isApprox(c[r - 1], 1e-12);
      const bool collects = r >= 4u + latency && (r - latency) % 4 == 0;
      if (!collects) {
        EXPECT_FALSE(changed) << "latency " << latency << ", revolution " << r;
        continue;
      }
      ++due;
      landed += changed ? 1 : 0;
    }
    EXPECT_GE(due, 12);
    EXPECT_GE(landed, due * 3 / 4) << "latency " << latency;
  }
  const std::vector<Eigen::Isometry3d> one = LidarCorrections(3, 1), two = LidarCorrections(3, 2);
  for (std::size_t r = 0; r < one.size(); ++r) EXPECT_EQ(one[r].matrix(), two[r].matrix()) << r;
}

}  // namespace
}  // namespace autoscan::trial

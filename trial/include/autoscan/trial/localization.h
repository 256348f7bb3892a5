#pragma once
/// Where the robot believes it is. `truth`: the simulator's pose. `odometry`: dead reckoning
/// from the wheels and a gyro, drifting as a real Husky's does. The planner, the tracker and the
/// map use the belief; every metric is taken against the truth, and the belief's own error is
/// measured (ATE, RPE, drift: CompareTrajectories). docs/trial.md#localization.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/sim/vehicle.h"

namespace autoscan::trial {

enum class LocalizationMode { kTruth, kOdometry };
/// "truth", "odometry".
const char* LocalizationModeName(LocalizationMode mode);

/// The gyro's errors (a MEMS IMU's datasheet figures, LocalizationParamTable() names the source)
/// and the mode. Keys under "localization." (`autoscan params`).
struct LocalizationParams {
  LocalizationMode mode = LocalizationMode::kTruth;
  double gyro_noise_density = 8.7e-5;  // angle random walk [rad/s/sqrt(Hz)]
  double gyro_bias_walk = 3.9e-6;      // bias random walk [rad/s/sqrt(s)]
  double gyro_turn_on_bias = 3.9e-5;  // the bias left after the start-up calibration, sigma [rad/s]

  /// Throws core::InputError naming the key, the value and the rule.
  void Validate() const;
};
const core::ParamTable<LocalizationParams>& LocalizationParamTable();

/// Dead reckoning: the wheels' mean rim speed along the believed heading; the heading integrated
/// from a gyro (white noise plus a bias: a constant drawn at the start and a random walk); roll
/// and pitch as an AHRS gives them, taken from the truth (accelerometers see gravity: no drift),
/// so that the wheel speed is followed up and down slopes in 3D. The draws come from `seed`
/// alone: one seed, one drift.
class DeadReckoning {
 public:
  DeadReckoning(const Eigen::Isometry3d& start, const LocalizationParams& params,
                std::uint64_t seed);
  /// One physics step of `dt` seconds: the wheels' mean rim speed [m/s], the true rate of turn
  /// about the world's z [rad/s] (what the gyro measures, with its errors) and the true pose
  /// (for its roll and pitch).
  void Step(double wheel_speed, double yaw_rate, const Eigen::Isometry3d& X_true, double dt);
  const Eigen::Isometry3d& X_WR() const { return X_WR_; }
  double gyro_bias() const { return bias_; }

 private:
  double Normal();
  LocalizationParams params_;
  std::mt19937_64 draws_;
  Eigen::Isometry3d X_WR_;
  double yaw_ = 0.0;
  double bias_ = 0.0;
};

/// A simulated robot's belief: the truth, or dead reckoning fed from the vehicle's wheels and
/// rate of turn after each physics step.
class Localizer {
 public:
  /// Starts where the vehicle stands now. `seed`: the gyro's draws (the trial's seed).
  Localizer(const sim::Vehicle& vehicle, const LocalizationParams& params, std::uint64_t seed);
  /// After each physics step of `dt` seconds.
  void Step(double dt);
  const Eigen::Isometry3d& X_WR() const;
  LocalizationMode mode() const { return mode_; }

 private:
  const sim::Vehicle& vehicle_;
  LocalizationMode mode_;
  std::optional<DeadReckoning> dead_reckoning_;
};

/// The believed pose's error along a trajectory: poses at the same times.
struct LocalizationError {
  double ate_rmse_m = 0.0;          // RMSE of the position error, no alignment (both start as one)
  double ate_max_m = 0.0;           // the largest position error
  std::optional<double> rpe_10m_m;  // RMSE of the relative translation error over each 10 m of
                                    // true path; none on a path shorter than 10 m
  double drift_percent = 0.0;       // the final position error per distance driven x 100
};
LocalizationError CompareTrajectories(const std::vector<Eigen::Isometry3d>& truth,
                                      const std::vector<Eigen::Isometry3d>& believed);

}  // namespace autoscan::trial

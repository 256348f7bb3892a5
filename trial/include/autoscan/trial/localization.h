#pragma once
/// Where the robot believes it is. `truth`: the simulator's pose. `odometry`: dead reckoning
/// from the wheels and a gyro, drifting as a real Husky's does. `lidar`: LiDAR odometry, scans
/// registered to a submap of earlier ones, predicted by dead reckoning. The planner, the tracker
/// and the map use the belief; every metric is taken against the truth, and the belief's own error
/// is measured (ATE, RPE, drift: CompareTrajectories). docs/trial.md#localization.

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <future>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/sim/lidar_scan.h"
#include "autoscan/sim/vehicle.h"

namespace autoscan::trial {

enum class LocalizationMode { kTruth, kOdometry, kLidar };
/// "truth", "odometry", "lidar".
const char* LocalizationModeName(LocalizationMode mode);

enum class RegistrationMethod { kGicp, kNdt };

/// The gyro's errors (a MEMS IMU's datasheet figures, LocalizationParamTable() names the source)
/// and the mode. Keys under "localization." (`autoscan params`).
struct LocalizationParams {
  LocalizationMode mode = LocalizationMode::kTruth;
  double gyro_noise_density = 8.7e-5;  // angle random walk [rad/s/sqrt(Hz)]
  double gyro_bias_walk = 3.9e-6;      // bias random walk [rad/s/sqrt(s)]
  double gyro_turn_on_bias = 3.9e-5;  // the bias left after the start-up calibration, sigma [rad/s]
  // LiDAR odometry (mode lidar).
  RegistrationMethod registration = RegistrationMethod::kGicp;
  int register_every = 15;  // revolutions between registrations
  int latency = 1;  // revolutions from a scan to its registration's result (at most register_every)
  double scan_voxel = 0.7;          // the scan thinned to one point per voxel [m]
  double submap_voxel = 0.3;        // the submap likewise [m]
  int submap_keyframes = 10;        // keyframes the submap keeps, the newest
  double keyframe_distance = 2.0;   // [m] moved since the last keyframe that makes a new one
  double keyframe_angle = 0.5;      // [rad] turned likewise
  double ndt_resolution = 1.0;      // NDT's cell [m]
  double max_correspondence = 1.0;  // GICP's correspondence distance, and the fitness's [m]
  int iterations = 30;              // the registration's at most
  double step_epsilon = 1e-4;       // [m] an iteration moving the scan less ends the registration
  double max_fitness = 0.5;         // mean squared distance above which a result is refused [m^2]
  double max_jump = 0.5;  // a result this far from the prediction per second of dead reckoning
                          // since the last accepted one is refused [m/s]
  double max_turn = 0.2;  // likewise in rotation [rad/s]
  int max_source_points = 1500;     // the thinned scan cut to at most this many (every k-th)
  double min_conditioning = 0.005;  // TranslationConditioning below which a scan is degenerate
  int lost_after = 40;              // registrations refused in a row that end a run `lost`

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

/// What LiDAR odometry did: registrations tried, refused (the prediction kept instead) and why,
/// and those of degenerate scans (applied only along the directions the scan holds).
struct RegistrationCounts {
  long tried = 0, refused = 0;
  long diverged = 0, jumped = 0;  // the reasons, one each per refusal
  long degenerate = 0;
  std::vector<double> ms;  // wall time per registration (machine's)
};

class ScanRegistration;

/// A simulated robot's belief: the truth; dead reckoning fed from the vehicle's wheels and rate
/// of turn after each physics step; or that dead reckoning corrected by registering LiDAR
/// revolutions (OnRevolution).
class Localizer {
 public:
  /// Starts where the vehicle stands now. `seed`: the gyro's draws (the trial's seed). `X_RL`:
  /// the LiDAR's mount on the root link (mode lidar).
  Localizer(const sim::Vehicle& vehicle, const LocalizationParams& params, std::uint64_t seed,
            const Eigen::Isometry3d& X_RL = Eigen::Isometry3d::Identity());
  ~Localizer();
  Localizer(const Localizer&) = delete;
  Localizer& operator=(const Localizer&) = delete;
  /// After each physics step of `dt` seconds ending at simulated time `t`.
  void Step(double t, double dt);
  /// After each LiDAR revolution (points in the sensor frame at their own times, the revolution
  /// ending now): every localization.register-every-th is deskewed by dead reckoning's motion and
  /// registered on a thread of its own while the simulation drives on; localization.latency
  /// revolutions later the result is collected, and one the checks accept corrects the belief from
  /// then on (a LiDAR odometry's latency, counted in revolutions, not in the machine's time: the
  /// belief is the same on every machine).
  void OnRevolution(const sim::LidarScan& revolution, double now);
  const Eigen::Isometry3d& X_WR() const { return believed_; }
  LocalizationMode mode() const { return params_.mode; }
  const RegistrationCounts& registrations() const { return counts_; }
  /// localization.lost-after registrations refused in a row.
  bool lost() const { return refused_in_a_row_ >= params_.lost_after; }

 private:
  struct Attempt;  // a registration under way
  Eigen::Isometry3d DeadReckoningAt(double t) const;
  std::vector<Eigen::Vector3f> Deskewed(const sim::LidarScan& revolution, double now) const;
  void Start(std::vector<Eigen::Vector3f> scan_L, double now, long due);
  void Collect();
  void AddKeyframe(std::vector<Eigen::Vector3f> scan_L, const Eigen::Isometry3d& X_WL);
  void AwaitKeyframe();

  const sim::Vehicle& vehicle_;
  LocalizationParams params_;
  Eigen::Isometry3d X_RL_;
  std::optional<DeadReckoning> dead_reckoning_;
  Eigen::Isometry3d correction_ = Eigen::Isometry3d::Identity();  // belief = correction x DR
  Eigen::Isometry3d believed_;
  std::deque<std::pair<double, Eigen::Isometry3d>> recent_;  // dead reckoning, per step
  std::unique_ptr<ScanRegistration> registration_;
  std::optional<Eigen::Isometry3d> last_keyframe_;  // X_WL
  long revolutions_ = 0;
  double last_accepted_ = 0.0;  // when a registration was last accepted (or the start) [s]
  long refused_in_a_row_ = 0;
  RegistrationCounts counts_;
  // Work on registration_ off the main thread, one piece at a time: a registration (collected
  // at the next revolution) or a keyframe being added (awaited before the next registration).
  // Last among the members: joined before what they use is destroyed.
  std::unique_ptr<Attempt> attempt_;
  std::future<void> keyframe_;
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

#include "autoscan/trial/localization.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <numbers>

#include "autoscan/core/errors.h"
#include "autoscan/core/pose.h"
#include "localization_json.h"
#include "scan_registration.h"

namespace autoscan::trial {
namespace {

constexpr double kRpeLength = 10.0;    // [m] of true path per relative pose pair
constexpr double kDeskewWindow = 0.3;  // [s] of dead reckoning kept to deskew a revolution
// Mixed into the seed for the gyro's draws, so that they are not the sensor noise's.
constexpr std::uint64_t kGyroSeed = 0x9e3779b97f4a7c15ull;

}  // namespace

const char* LocalizationModeName(LocalizationMode mode) {
  switch (mode) {
    case LocalizationMode::kOdometry:
      return "odometry";
    case LocalizationMode::kLidar:
      return "lidar";
    default:
      return "truth";
  }
}

const core::ParamTable<LocalizationParams>& LocalizationParamTable() {
  using P = LocalizationParams;
  using core::Range;
  // MicroStrain 3DM-GX5-25 datasheet (a MEMS AHRS sold for the Husky): gyro noise density
  // 0.005 deg/s/sqrt(Hz), bias instability 8 deg/h.
  static const auto table =
      core::ParamTable<P>()
          .AddChoice("mode", &P::mode, {"truth", "odometry", "lidar"},
                     "where the planner, the tracker and the map believe the robot is",
                     "ours: docs/trial.md#localization")
          .Add("gyro-noise-density", &P::gyro_noise_density, "rad/s/sqrt(Hz)", Range::NonNegative(),
               "gyro angle random walk (white rate noise)",
               "MicroStrain 3DM-GX5-25 datasheet: 0.005 deg/s/sqrt(Hz)")
          .Add("gyro-bias-walk", &P::gyro_bias_walk, "rad/s/sqrt(s)", Range::NonNegative(),
               "gyro bias random walk",
               "ours: the datasheet's bias instability (8 deg/h) reached in about 100 s")
          .Add("gyro-turn-on-bias", &P::gyro_turn_on_bias, "rad/s", Range::NonNegative(),
               "sigma of the bias left after the start-up calibration (drawn once per trial)",
               "ours: the datasheet's bias instability, 8 deg/h")
          .AddChoice("registration", &P::registration, {"gicp", "ndt"},
                     "LiDAR odometry's registration (PCL)", "ours: docs/results.md#lidar-odometry")
          .Add("register-every", &P::register_every, "revolutions", Range::AtLeast(1),
               "revolutions between registrations (dead reckoning in between)",
               "ours: docs/results.md#lidar-odometry")
          .Add("latency", &P::latency, "revolutions", Range::AtLeast(1),
               "revolutions from a registered scan's end to its result correcting the belief (the "
               "registration runs beside the simulation meanwhile; at most register-every)",
               "ours: docs/results.md#lidar-odometry")
          .Add("scan-voxel", &P::scan_voxel, "m", Range::Positive(),
               "a scan thinned to one point per voxel before registration", "ours")
          .Add("submap-voxel", &P::submap_voxel, "m", Range::Positive(),
               "the submap thinned likewise", "ours")
          .Add("submap-keyframes", &P::submap_keyframes, "", Range::AtLeast(1),
               "keyframes the submap keeps (the newest)", "ours: about 20 m of driving")
          .Add("keyframe-distance", &P::keyframe_distance, "m", Range::Positive(),
               "distance moved since the last keyframe that makes a new one", "ours")
          .Add("keyframe-angle", &P::keyframe_angle, "rad", Range::Positive(),
               "angle turned likewise", "ours: about 30 deg")
          .Add("ndt-resolution", &P::ndt_resolution, "m", Range::Positive(), "NDT's cell",
               "PCL's NDT tutorial: 1 m for outdoor scans")
          .Add("max-correspondence", &P::max_correspondence, "m", Range::Positive(),
               "GICP's correspondence distance, and the fitness's", "ours")
          .Add("iterations", &P::iterations, "", Range::AtLeast(1),
               "registration iterations at most", "ours")
          .Add("step-epsilon", &P::step_epsilon, "m", Range::Positive(),
               "the registration has converged once an iteration moves the scan less than this "
               "(PCL's transformation epsilon; GICP's rotation test is PCL's default, 2e-3)",
               "ours: docs/results.md#lidar-odometry")
          .Add("max-fitness", &P::max_fitness, "m^2", Range::Positive(),
               "mean squared distance of the registered scan to the submap above which the "
               "result is refused (the prediction kept)",
               "ours")
          .Add("max-jump", &P::max_jump, "m/s", Range::Positive(),
               "a result farther from the prediction than this per second of dead reckoning "
               "since the last accepted one (at least one) is refused",
               "ours: half the Husky's 1 m/s")
          .Add("max-turn", &P::max_turn, "rad/s", Range::Positive(), "likewise in rotation", "ours")
          .Add("max-source-points", &P::max_source_points, "", Range::AtLeast(10),
               "a thinned scan with more points is cut to every k-th (the registration's time "
               "grows with them)",
               "ours: docs/results.md#lidar-odometry")
          .Add("min-conditioning", &P::min_conditioning, "", Range::NonNegative(),
               "a scan whose normals pin translation down less than this (smallest / largest "
               "eigenvalue of the sum of n n^T) is degenerate: along its weak directions the "
               "prediction is kept",
               "ours: docs/results.md#lidar-odometry")
          .Add("lost-after", &P::lost_after, "", Range::AtLeast(1),
               "registrations refused in a row that end a trial `lost`", "ours: a minute at 1.5 s");
  return table;
}

void LocalizationParams::Validate() const { LocalizationParamTable().Validate(*this); }

DeadReckoning::DeadReckoning(const Eigen::Isometry3d& start, const LocalizationParams& params,
                             std::uint64_t seed)
    : params_(params), draws_(seed), X_WR_(start), yaw_(core::YawOf(start)) {
  bias_ = params_.gyro_turn_on_bias * Normal();
}

// A standard normal draw by Box-Muller from the generator's raw 64-bit output, the same on every
// standard library (std::normal_distribution's algorithm is the library's choice).
double DeadReckoning::Normal() {
  const auto unit = [this] { return (static_cast<double>(draws_() >> 11) + 0.5) * 0x1p-53; };
  const double u = unit(), v = unit();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
}

void DeadReckoning::Step(double wheel_speed, double yaw_rate, const Eigen::Isometry3d& X_true,
                         double dt) {
  if (!(dt > 0.0)) return;
  const double measured = yaw_rate + bias_ + params_.gyro_noise_density / std::sqrt(dt) * Normal();
  bias_ += params_.gyro_bias_walk * std::sqrt(dt) * Normal();
  const double yaw_before = yaw_;
  yaw_ = core::WrapAngle(yaw_ + measured * dt);
  // The true attitude turned to the believed heading: roll and pitch as the AHRS gives them.
  const Eigen::Matrix3d R_true = X_true.linear();
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(-core::YawOf(X_true), Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_true;
  const auto attitude = [&](double yaw) {
    return Eigen::Matrix3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * tilt);
  };
  // The rim speed along the robot's x at the step's middle heading.
  const double mid = yaw_before + 0.5 * core::WrapAngle(yaw_ - yaw_before);
  X_WR_.translation() += attitude(mid).col(0) * wheel_speed * dt;
  X_WR_.linear() = attitude(yaw_);
}

Localizer::Localizer(const sim::Vehicle& vehicle, const LocalizationParams& params,
                     std::uint64_t seed, const Eigen::Isometry3d& X_RL)
    : vehicle_(vehicle), params_(params), X_RL_(X_RL), believed_(vehicle.state().X_WR) {
  if (params_.mode != LocalizationMode::kTruth) {
    dead_reckoning_.emplace(vehicle.state().X_WR, params, seed ^ kGyroSeed);
  }
  if (params_.mode == LocalizationMode::kLidar) {
    registration_ = std::make_unique<ScanRegistration>(params);
  }
}

Localizer::~Localizer() = default;

void Localizer::Step(double t, double dt) {
  const sim::VehicleState& s = vehicle_.state();
  if (!dead_reckoning_) {
    believed_ = s.X_WR;
    return;
  }
  double spin = 0.0;
  for (const double w : s.wheel_speed) spin += w;
  if (!s.wheel_speed.empty()) spin /= static_cast<double>(s.wheel_speed.size());
  dead_reckoning_->Step(spin * vehicle_.wheel_radius(), s.w_W.z(), s.X_WR, dt);
  believed_ = correction_ * dead_reckoning_->X_WR();
  if (registration_) {
    recent_.emplace_back(t, dead_reckoning_->X_WR());
    while (recent_.size() > 2 && recent_.front().first < t - kDeskewWindow) recent_.pop_front();
  }
}

// Dead reckoning's pose at `t`, between the steps around it (the nearest end outside them).
Eigen::Isometry3d Localizer::DeadReckoningAt(double t) const {
  if (recent_.empty()) return dead_reckoning_->X_WR();
  if (t <= recent_.front().first) return recent_.front().second;
  if (t >= recent_.back().first) return recent_.back().second;
  const auto after = std::lower_bound(recent_.begin(), recent_.end(), t,
                                      [](const auto& entry, double v) { return entry.first < v; });
  const auto& [t1, X1] = *after;
  const auto& [t0, X0] = *(after - 1);
  const double s = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = (1.0 - s) * X0.translation() + s * X1.translation();
  X.linear() =
      Eigen::Quaterniond(X0.linear()).slerp(s, Eigen::Quaterniond(X1.linear())).toRotationMatrix();
  return X;
}

struct Localizer::Attempt {
  std::vector<Eigen::Vector3f> scan_L;  // deskewed, in the sensor frame
  Eigen::Isometry3d guess;              // X_WL predicted: the belief when it started
  Eigen::Isometry3d dead_reckoning;     // X_WR by dead reckoning then
  double t = 0.0;                       // the revolution's end [s]
  long due = 0;                         // the revolution whose end collects it
  double ms = 0.0;                      // Register's wall time
  std::future<Registration> result;
};

void Localizer::OnRevolution(const sim::LidarScan& revolution, double now) {
  if (!registration_) return;
  const long index = revolutions_++;
  if (attempt_ && index >= attempt_->due) Collect();
  if (index % params_.register_every != 0) return;
  Start(Deskewed(revolution, now), now, index + params_.latency);
}

// Each point moved from the sensor's pose at its own time to the one at the revolution's end,
// by dead reckoning's motion in between (one transform per column's time).
std::vector<Eigen::Vector3f> Localizer::Deskewed(const sim::LidarScan& revolution,
                                                 double now) const {
  const Eigen::Isometry3d end_inverse = (DeadReckoningAt(now) * X_RL_).inverse();
  std::vector<Eigen::Vector3f> scan_L(revolution.points.size());
  double column_time = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3f to_end = Eigen::Isometry3f::Identity();
  for (std::size_t i = 0; i < scan_L.size(); ++i) {
    const sim::LidarPoint& p = revolution.points[i];
    if (p.time != column_time) {
      column_time = p.time;
      to_end = (end_inverse * DeadReckoningAt(column_time) * X_RL_).cast<float>();
    }
    scan_L[i] = to_end * p.p_L;
  }
  return scan_L;
}

void Localizer::Start(std::vector<Eigen::Vector3f> scan_L, double now, long due) {
  const Eigen::Isometry3d guess = believed_ * X_RL_;
  if (!last_keyframe_) {  // the first scan makes the submap
    AddKeyframe(std::move(scan_L), guess);
    last_accepted_ = now;
    return;
  }
  Collect();  // a latency beyond register-every: the one before first
  AwaitKeyframe();
  attempt_ = std::make_unique<Attempt>();
  Attempt& a = *attempt_;
  a.scan_L = std::move(scan_L);
  a.guess = guess;
  a.dead_reckoning = dead_reckoning_->X_WR();
  a.t = now;
  a.due = due;
  a.result = std::async(std::launch::async, [this, &a] {
    const auto start = std::chrono::steady_clock::now();
    Registration r = registration_->Register(a.scan_L, a.guess);
    a.ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  });
}

// The registration under way: checked, and if accepted the belief's correction from now on (dead
// reckoning carries it on from the pose it had when the scan ended).
void Localizer::Collect() {
  if (!attempt_) return;
  const std::unique_ptr<Attempt> a = std::move(attempt_);
  const Registration r = a->result.get();
  ++counts_.tried;
  counts_.ms.push_back(a->ms);
  const Eigen::Isometry3d delta = a->guess.inverse() * r.X_WL;
  // Dead reckoning drifts for as long as no registration was accepted: the allowed jump grows.
  const double unchecked = std::max(1.0, a->t - last_accepted_);
  const bool jumped = delta.translation().norm() > params_.max_jump * unchecked ||
                      Eigen::AngleAxisd(delta.linear()).angle() > params_.max_turn * unchecked;
  const bool diverged = !r.converged || !(r.fitness <= params_.max_fitness);
  if (r.degenerate) ++counts_.degenerate;  // accepted where it holds, the guess elsewhere
  if (diverged || jumped) {
    ++counts_.refused;
    ++refused_in_a_row_;
    ++(diverged ? counts_.diverged : counts_.jumped);
    return;
  }
  refused_in_a_row_ = 0;
  last_accepted_ = a->t;
  correction_ = r.X_WL * X_RL_.inverse() * a->dead_reckoning.inverse();
  believed_ = correction_ * dead_reckoning_->X_WR();
  const Eigen::Isometry3d moved = last_keyframe_->inverse() * r.X_WL;
  if (moved.translation().norm() >= params_.keyframe_distance ||
      Eigen::AngleAxisd(moved.linear()).angle() >= params_.keyframe_angle) {
    AddKeyframe(std::move(a->scan_L), r.X_WL);
  }
}

void Localizer::AddKeyframe(std::vector<Eigen::Vector3f> scan_L, const Eigen::Isometry3d& X_WL) {
  last_keyframe_ = X_WL;
  keyframe_ = std::async(std::launch::async, [this, scan = std::move(scan_L), X_WL] {
    registration_->AddKeyframe(scan, X_WL);
  });
}

void Localizer::AwaitKeyframe() {
  if (keyframe_.valid()) keyframe_.get();
}

LocalizationError CompareTrajectories(const std::vector<Eigen::Isometry3d>& truth,
                                      const std::vector<Eigen::Isometry3d>& believed) {
  if (truth.size() != believed.size()) {
    throw core::Error("CompareTrajectories: " + std::to_string(truth.size()) + " true and " +
                      std::to_string(believed.size()) + " believed poses");
  }
  LocalizationError e;
  if (truth.empty()) return e;
  double sum = 0.0;
  std::vector<double> along(truth.size(), 0.0);  // true path length from the start
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double d = (believed[i].translation() - truth[i].translation()).norm();
    sum += d * d;
    e.ate_max_m = std::max(e.ate_max_m, d);
    if (i > 0) {
      along[i] = along[i - 1] + (truth[i].translation() - truth[i - 1].translation()).norm();
    }
  }
  e.ate_rmse_m = std::sqrt(sum / static_cast<double>(truth.size()));
  const double final_error = (believed.back().translation() - truth.back().translation()).norm();
  e.drift_percent = along.back() > 0.0 ? 100.0 * final_error / along.back() : 0.0;
  // Relative pose error: each pose against the first one 10 m of true path later, each
  // trajectory's displacement seen from its own earlier pose.
  double rpe_sum = 0.0;
  std::size_t pairs = 0;
  for (std::size_t i = 0, j = 0; i < truth.size(); ++i) {
    j = std::max(j, i);
    while (j < truth.size() && along[j] - along[i] < kRpeLength) ++j;
    if (j == truth.size()) break;
    const Eigen::Vector3d dt = truth[i].inverse() * truth[j].translation();
    const Eigen::Vector3d db = believed[i].inverse() * believed[j].translation();
    rpe_sum += (dt - db).squaredNorm();
    ++pairs;
  }
  if (pairs > 0) e.rpe_10m_m = std::sqrt(rpe_sum / static_cast<double>(pairs));
  return e;
}

LocalizationError CompareRows(const std::vector<TimelineRow>& rows) {
  std::vector<Eigen::Isometry3d> truth, believed;
  for (const TimelineRow& row : rows) {
    truth.push_back(row.state.X_WR);
    believed.push_back(row.believed.value_or(row.state.X_WR));
  }
  return CompareTrajectories(truth, believed);
}

nlohmann::json LocalizationJson(LocalizationMode mode, const LocalizationError& error,
                                const RegistrationCounts& registrations) {
  return {{"mode", LocalizationModeName(mode)},
          {"ate_rmse_m", error.ate_rmse_m},
          {"ate_max_m", error.ate_max_m},
          {"rpe_10m_m", error.rpe_10m_m ? nlohmann::json(*error.rpe_10m_m) : nlohmann::json()},
          {"drift_percent", error.drift_percent},
          {"registrations",
           {{"tried", registrations.tried},
            {"refused", registrations.refused},
            {"degenerate", registrations.degenerate},
            {"diverged", registrations.diverged},
            {"jumped", registrations.jumped}}}};
}

}  // namespace autoscan::trial

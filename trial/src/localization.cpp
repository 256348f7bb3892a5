#include "autoscan/trial/localization.h"

#include <cmath>
#include <numbers>

#include "autoscan/core/errors.h"
#include "autoscan/core/pose.h"
#include "localization_json.h"

namespace autoscan::trial {
namespace {

constexpr double kRpeLength = 10.0;  // [m] of true path per relative pose pair
// Mixed into the seed for the gyro's draws, so that they are not the sensor noise's.
constexpr std::uint64_t kGyroSeed = 0x9e3779b97f4a7c15ull;

}  // namespace

const char* LocalizationModeName(LocalizationMode mode) {
  return mode == LocalizationMode::kOdometry ? "odometry" : "truth";
}

const core::ParamTable<LocalizationParams>& LocalizationParamTable() {
  using P = LocalizationParams;
  using core::Range;
  // MicroStrain 3DM-GX5-25 datasheet (a MEMS AHRS sold for the Husky): gyro noise density
  // 0.005 deg/s/sqrt(Hz), bias instability 8 deg/h.
  static const auto table =
      core::ParamTable<P>()
          .AddChoice("mode", &P::mode, {"truth", "odometry"},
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
               "ours: the datasheet's bias instability, 8 deg/h");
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
                     std::uint64_t seed)
    : vehicle_(vehicle), mode_(params.mode) {
  if (mode_ == LocalizationMode::kOdometry) {
    dead_reckoning_.emplace(vehicle.state().X_WR, params, seed ^ kGyroSeed);
  }
}

void Localizer::Step(double dt) {
  if (!dead_reckoning_) return;
  const sim::VehicleState& s = vehicle_.state();
  double spin = 0.0;
  for (const double w : s.wheel_speed) spin += w;
  if (!s.wheel_speed.empty()) spin /= static_cast<double>(s.wheel_speed.size());
  dead_reckoning_->Step(spin * vehicle_.wheel_radius(), s.w_W.z(), s.X_WR, dt);
}

const Eigen::Isometry3d& Localizer::X_WR() const {
  return dead_reckoning_ ? dead_reckoning_->X_WR() : vehicle_.state().X_WR;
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

nlohmann::json LocalizationJson(LocalizationMode mode, const LocalizationError& error) {
  return {{"mode", LocalizationModeName(mode)},
          {"ate_rmse_m", error.ate_rmse_m},
          {"ate_max_m", error.ate_max_m},
          {"rpe_10m_m", error.rpe_10m_m ? nlohmann::json(*error.rpe_10m_m) : nlohmann::json()},
          {"drift_percent", error.drift_percent}};
}

}  // namespace autoscan::trial

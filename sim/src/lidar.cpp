#include "autoscan/sim/lidar.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world.h"

namespace autoscan::sim {
namespace {

// SplitMix64: a counter-based generator, so each ray's noise depends only on its key.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

// The standard normal quantile (inverse CDF) for p in (0, 1), by P. J. Acklam's rational
// approximations (relative error below 1.2e-9): one polynomial ratio in the central 95 %, and one
// in sqrt(-2 log p) in each tail, so most draws need no logarithm or cosine (Box-Muller needs
// both for every draw, and they were a tenth of the LiDAR's time outside Bullet).
double NormalQuantile(double p) {
  constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01, -1.328068155288572e+01};
  constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
  constexpr double kTail = 0.02425;
  const auto tail = [&](double q) {  // the lower tail's quantile, q = sqrt(-2 log p)
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  if (p < kTail) return tail(std::sqrt(-2.0 * std::log(p)));
  if (p > 1.0 - kTail) return -tail(std::sqrt(-2.0 * std::log(1.0 - p)));
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

// Ray (revolution, column, channel)'s key, from which its draws come.
std::uint64_t RayKey(std::uint64_t seed, std::uint64_t revolution, int column, int channel) {
  return Mix(seed ^ Mix(revolution ^ Mix((static_cast<std::uint64_t>(column) << 16) ^
                                         static_cast<std::uint64_t>(channel))));
}

// The ray's standard normal draw, by inversion of a uniform strictly inside (0, 1): the largest
// 53-bit value plus one half would round up to 1 (an infinite quantile), so the top is held just
// below it.
double GaussianOf(std::uint64_t key) {
  return NormalQuantile(
      std::min((static_cast<double>(Mix(key) >> 11) + 0.5) * 0x1.0p-53, 1.0 - 0x1.0p-53));
}

// The ray's uniform draw in [0, 1), for dropout: drawn only where a dropout can happen.
double UniformOf(std::uint64_t key) { return Unit(Mix(key + 1)); }

}  // namespace

Eigen::Isometry3d LidarMount(const LidarSpec& spec, const RobotModel& robot) {
  if (spec.mount_pose) return *spec.mount_pose;
  if (robot.FindLink(spec.mount_link) == nullptr) {
    throw InputError(spec.source + ": mount.link = '" + spec.mount_link + "': the robot (" +
                     robot.source_file +
                     ") has no such link; name one of its links or give mount.position");
  }
  return robot.LinkPoseInRoot(spec.mount_link);
}

Lidar::Lidar(const World& world, const LidarSpec& spec, int threads)
    : world_(world), spec_(spec), caster_(world, threads) {
  spec_.Validate();
  const int columns = spec_.ColumnsPerRevolution();
  const std::size_t channels = spec_.channels.size();
  directions_.resize(static_cast<std::size_t>(columns) * channels);
  azimuths_.resize(directions_.size());
  for (int c = 0; c < columns; ++c) {
    for (std::size_t i = 0; i < channels; ++i) {
      const LidarChannel& ch = spec_.channels[i];
      double az =
          std::fmod(c * spec_.horizontal_resolution + ch.azimuth_offset, 2.0 * std::numbers::pi);
      if (az < 0) az += 2.0 * std::numbers::pi;
      const std::size_t k = static_cast<std::size_t>(c) * channels + i;
      azimuths_[k] = static_cast<float>(az);
      directions_[k] =
          Eigen::Vector3d(std::cos(ch.elevation) * std::cos(az),
                          std::cos(ch.elevation) * std::sin(az), std::sin(ch.elevation))
              .cast<float>();
    }
  }
}

Lidar::~Lidar() = default;

int Lidar::threads() const { return caster_.threads(); }

void Lidar::CastSegments(std::uint64_t index, const std::vector<Segment>& segments,
                         LidarScan& out) {
  if (segments.empty()) return;
  const std::size_t channels = spec_.channels.size();
  const std::size_t begin = static_cast<std::size_t>(segments.front().first) * channels;
  const std::size_t end = static_cast<std::size_t>(segments.back().last) * channels;
  struct Pose {
    Eigen::Matrix3f R;
    Eigen::Vector3f origin;
    double time;
  };
  std::vector<Pose> poses;
  poses.reserve(segments.size());
  segment_of_.assign(static_cast<std::size_t>(segments.back().last), 0);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& g = segments[s];
    poses.push_back({g.X_WL.linear().cast<float>(), g.X_WL.translation().cast<float>(), g.time});
    for (int c = g.first; c < g.last; ++c) segment_of_[static_cast<std::size_t>(c)] = s;
  }
  const auto pose_of = [&](std::size_t k) -> const Pose& {
    return poses[segment_of_[k / channels]];
  };
  const auto max_range = static_cast<float>(spec_.max_range);
  const auto& bodies = world_.bodies();
  returns_.resize(end - begin);
  // Ray i's return: its noise and dropout depend only on its key, so they are drawn on the
  // casting threads.
  const auto take = [&](int i, const RayHit& hit) {
    Return& r = returns_[static_cast<std::size_t>(i)];
    r.valid = false;
    if (hit.body < 0) return;
    const double true_range = static_cast<double>(hit.fraction) * spec_.max_range;
    if (true_range < spec_.min_range) return;
    const std::size_t k = begin + static_cast<std::size_t>(i);
    const int column = static_cast<int>(k / channels);
    const int channel = static_cast<int>(k % channels);
    const std::uint64_t key = RayKey(spec_.seed, index, column, channel);
    const double drop =
        spec_.dropout + (spec_.dropout_at_max_range - spec_.dropout) * true_range / spec_.max_range;
    if (drop > 0.0 && UniformOf(key) < drop) return;
    const double range = true_range + spec_.range_noise * GaussianOf(key);
    if (range <= 0.0) return;
    const Pose& pose = pose_of(k);
    LidarPoint& p = r.point;
    p.p_L = directions_[k] * static_cast<float>(range);
    p.p_W = pose.R * p.p_L + pose.origin;
    p.range = static_cast<float>(range);
    p.azimuth = azimuths_[k];
    p.intensity = std::abs((pose.R * directions_[k]).dot(hit.normal));
    p.ring = static_cast<std::uint16_t>(channel);
    p.time = pose.time;
    p.label = bodies[static_cast<std::size_t>(hit.body)].semantic;
    r.valid = true;
  };
  caster_.Cast(
      static_cast<int>(end - begin),
      [&](int first, int last, Ray* rays) {
        for (int i = first; i < last; ++i) {
          const std::size_t k = begin + static_cast<std::size_t>(i);
          const Pose& pose = pose_of(k);
          rays[i - first] = {pose.origin, pose.origin + pose.R * (directions_[k] * max_range)};
        }
      },
      [&](int first, int last, const RayHit* hits) {
        for (int i = first; i < last; ++i) take(i, hits[i - first]);
      });
  out.rays += end - begin;
  for (const Return& r : returns_) {
    if (r.valid) out.points.push_back(r.point);
  }
}

void Lidar::Sweep(const Eigen::Isometry3d& X_WL, double time, LidarScan& out) {
  out.points.clear();
  out.rays = 0;
  out.index = sweeps_;
  out.start_time = out.end_time = time;
  // Sweeps draw from their own key space so that they never repeat a revolution's noise.
  CastSegments(~sweeps_, {{0, spec_.ColumnsPerRevolution(), X_WL, time}}, out);
  ++sweeps_;
}

bool Lidar::Update(const Eigen::Isometry3d& X_WL, double time) {
  const int columns = spec_.ColumnsPerRevolution();
  const double column_period = 1.0 / (spec_.rotation_hz * columns);
  if (!started_) {
    started_ = true;
    start_time_ = time;
    current_ = {};
    current_.start_time = time;
  }
  bool finished = false;
  // Column j of revolution r falls due at start + (r * columns + j) * period.
  while (true) {
    const double due =
        start_time_ + (static_cast<double>(revolution_) * columns + next_column_) * column_period;
    if (due > time + 1e-12) break;
    // Every column due by now, up to the end of this revolution, is cast from this pose.
    const double until =
        (time - start_time_) / column_period - static_cast<double>(revolution_) * columns;
    // At least the column found due above: rounding in `until` must never stall the loop.
    const int last =
        std::clamp(static_cast<int>(std::floor(until + 1e-9)) + 1, next_column_ + 1, columns);
    if (next_column_ == 0) current_.start_time = time;
    pending_.push_back({next_column_, last, X_WL, time});
    current_.end_time = time;
    next_column_ = last;
    if (next_column_ == columns) {
      // The static world does not change between steps: the revolution's columns are cast in
      // one batch at its end, each from the pose and time of the step it fell due in.
      CastSegments(revolution_, pending_, current_);
      pending_.clear();
      current_.index = revolution_;
      std::swap(finished_, current_);
      current_.points.clear();
      current_.rays = 0;
      ++revolution_;
      next_column_ = 0;
      finished = true;
    }
  }
  return finished;
}

}  // namespace autoscan::sim

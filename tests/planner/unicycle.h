#pragma once
// A kinematic unicycle driven by a tracker at 50 Hz, for the trackers' plain-function tests.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "autoscan/planner/tracker.h"

namespace autoscan::planner::test {

// A circle of `radius` from (0, 0) heading +x, counter-clockwise, points `step` apart.
inline std::vector<Eigen::Vector2d> Circle(double radius, double step) {
  std::vector<Eigen::Vector2d> path;
  const int n = static_cast<int>(2 * std::numbers::pi * radius / step);
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * std::numbers::pi * i / n - std::numbers::pi / 2;  // from (0, -R), CCW
    path.emplace_back(radius * std::cos(a), radius * std::sin(a) + radius);
  }
  return path;
}

// Drives the unicycle; returns the largest and RMS cross-track error once the robot has covered
// `settle` metres.
template <class Tracker>
std::pair<double, double> DriveUnicycle(Tracker& tracker, TrackerPose pose, double seconds,
                                        double settle) {
  double max_error = 0, sum2 = 0, travelled = 0;
  int n = 0;
  const double dt = 0.02;
  for (double t = 0; t < seconds; t += dt) {
    const TrackerCommand c = tracker.Compute(pose);
    if (c.arrived) break;
    pose.p +=
        c.v * dt *
        Eigen::Vector2d(std::cos(pose.yaw + 0.5 * c.w * dt), std::sin(pose.yaw + 0.5 * c.w * dt));
    pose.yaw += c.w * dt;
    travelled += c.v * dt;
    if (travelled > settle) {
      const double e = CrossTrackError(tracker.path(), pose.p);
      max_error = std::max(max_error, e);
      sum2 += e * e;
      ++n;
    }
  }
  return {max_error, n > 0 ? std::sqrt(sum2 / n) : 0.0};
}

}  // namespace autoscan::planner::test

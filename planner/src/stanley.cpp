#include "autoscan/planner/stanley.h"

#include <algorithm>
#include <cmath>

#include "autoscan/core/pose.h"

namespace autoscan::planner {

double PathCurvatureAt(const std::vector<Eigen::Vector2d>& path, std::size_t i) {
  if (i + 2 >= path.size()) return 0.0;
  const double turn = core::WrapAngle(PathHeadingAt(path, i + 1) - PathHeadingAt(path, i));
  const double length = 0.5 * ((path[i + 1] - path[i]).norm() + (path[i + 2] - path[i + 1]).norm());
  return length > 1e-9 ? turn / length : 0.0;
}

Stanley::Stanley(std::vector<Eigen::Vector2d> path, const StanleyParams& params)
    : path_(std::move(path)), params_(params) {
  CheckTrackerPath(path_);
  params_.Validate();
}

TrackerCommand Stanley::Compute(const TrackerPose& pose, const PointIndex* obstacles) {
  const TrackerParams& r = params_.regulation;
  TrackerCommand c;
  const double remaining_to_end = (path_.back() - pose.p).norm();
  // The projection onto the path (a lookahead of 0), from the segment the robot was on.
  c.target = LookaheadPoint(path_, pose.p, 0.0, progress_, &progress_);
  c.progress = progress_;
  if (progress_ + 2 >= path_.size() && remaining_to_end < r.goal_tolerance) {
    c.arrived = true;
    return c;
  }
  c.remaining = RemainingAlong(path_, progress_, pose.p);
  const double path_heading = PathHeadingAt(path_, progress_);
  const double heading_error =
      core::WrapAngle(path_heading - pose.yaw);  // > 0: the path heads left
  if (turn_.Turn(heading_error, pose, obstacles, r, c)) return c;
  // Cross-track error, > 0 with the robot left of the path.
  const Eigen::Vector2d left(-std::sin(path_heading), std::cos(path_heading));
  const double e = (pose.p - c.target).dot(left);
  const double kappa = PathCurvatureAt(path_, progress_);
  // The law at the speed the path allows, then the speed the commanded arc allows (a robot off
  // the path turns tighter than the path), on the same arc; beyond the largest yaw rate, slower
  // along it (as the pure pursuit regulates).
  const double v = RegulatedSpeed(kappa, c.remaining, r);
  const double delta = heading_error - std::atan2(params_.gain * e, params_.softening + v);
  c.curvature = (v * kappa + params_.heading_gain * delta) / v;
  c.v = std::min(v, RegulatedSpeed(c.curvature, c.remaining, r));
  c.w = c.v * c.curvature;
  if (std::abs(c.w) > r.max_yaw_rate) {
    c.v *= r.max_yaw_rate / std::abs(c.w);
    c.w = std::copysign(r.max_yaw_rate, c.w);
  }
  StopIfBlocked(pose, obstacles, r, c);
  return c;
}

}  // namespace autoscan::planner

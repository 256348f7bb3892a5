#include "autoscan/planner/tracker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// Projection of p onto segment [a, b] as a fraction in [0, 1].
double Project(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double n = ab.squaredNorm();
  return n > 0.0 ? std::clamp((p - a).dot(ab) / n, 0.0, 1.0) : 0.0;
}

}  // namespace

double LookaheadDistance(double speed, const TrackerParams& p) {
  return std::clamp(std::abs(speed) * p.lookahead_time, p.min_lookahead, p.max_lookahead);
}

double PursuitCurvature(const Eigen::Vector2d& t) {
  const double l2 = t.squaredNorm();
  return l2 > 1e-12 ? 2.0 * t.y() / l2 : 0.0;
}

double CrossTrackError(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double s = Project(path[i], path[i + 1], q);
    best = std::min(best, (path[i] + s * (path[i + 1] - path[i]) - q).norm());
  }
  if (path.size() == 1) best = (path[0] - q).norm();
  return best;
}

Eigen::Vector2d LookaheadPoint(const std::vector<Eigen::Vector2d>& path,
                               const Eigen::Vector2d& position, double lookahead, std::size_t from,
                               std::size_t* segment) {
  // The nearest projection at or after `from`, searched over the next few metres of path so
  // that a path passing near itself later is not jumped to.
  std::size_t best_segment = std::min(from, path.size() - 2);
  double best_s = 0.0, best_d = std::numeric_limits<double>::infinity(), walked = 0.0;
  for (std::size_t i = best_segment; i + 1 < path.size(); ++i) {
    const double s = Project(path[i], path[i + 1], position);
    const double d = (path[i] + s * (path[i + 1] - path[i]) - position).norm();
    if (d < best_d) {
      best_d = d;
      best_segment = i;
      best_s = s;
    }
    // Search on while the path beyond the first segment is still within reach.
    if (i > from) walked += (path[i + 1] - path[i]).norm();
    if (walked > 2.0 * lookahead + best_d + 1.0) break;
  }
  if (segment != nullptr) *segment = best_segment;
  // Walk `lookahead` along the path from the projection.
  Eigen::Vector2d at = path[best_segment] + best_s * (path[best_segment + 1] - path[best_segment]);
  double left = lookahead;
  for (std::size_t i = best_segment; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d next = path[i + 1];
    const double d = (next - at).norm();
    if (d >= left) return d > 0.0 ? at + (next - at) * (left / d) : at;  // lookahead 0: at
    left -= d;
    at = next;
  }
  return path.back();
}

double RegulatedSpeed(double curvature, double remaining, const TrackerParams& p) {
  double v = p.speed;
  const double radius = std::abs(curvature) > 1e-9 ? 1.0 / std::abs(curvature) : 1e9;
  if (radius < p.slow_radius) v *= radius / p.slow_radius;
  if (remaining < p.approach_distance) v = std::min(v, p.speed * remaining / p.approach_distance);
  return std::max(v, std::min(p.min_speed, p.speed));
}

AlongClearance ClearanceAlong(const TrackerPose& pose, const PointIndex* obstacles,
                              double half_width, double reach) {
  AlongClearance c{reach, reach};
  if (obstacles == nullptr || obstacles->size() == 0) return c;
  const Eigen::Vector2d heading(std::cos(pose.yaw), std::sin(pose.yaw));
  const Eigen::Vector2d left(-heading.y(), heading.x());
  const Eigen::Vector3f centre(static_cast<float>(pose.p.x()), static_cast<float>(pose.p.y()),
                               0.0f);
  for (const std::size_t i : obstacles->Radius(centre, static_cast<float>(reach))) {
    const Eigen::Vector2d d = obstacles->points()[i].head<2>().cast<double>() - pose.p;
    if (std::abs(d.dot(left)) > half_width) continue;
    const double along = d.dot(heading);
    if (along >= 0) {
      c.ahead = std::min(c.ahead, along);
    } else {
      c.behind = std::min(c.behind, -along);
    }
  }
  return c;
}

int EscapeDirection(const TrackerPose& pose, const PointIndex* obstacles, double half_width,
                    double reach) {
  const AlongClearance c = ClearanceAlong(pose, obstacles, half_width, reach);
  return c.behind < c.ahead ? 1 : -1;
}

double PathHeadingAt(const std::vector<Eigen::Vector2d>& path, std::size_t i) {
  const Eigen::Vector2d d =
      path[std::min(i + 1, path.size() - 1)] - path[std::min(i, path.size() - 2)];
  return std::atan2(d.y(), d.x());
}

void CheckTrackerPath(const std::vector<Eigen::Vector2d>& path) {
  if (path.size() < 2) throw PlannerInputError("tracker: a path needs at least 2 points");
  for (const Eigen::Vector2d& q : path) {
    if (!q.allFinite()) throw PlannerInputError("tracker: the path has a non-finite point");
  }
}

double RemainingAlong(const std::vector<Eigen::Vector2d>& path, std::size_t segment,
                      const Eigen::Vector2d& position) {
  double remaining = (path[segment + 1] - position).norm();
  for (std::size_t i = segment + 1; i + 1 < path.size(); ++i) {
    remaining += (path[i + 1] - path[i]).norm();
  }
  return remaining;
}

void StopIfBlocked(const TrackerPose& pose, const PointIndex* obstacles, const TrackerParams& p,
                   TrackerCommand& c) {
  if (obstacles == nullptr || obstacles->size() == 0 || !(p.collision_time > 0)) return;
  const double v = c.v, w = c.w;
  const Eigen::Rotation2Dd R_WR(pose.yaw);
  const int steps = 10;
  for (int k = 1; k <= steps; ++k) {
    const double t = p.collision_time * k / steps;
    const double yaw = w * t;
    const Eigen::Vector2d local =
        std::abs(w) > 1e-9 ? Eigen::Vector2d(v / w * std::sin(yaw), v / w * (1.0 - std::cos(yaw)))
                           : Eigen::Vector2d(v * t, 0.0);
    const Eigen::Vector2d q = pose.p + R_WR * local;
    // The index holds obstacle points flattened to z = 0 (see the header).
    float d = 0.0f;
    obstacles->Nearest(Eigen::Vector3f(static_cast<float>(q.x()), static_cast<float>(q.y()), 0.0f),
                       &d);
    if (d < p.collision_radius) {
      c.blocked = true;
      c.v = 0.0;
      c.w = 0.0;
      return;
    }
  }
}

bool TurnInPlace::Turn(double toward, const TrackerPose& pose, const PointIndex* obstacles,
                       const TrackerParams& p, TrackerCommand& c) {
  if (std::abs(toward) <= p.rotate_angle) {
    anchor_.reset();
    return false;
  }
  c.rotating = true;
  c.w = std::copysign(p.rotate_speed, toward);
  c.v = Speed(pose, obstacles, p);
  return true;
}

double TurnInPlace::Speed(const TrackerPose& pose, const PointIndex* obstacles,
                          const TrackerParams& p) {
  if (p.rotate_clearance > 0) {
    const double r = p.rotate_clearance;
    const AlongClearance near = ClearanceAlong(pose, obstacles, r, 2.0 * r);
    const bool away_backwards = near.ahead < r && near.behind > near.ahead && near.behind >= r;
    const bool away_forwards = near.behind < r && near.ahead > near.behind && near.ahead >= r;
    if (away_backwards || away_forwards) {
      anchor_ = pose.p;  // the turn goes on from where the move away took it
      return away_forwards ? p.escape_speed : -p.escape_speed;
    }
  }
  if (!anchor_) start_ = pose.t;
  if (!anchor_ || pose.t - start_ < p.rotate_hold_after) {
    anchor_ = pose.p;  // braking from the drive before: not pulled back
    return 0.0;
  }
  const Eigen::Vector2d heading(std::cos(pose.yaw), std::sin(pose.yaw));
  const double behind_anchor = (*anchor_ - pose.p).dot(heading);
  return std::clamp(p.rotate_hold_gain * behind_anchor, -p.rotate_hold_speed, p.rotate_hold_speed);
}

PurePursuit::PurePursuit(std::vector<Eigen::Vector2d> path, const TrackerParams& params)
    : path_(std::move(path)), params_(params) {
  CheckTrackerPath(path_);
  params_.Validate();
}

TrackerCommand PurePursuit::Compute(const TrackerPose& pose, const PointIndex* obstacles) {
  TrackerCommand c;
  const double remaining_to_end = (path_.back() - pose.p).norm();
  c.lookahead = LookaheadDistance(params_.speed, params_);
  c.target = LookaheadPoint(path_, pose.p, c.lookahead, progress_, &progress_);
  c.progress = progress_;
  if (progress_ + 2 >= path_.size() && remaining_to_end < params_.goal_tolerance) {
    c.arrived = true;
    return c;
  }
  // Remaining path length from the projection: the approach regulation, and progress for callers.
  const double remaining = RemainingAlong(path_, progress_, pose.p);
  c.remaining = remaining;
  const Eigen::Rotation2Dd R_WR(pose.yaw);
  const Eigen::Vector2d target_R = R_WR.inverse() * (c.target - pose.p);
  const double bearing = std::atan2(target_R.y(), target_R.x());
  // The path heads away (or starts behind): turn toward it first.
  if (turn_.Turn(bearing, pose, obstacles, params_, c)) return c;
  c.curvature = PursuitCurvature(target_R);
  c.v = RegulatedSpeed(c.curvature, std::min(remaining, remaining_to_end + c.lookahead), params_);
  c.w = std::clamp(c.v * c.curvature, -params_.max_yaw_rate, params_.max_yaw_rate);
  c.v = std::abs(c.curvature) > 1e-9 ? std::min(c.v, std::abs(c.w / c.curvature)) : c.v;
  StopIfBlocked(pose, obstacles, params_, c);
  return c;
}

}  // namespace autoscan::planner

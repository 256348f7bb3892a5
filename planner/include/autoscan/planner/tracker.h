#pragma once
/// Path tracking: pure pursuit (Coulter 1992) with the regulations of nav2's Regulated Pure
/// Pursuit: lookahead scaled with speed and clamped, speed cut on tight curves and near the goal,
/// rotation in place toward a path that starts behind, and a forward collision check.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/planner/point_index.h"

namespace autoscan::planner {

/// The regulated pure pursuit's params. Key, unit, range, meaning and source of each:
/// TrackerParamTable().
struct TrackerParams {
  double speed = 1.0;
  double lookahead_time = 1.2;
  double min_lookahead = 0.6;
  double max_lookahead = 2.5;
  double slow_radius = 1.5;
  double min_speed = 0.2;
  double approach_distance = 1.5;
  double goal_tolerance = 0.25;
  double rotate_angle = 0.8;
  double rotate_speed = 0.8;
  /// Turning in place with an obstacle point closer than this ahead of or behind the robot's
  /// centre (within this of its centre line), it also drives away from it, as long as the other
  /// side is clearer: skid steer slides while it turns, downhill on a slope.
  double rotate_clearance = 0.9;
  double escape_speed = 0.3;
  /// Turning in place, the robot is held where it stopped: skid steer on a side slope walks
  /// along its heading while it turns (0.3 m/s on hills' 12 degree side slope). Once the turn is
  /// rotate_hold_after old (a robot that was driving has braked by then), a forward speed of
  /// rotate_hold_gain x the distance behind that point (ahead: backwards), at most
  /// rotate_hold_speed, cancels the walk.
  double rotate_hold_after = 0.5;
  double rotate_hold_gain = 4.0;
  double rotate_hold_speed = 0.5;
  double max_yaw_rate = 1.5;
  double collision_time = 1.0;
  double collision_radius = 0.45;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of TrackerParams.
const core::ParamTable<TrackerParams>& TrackerParamTable();

/// A planar robot pose: position [m] and heading [rad].
struct TrackerPose {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  double t = 0.0;  // when the robot was there [s]
};

struct TrackerCommand {
  double v = 0.0, w = 0.0;                           // forward speed [m/s] and yaw rate [rad/s]
  double curvature = 0.0;                            // of the pursuit arc [1/m]
  double lookahead = 0.0;                            // distance used [m]
  Eigen::Vector2d target = Eigen::Vector2d::Zero();  // the lookahead point
  std::size_t progress = 0;                          // index of the path segment the robot is on
  double remaining = 0.0;  // path length left from the robot's segment [m] (0 once arrived)
  bool rotating = false;   // turning in place toward the path
  bool blocked = false;    // the forward check found an obstacle: stopped
  bool arrived = false;    // within goal_tolerance of the end: stopped
};

/// Lookahead distance for a speed: speed x lookahead_time clamped to [min, max].
double LookaheadDistance(double speed, const TrackerParams& params);
/// Pure pursuit curvature to a point given in the robot frame: 2 y / l^2 (Coulter 1992).
double PursuitCurvature(const Eigen::Vector2d& target_in_robot);
/// The point `lookahead` metres ahead along the path from the projection of `position` onto
/// the path at or after segment `from`; the end of the path when it is shorter. `segment` gets
/// the index of the segment the projection lies on.
Eigen::Vector2d LookaheadPoint(const std::vector<Eigen::Vector2d>& path,
                               const Eigen::Vector2d& position, double lookahead, std::size_t from,
                               std::size_t* segment);
/// Distance from a point to the path (the nearest segment) [m].
double CrossTrackError(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& position);
/// Speed after the regulations: curvature (v x r / slow_radius below slow_radius) and approach
/// (v x remaining / approach_distance within approach_distance), never below min_speed.
double RegulatedSpeed(double curvature, double remaining, const TrackerParams& params);

/// The nearest obstacle points (flattened to z = 0) ahead of and behind the robot's centre, along
/// its heading, among those within `half_width` of its centre line and `reach` of its centre;
/// `reach` where there is none.
struct AlongClearance {
  double ahead = 0.0, behind = 0.0;  // [m]
};
AlongClearance ClearanceAlong(const TrackerPose& pose, const PointIndex* obstacles,
                              double half_width, double reach);
/// Which way to back out of a stall: -1 (reverse) unless an obstacle point lies closer behind
/// the robot than ahead of it (ClearanceAlong); then +1. Reverse when there are no obstacles.
int EscapeDirection(const TrackerPose& pose, const PointIndex* obstacles, double half_width,
                    double reach);

/// Heading of the path's segment `i` (the last one past the end) [rad].
double PathHeadingAt(const std::vector<Eigen::Vector2d>& path, std::size_t i);
/// Throws PlannerInputError for a path with fewer than 2 points or a non-finite one.
void CheckTrackerPath(const std::vector<Eigen::Vector2d>& path);
/// Path length from `position` to the end: to the end of segment `segment`, then along the rest
/// [m].
double RemainingAlong(const std::vector<Eigen::Vector2d>& path, std::size_t segment,
                      const Eigen::Vector2d& position);
/// The forward check: stops the command (blocked, v = w = 0) when the arc it drives in
/// collision_time passes within collision_radius of an obstacle point (flattened to z = 0; none
/// when `obstacles` is null).
void StopIfBlocked(const TrackerPose& pose, const PointIndex* obstacles,
                   const TrackerParams& params, TrackerCommand& command);

/// Turning in place toward a path that heads away: the forward speed that moves away from an
/// obstacle too near ahead or behind, else holds the robot where it stopped (the rotate_* and
/// escape_speed params). Keeps the turn's anchor between calls: Reset() once it drives again.
class TurnInPlace {
 public:
  /// Whether the path heads more than rotate_angle away (`toward` [rad], > 0 to the left); then
  /// `command` turns in place toward it (rotating, the yaw rate, the forward speed). Otherwise
  /// the robot drives: the turn is over.
  bool Turn(double toward, const TrackerPose& pose, const PointIndex* obstacles,
            const TrackerParams& params, TrackerCommand& command);

 private:
  double Speed(const TrackerPose& pose, const PointIndex* obstacles, const TrackerParams& params);

  std::optional<Eigen::Vector2d> anchor_;  // where the robot stopped in the current turn
  double start_ = 0.0;                     // when that turn began [s]
};

/// Keeps the robot's progress along one path between calls (so a path that crosses itself is
/// followed in order). Throws PlannerInputError for a path with fewer than 2 points or bad params.
class PurePursuit {
 public:
  PurePursuit(std::vector<Eigen::Vector2d> path, const TrackerParams& params = {});
  /// The command for the current pose. `obstacles` (may be null) feeds the forward check: the
  /// obstacle points the robot could hit (between the ground and its height), flattened to z = 0.
  TrackerCommand Compute(const TrackerPose& pose, const PointIndex* obstacles = nullptr);
  const std::vector<Eigen::Vector2d>& path() const { return path_; }

 private:
  std::vector<Eigen::Vector2d> path_;
  TrackerParams params_;
  std::size_t progress_ = 0;
  TurnInPlace turn_;
};

}  // namespace autoscan::planner

#pragma once
/// Stanley's path tracking law (Thrun et al. 2006, "Stanley: The Robot that Won the DARPA Grand
/// Challenge", J. Field Robotics 23(9), Sec. 9.2; the softening of Hoffmann et al. 2007,
/// "Autonomous Automobile Trajectory Tracking for Off-Road Driving", ACC) for a skid-steer base.
/// The car's law steers the front wheels by delta = psi + atan(k e / (k_soft + v)) (psi the
/// heading error, e the cross-track error at the front axle); a skid-steer base has no steering
/// angle, so it commands the yaw rate w = v kappa + k_h delta (ours): the path's curvature as
/// feed-forward, and delta decaying at the rate k_h. With e measured at the robot's centre the
/// error then falls as e' = -v sin(atan(k e / (k_soft + v))), at about k v / (k_soft + v) per
/// second. The speed regulations, the turn in place, its hold and the forward check are the
/// pure pursuit's (tracker.h). docs/tracker.md.

#include <Eigen/Core>
#include <vector>

#include "autoscan/core/params.h"
#include "autoscan/planner/point_index.h"
#include "autoscan/planner/tracker.h"

namespace autoscan::planner {

/// Stanley's params. Key, unit, range, meaning and source of each: StanleyParamTable().
struct StanleyParams {
  double gain = 1.0;          // k [1/s]
  double softening = 0.5;     // k_soft [m/s]
  double heading_gain = 4.0;  // k_h [1/s]
  /// The regulations shared with the pure pursuit (speed, slow-down, goal, turn in place, hold,
  /// forward check, largest yaw rate), under the same keys; its lookahead fields are unused.
  TrackerParams regulation;

  /// Throws PlannerInputError naming the key, the value and the rule.
  void Validate() const;
};
/// Key, unit, valid range, meaning and source of every field of StanleyParams.
const core::ParamTable<StanleyParams>& StanleyParamTable();

/// The path's curvature at segment `i`: its heading change to the next segment over their mean
/// length [1/m], positive to the left; 0 on the last segment.
double PathCurvatureAt(const std::vector<Eigen::Vector2d>& path, std::size_t i);

/// Keeps the robot's progress along one path between calls. Throws PlannerInputError for a path
/// with fewer than 2 points or bad params.
class Stanley {
 public:
  Stanley(std::vector<Eigen::Vector2d> path, const StanleyParams& params = {});
  /// The command for the current pose; `obstacles` as PurePursuit::Compute's.
  TrackerCommand Compute(const TrackerPose& pose, const PointIndex* obstacles = nullptr);
  const std::vector<Eigen::Vector2d>& path() const { return path_; }

 private:
  std::vector<Eigen::Vector2d> path_;
  StanleyParams params_;
  std::size_t progress_ = 0;
  TurnInPlace turn_;
};

}  // namespace autoscan::planner

#pragma once
/// A route known in advance (a coverage route) driven leg by leg: each leg's end is the target of
/// the plans until it is reached or given up, its path the route from where the robot is.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace autoscan::planner {

class RouteLegs {
 public:
  /// Legs of `leg` metres along `route` (the last one shorter). Throws PlannerInputError for a
  /// route of fewer than 2 points or a leg that is not positive.
  RouteLegs(std::vector<Eigen::Vector3f> route, double leg);

  struct Leg {
    Eigen::Vector3f end = Eigen::Vector3f::Zero();
    std::vector<Eigen::Vector3f> path;  // the robot, then the route on to the leg's end
    double length = 0.0;                // of `path` [m]
  };
  /// The current leg, after skipping those whose end lies within `reach` of the robot (as
  /// Advance() does); none when the route is driven to its end. The robot's place on the route is
  /// the point nearest it within a few metres ahead of its last place (never back, never past the
  /// leg's end).
  std::optional<Leg> Current(const Eigen::Vector3f& robot, double reach);
  /// The current leg's end was reached or given up: on to the next, from that end.
  void Advance();
  /// The ends of the current leg and the `count` - 1 after it.
  std::vector<Eigen::Vector3f> Upcoming(std::size_t count) const;

  const std::vector<Eigen::Vector3f>& points() const { return route_; }
  std::size_t legs() const { return ends_.size(); }
  std::size_t driven() const { return next_; }
  double length() const { return along_.back(); }

 private:
  // The point of the route nearest p from arc length `lo` to `hi`, as an arc length.
  double NearestAlong(const Eigen::Vector3f& p, double lo, double hi) const;
  Eigen::Vector3f At(double s) const;

  std::vector<Eigen::Vector3f> route_;
  std::vector<double> along_;  // arc length at each route point (horizontal)
  std::vector<double> ends_;   // each leg's end, as an arc length
  std::size_t next_ = 0;       // the current leg
  double progress_ = 0.0;      // the robot's place on the route, as an arc length
};

}  // namespace autoscan::planner

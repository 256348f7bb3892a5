#pragma once
// A closed polyline parametrised by arc length: the offset contours the Fermat spiral walks.

#include <Eigen/Core>
#include <vector>

namespace autoscan::planner {

class ClosedPolyline {
 public:
  /// The corners in order; the last joins the first. Repeated corners are dropped.
  explicit ClosedPolyline(std::vector<Eigen::Vector2d> corners);

  double length() const { return length_; }
  const std::vector<Eigen::Vector2d>& corners() const { return corners_; }
  /// The point at arc length s from the first corner (s taken modulo the length).
  Eigen::Vector2d At(double s) const;
  /// The arc length of the point nearest p; `distance` (may be null) gets how far it is.
  double Nearest(const Eigen::Vector2d& p, double* distance = nullptr) const;
  /// s taken modulo the length, in [0, length).
  double Wrap(double s) const;
  /// Appends the points from arc length s over `along` metres, forward (along > 0) or backward,
  /// both ends and every corner passed included.
  void Walk(double s, double along, std::vector<Eigen::Vector2d>& out) const;

 private:
  std::vector<Eigen::Vector2d> corners_;
  std::vector<double> start_;  // arc length at each corner; start_[0] = 0
  double length_ = 0.0;
};

/// The pair of nearest points of two polylines, as arc lengths on each, and their distance.
struct NearestPair {
  double on_a = 0.0, on_b = 0.0, distance = 0.0;
};
NearestPair Nearest(const ClosedPolyline& a, const ClosedPolyline& b);

}  // namespace autoscan::planner

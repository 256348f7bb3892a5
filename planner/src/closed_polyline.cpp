#include "closed_polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autoscan::planner {

ClosedPolyline::ClosedPolyline(std::vector<Eigen::Vector2d> corners) {
  for (const Eigen::Vector2d& c : corners) {
    if (corners_.empty() || (c - corners_.back()).norm() > 1e-9) corners_.push_back(c);
  }
  while (corners_.size() > 1 && (corners_.back() - corners_.front()).norm() <= 1e-9) {
    corners_.pop_back();
  }
  start_.reserve(corners_.size());
  for (std::size_t i = 0; i < corners_.size(); ++i) {
    start_.push_back(length_);
    length_ += (corners_[(i + 1) % corners_.size()] - corners_[i]).norm();
  }
}

double ClosedPolyline::Wrap(double s) const {
  if (length_ <= 0.0) return 0.0;
  s = std::fmod(s, length_);
  return s < 0.0 ? s + length_ : s;
}

Eigen::Vector2d ClosedPolyline::At(double s) const {
  if (corners_.size() < 2) return corners_.empty() ? Eigen::Vector2d::Zero() : corners_[0];
  s = Wrap(s);
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(start_.begin(), start_.end(), s) - start_.begin()) -
      1;
  const Eigen::Vector2d& a = corners_[i];
  const Eigen::Vector2d& b = corners_[(i + 1) % corners_.size()];
  const double edge = (b - a).norm();
  return edge > 0.0 ? a + (b - a) * ((s - start_[i]) / edge) : a;
}

double ClosedPolyline::Nearest(const Eigen::Vector2d& p, double* distance) const {
  double best = std::numeric_limits<double>::infinity(), best_s = 0.0;
  for (std::size_t i = 0; i < corners_.size(); ++i) {
    const Eigen::Vector2d& a = corners_[i];
    const Eigen::Vector2d ab = corners_[(i + 1) % corners_.size()] - a;
    const double n2 = ab.squaredNorm();
    const double f = n2 > 0.0 ? std::clamp((p - a).dot(ab) / n2, 0.0, 1.0) : 0.0;
    const double d = (a + f * ab - p).norm();
    if (d < best) {
      best = d;
      best_s = start_[i] + f * std::sqrt(n2);
    }
  }
  if (distance) *distance = best;
  return Wrap(best_s);
}

void ClosedPolyline::Walk(double s, double along, std::vector<Eigen::Vector2d>& out) const {
  out.push_back(At(s));
  if (corners_.size() >= 2 && along != 0.0 && length_ > 0.0) {
    const double lo = std::min(s, s + along), hi = std::max(s, s + along);
    std::vector<std::pair<double, std::size_t>> passed;  // (arc length, corner)
    for (double lap = std::floor(lo / length_); lap <= std::floor(hi / length_); lap += 1.0) {
      for (std::size_t i = 0; i < corners_.size(); ++i) {
        const double at = lap * length_ + start_[i];
        if (at > lo && at < hi) passed.emplace_back(at, i);
      }
    }
    std::sort(passed.begin(), passed.end());
    if (along < 0.0) std::reverse(passed.begin(), passed.end());
    for (const auto& [at, i] : passed) out.push_back(corners_[i]);
  }
  out.push_back(At(s + along));
}

NearestPair Nearest(const ClosedPolyline& a, const ClosedPolyline& b) {
  NearestPair best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& corner : a.corners()) {
    double d = 0.0;
    const double on_b = b.Nearest(corner, &d);
    if (d < best.distance) best = {a.Nearest(corner), on_b, d};
  }
  for (const Eigen::Vector2d& corner : b.corners()) {
    double d = 0.0;
    const double on_a = a.Nearest(corner, &d);
    if (d < best.distance) best = {on_a, b.Nearest(corner), d};
  }
  return best;
}

}  // namespace autoscan::planner

#include "autoscan/planner/route_legs.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// The robot's place on the route is looked for this far ahead of the last one [m]: farther than
// it drives between two plans, near enough that a route passing the same place twice (round a
// hole and back) is not taken for its later pass.
constexpr double kWindow = 5.0;

float Flat(const Eigen::Vector3f& a, const Eigen::Vector3f& b) { return (a - b).head<2>().norm(); }

}  // namespace

RouteLegs::RouteLegs(std::vector<Eigen::Vector3f> route, double leg) : route_(std::move(route)) {
  if (route_.size() < 2) throw PlannerInputError("a route needs at least 2 points");
  if (!(leg > 0.0)) throw PlannerInputError("a route's legs must be longer than 0 m");
  along_.push_back(0.0);
  for (std::size_t i = 1; i < route_.size(); ++i) {
    along_.push_back(along_.back() + Flat(route_[i], route_[i - 1]));
  }
  for (double s = leg; s < along_.back(); s += leg) ends_.push_back(s);
  ends_.push_back(along_.back());
}

Eigen::Vector3f RouteLegs::At(double s) const {
  s = std::clamp(s, 0.0, along_.back());
  const std::size_t i = std::min<std::size_t>(
      route_.size() - 2,
      static_cast<std::size_t>(std::upper_bound(along_.begin(), along_.end(), s) - along_.begin()) -
          1);
  const double edge = along_[i + 1] - along_[i];
  const float f = edge > 0.0 ? static_cast<float>((s - along_[i]) / edge) : 0.0f;
  return route_[i] + f * (route_[i + 1] - route_[i]);
}

double RouteLegs::NearestAlong(const Eigen::Vector3f& p, double lo, double hi) const {
  double best = std::numeric_limits<double>::infinity(), best_s = lo;
  for (std::size_t i = 0; i + 1 < route_.size(); ++i) {
    if (along_[i + 1] < lo || along_[i] > hi) continue;
    const Eigen::Vector2f a = route_[i].head<2>(), ab = route_[i + 1].head<2>() - a;
    const float n2 = ab.squaredNorm();
    const float f = n2 > 0.0f ? std::clamp((p.head<2>() - a).dot(ab) / n2, 0.0f, 1.0f) : 0.0f;
    const double d = (a + f * ab - p.head<2>()).norm();
    const double s = std::clamp(along_[i] + f * (along_[i + 1] - along_[i]), lo, hi);
    if (d < best) {
      best = d;
      best_s = s;
    }
  }
  return best_s;
}

std::optional<RouteLegs::Leg> RouteLegs::Current(const Eigen::Vector3f& robot, double reach) {
  while (next_ < ends_.size() && Flat(At(ends_[next_]), robot) < reach) Advance();
  if (next_ >= ends_.size()) return std::nullopt;
  const double end = ends_[next_];
  progress_ = std::clamp(NearestAlong(robot, progress_, std::min(end, progress_ + kWindow)),
                         progress_, end);
  Leg leg;
  leg.end = At(end);
  leg.path.push_back(robot);
  for (std::size_t i = 0; i < route_.size(); ++i) {
    if (along_[i] > progress_ && along_[i] < end) leg.path.push_back(route_[i]);
  }
  leg.path.push_back(leg.end);
  for (std::size_t i = 1; i < leg.path.size(); ++i)
    leg.length += Flat(leg.path[i], leg.path[i - 1]);
  return leg;
}

void RouteLegs::Advance() {
  if (next_ >= ends_.size()) return;
  progress_ = std::max(progress_, ends_[next_]);
  ++next_;
}

std::vector<Eigen::Vector3f> RouteLegs::Upcoming(std::size_t count) const {
  std::vector<Eigen::Vector3f> ends;
  for (std::size_t k = next_; k < ends_.size() && ends.size() < count; ++k)
    ends.push_back(At(ends_[k]));
  return ends;
}

}  // namespace autoscan::planner

#include "autoscan/planner/refine.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {

double PolylineLength(const std::vector<Eigen::Vector3f>& polyline) {
  double total = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) total += (polyline[i] - polyline[i - 1]).norm();
  return total;
}

std::vector<Eigen::Vector3f> Resample(const std::vector<Eigen::Vector3f>& polyline, float step) {
  if (!(step > 0.0f)) throw PlannerInputError("resample step must be positive");
  std::vector<Eigen::Vector3f> out;
  if (polyline.empty()) return out;
  out.push_back(polyline.front());
  float carried = 0.0f;  // distance since the last sample
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Eigen::Vector3f a = polyline[i - 1], b = polyline[i];
    const float length = (b - a).norm();
    float at = step - carried;
    while (at <= length) {
      out.push_back(a + (b - a) * (at / length));
      at += step;
    }
    carried = length - (at - step);
  }
  if ((out.back() - polyline.back()).norm() > 1e-4f) out.push_back(polyline.back());
  return out;
}

std::vector<Eigen::Vector3f> CubicBSpline(const std::vector<Eigen::Vector3f>& control, float step) {
  if (control.size() < 2) throw PlannerInputError("a B-spline needs at least 2 control points");
  if (!(step > 0.0f)) throw PlannerInputError("B-spline step must be positive");
  const int n = static_cast<int>(control.size());
  const int degree = std::min(3, n - 1);
  // Clamped uniform knots: degree + 1 zeros, the interior, degree + 1 ones.
  std::vector<double> knots;
  const int interior = n - degree - 1;
  for (int i = 0; i <= degree; ++i) knots.push_back(0.0);
  for (int i = 1; i <= interior; ++i) knots.push_back(static_cast<double>(i) / (interior + 1));
  for (int i = 0; i <= degree; ++i) knots.push_back(1.0);
  const int samples = std::max(2, static_cast<int>(std::ceil(PolylineLength(control) / step)) + 1);
  std::vector<Eigen::Vector3f> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int s = 0; s < samples; ++s) {
    const double u = std::min(static_cast<double>(s) / (samples - 1), 1.0 - 1e-12);
    // The knot span holding u, then de Boor's recursion.
    int span = degree;
    while (span < n - 1 && knots[span + 1] <= u) ++span;
    std::vector<Eigen::Vector3d> d(degree + 1);
    for (int j = 0; j <= degree; ++j) d[j] = control[span - degree + j].cast<double>();
    for (int r = 1; r <= degree; ++r) {
      for (int j = degree; j >= r; --j) {
        const int i = span - degree + j;
        const double denom = knots[i + degree - r + 1] - knots[i];
        const double a = denom > 0 ? (u - knots[i]) / denom : 0.0;
        d[j] = (1.0 - a) * d[j - 1] + a * d[j];
      }
    }
    out.push_back(d[degree].cast<float>());
  }
  out.front() = control.front();
  out.back() = control.back();
  return out;
}

std::vector<Eigen::Vector3f> Shortcut(const std::vector<Eigen::Vector3f>& path, float step,
                                      const std::function<bool(const Eigen::Vector3f&)>& drivable) {
  if (!(step > 0.0f)) throw PlannerInputError("shortcut step must be positive");
  if (path.size() < 3) return path;
  const auto segment_drivable = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    const float length = (b - a).norm();
    for (float at = step; at < length; at += step) {
      if (!drivable(a + (b - a) * (at / length))) return false;
    }
    return true;
  };
  std::vector<Eigen::Vector3f> out = {path.front()};
  std::size_t from = 0;
  while (from + 1 < path.size()) {
    std::size_t to = from + 1;
    while (to + 1 < path.size() && segment_drivable(path[from], path[to + 1])) ++to;
    out.push_back(path[to]);
    from = to;
  }
  return out;
}

RefinedPath RefinePath(const std::vector<Eigen::Vector3f>& shortest,
                       const std::vector<Eigen::Vector3f>& candidates,
                       const std::vector<float>& dimension, const PointIndex& obstacles,
                       const PointIndex& ground, const RefineParams& p,
                       const std::function<bool(const Eigen::Vector3f&)>& drivable) {
  if (dimension.size() != candidates.size()) {
    throw PlannerInputError("refinement: give one dimension per candidate point");
  }
  RefinedPath fallback;
  fallback.points = shortest;
  fallback.length = PolylineLength(shortest);
  if (shortest.size() < 2) return fallback;
  std::vector<Eigen::Vector3f> samples = Resample(shortest, p.sample_step);
  // Under-scanned candidates near the path, lowest dimension first (ties by index).
  const PointIndex sample_index(samples);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    float d = 0.0f;
    if (dimension[i] < p.max_dimension && std::isfinite(dimension[i]) &&
        sample_index.Nearest(candidates[i], &d) >= 0 && d <= p.search_radius) {
      queue.push_back(i);
    }
  }
  std::stable_sort(queue.begin(), queue.end(),
                   [&](std::size_t a, std::size_t b) { return dimension[a] < dimension[b]; });
  // (arc position along the path, control point) of the pulled samples
  std::vector<std::pair<std::size_t, Eigen::Vector3f>> pulled;
  std::vector<bool> alive(samples.size(), true);
  std::size_t remaining = samples.size() - 2;  // the ends stay as they are
  alive.front() = alive.back() = false;
  for (const std::size_t q : queue) {
    if (remaining == 0) break;
    const Eigen::Vector3f& head = candidates[q];
    long closest = -1;
    float best = 0.0f;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      if (!alive[s]) continue;
      const float d = (samples[s] - head).norm();
      if (closest < 0 || d < best) {
        closest = static_cast<long>(s);
        best = d;
      }
    }
    const Eigen::Vector3f pc = samples[static_cast<std::size_t>(closest)];
    // Pulled across the ground only: the under-scanned point may sit high on a wall.
    const Eigen::Vector3f toward(head.x() - pc.x(), head.y() - pc.y(), 0.0f);
    const float distance = toward.norm();
    const Eigen::Vector3f control = distance > p.pull
                                        ? Eigen::Vector3f(pc + toward * (p.pull / distance))
                                        : Eigen::Vector3f(pc + toward);
    pulled.emplace_back(static_cast<std::size_t>(closest), control);
    for (std::size_t s = 0; s < samples.size(); ++s) {
      if (alive[s] && (samples[s] - pc).norm() < p.removal_radius) {
        alive[s] = false;
        --remaining;
      }
    }
  }
  // Unclaimed samples keep the path, one per control_step: the cubic's support spans three
  // of them, so corners are rounded over about three control steps. When the pulled curve
  // breaks a rule (a pull toward an under-scanned spot by a wall), the path's own samples alone
  // round its corners, at control_step and then at half of it.
  const auto fits = [&](const Eigen::Vector3f& q) {
    float to_obstacle = 1e30f, to_ground = 1e30f;
    if (obstacles.size() > 0) obstacles.Nearest(q, &to_obstacle);
    if (ground.size() > 0) ground.Nearest(q, &to_ground);
    return to_obstacle >= p.clearance && to_ground <= p.ground_reach && (!drivable || drivable(q));
  };
  const auto curve = [&](const std::vector<std::pair<std::size_t, Eigen::Vector3f>>& pulls,
                         const std::vector<bool>& kept, float spacing) {
    const auto every =
        std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(spacing / p.sample_step)));
    std::vector<std::pair<std::size_t, Eigen::Vector3f>> controls = pulls;
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const bool end = s == 0 || s + 1 == samples.size();
      if (end || (kept[s] && s % every == 0)) controls.emplace_back(s, samples[s]);
    }
    std::stable_sort(controls.begin(), controls.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    RefinedPath r;
    for (const auto& c : controls) r.control.push_back(c.second);
    r.points = CubicBSpline(r.control, p.sample_step);
    r.length = PolylineLength(r.points);
    return r;
  };
  if (!pulled.empty()) {
    RefinedPath refined = curve(pulled, alive, p.control_step);
    if (std::all_of(refined.points.begin(), refined.points.end(), fits)) {
      refined.refined = true;
      return refined;
    }
  }
  const std::vector<bool> every_sample(samples.size(), true);
  for (const float spacing : {p.control_step, 0.5f * p.control_step}) {
    RefinedPath smoothed = curve({}, every_sample, spacing);
    if (std::all_of(smoothed.points.begin(), smoothed.points.end(), fits)) {
      smoothed.smoothed = true;
      return smoothed;
    }
  }
  return fallback;
}

}  // namespace autoscan::planner

#include "autoscan/trial/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "autoscan/core/pose.h"
#include "autoscan/core/statistics.h"
#include "autoscan/core/thread_pool.h"

namespace autoscan::trial {

Coverage::Coverage(const sim::World& world, double cell, double range)
    : region_(world.spec().region), cell_(cell), range_(range) {
  Eigen::Vector2d lo = region_.center - Eigen::Vector2d::Constant(region_.radius);
  Eigen::Vector2d hi = region_.center + Eigen::Vector2d::Constant(region_.radius);
  if (region_.kind == sim::RegionSpec::Kind::kPolygon && !region_.polygon.empty()) {
    lo = hi = region_.polygon.front();
    for (const Eigen::Vector2d& q : region_.polygon) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  x0_ = static_cast<long>(std::floor(lo.x() / cell_)) - 1;
  y0_ = static_cast<long>(std::floor(lo.y() / cell_)) - 1;
  nx_ = static_cast<long>(std::floor(hi.x() / cell_)) + 2 - x0_;
  ny_ = static_cast<long>(std::floor(hi.y() / cell_)) + 2 - y0_;
  state_.assign(static_cast<std::size_t>(nx_ * ny_), kOutside);
  for (const Eigen::Vector2d& c : sim::DrivableCells(world, cell)) {
    const long k = Index(c.x(), c.y());
    if (k >= 0 && (state_[static_cast<std::size_t>(k)] & kDrivable) == 0) {
      state_[static_cast<std::size_t>(k)] |= kDrivable;
      ++truths_;
    }
  }
}

long Coverage::Index(double x, double y) const {
  const double fx = std::floor(x / cell_) - static_cast<double>(x0_);
  const double fy = std::floor(y / cell_) - static_cast<double>(y0_);
  if (!(fx >= 0 && fy >= 0 && fx < static_cast<double>(nx_) && fy < static_cast<double>(ny_))) {
    return -1;  // off the grid: no cell there has its centre in the region
  }
  return static_cast<long>(fy) * nx_ + static_cast<long>(fx);
}

void Coverage::Add(const std::vector<sim::LidarPoint>& points, const Eigen::Isometry3f* moved) {
  for (const sim::LidarPoint& point : points) {
    if (point.label != sim::SemanticClass::kGround || point.range > range_) continue;
    const Eigen::Vector3f p_W = moved ? *moved * point.p_W : point.p_W;
    const long k = Index(p_W.x(), p_W.y());
    if (k < 0) continue;
    std::uint8_t& state = state_[static_cast<std::size_t>(k)];
    if ((state & kScanned) != 0) continue;
    // The cell's centre must be in the region, as DrivableCells asks of its cells.
    const Eigen::Vector2d centre((std::floor(p_W.x() / cell_) + 0.5) * cell_,
                                 (std::floor(p_W.y() / cell_) + 0.5) * cell_);
    if (!region_.Contains(centre)) continue;
    state |= kScanned;
    ++scanned_;
    hit_ += (state & kDrivable) != 0;
  }
}

std::vector<Eigen::Vector2d> Coverage::Unscanned() const {
  std::vector<Eigen::Vector2d> centres;
  centres.reserve(truths_ - hit_);
  for (long y = 0; y < ny_; ++y) {
    for (long x = 0; x < nx_; ++x) {
      if (state_[static_cast<std::size_t>(y * nx_ + x)] != kDrivable) continue;
      centres.emplace_back((static_cast<double>(x0_ + x) + 0.5) * cell_,
                           (static_cast<double>(y0_ + y) + 0.5) * cell_);
    }
  }
  return centres;
}

double Coverage::Fraction() const {
  return truths_ == 0 ? 0.0 : static_cast<double>(hit_) / static_cast<double>(truths_);
}

double Coverage::IoU() const {
  const std::size_t united = truths_ + scanned_ - hit_;
  return united == 0 ? 0.0 : static_cast<double>(hit_) / static_cast<double>(united);
}

Accuracy ScanAccuracy(const std::vector<Eigen::Vector3f>& points, const sim::SurfaceDistance& truth,
                      double max, std::vector<int>* bodies, int threads) {
  if (bodies != nullptr) bodies->assign(points.size(), -1);
  Accuracy a;
  a.points = points.size();
  if (points.empty()) return a;
  std::vector<double> d(points.size());
  const auto measure = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      d[i] = truth(points[i].cast<double>(), max, bodies ? &(*bodies)[i] : nullptr);
    }
  };
  core::ThreadPool pool(std::max(1, threads));
  core::ParallelForBlocks(&pool, points.size(), 1024, measure);
  double sum = 0, sum2 = 0;
  for (const double x : d) {
    sum += x;
    sum2 += x * x;
  }
  const double n = static_cast<double>(d.size());
  a.mean = sum / n;
  a.rmse = std::sqrt(sum2 / n);
  const std::size_t k95 = std::min(d.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * n)) - 1);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(k95), d.end());
  a.p95 = d[k95];
  a.hausdorff = *std::max_element(d.begin(), d.end());
  return a;
}

double IntegratedCurvature(const std::vector<Eigen::Vector2d>& path, double step) {
  if (path.empty()) return 0.0;
  Eigen::Vector2d last = path.front();
  double heading = 0.0, total = 0.0;
  bool have_heading = false;
  for (const Eigen::Vector2d& p : path) {
    const Eigen::Vector2d d = p - last;
    if (d.norm() < step) continue;
    const double h = std::atan2(d.y(), d.x());
    if (have_heading) total += std::abs(core::WrapAngle(h - heading));
    heading = h;
    have_heading = true;
    last = p;
  }
  return total;
}

PathTurns TurnsOf(const std::vector<std::vector<Eigen::Vector3f>>& paths) {
  PathTurns out;
  std::vector<double> per_metre;
  for (const std::vector<Eigen::Vector3f>& path : paths) {
    double turned = 0.0, length = 0.0, heading = 0.0;
    bool have_heading = false;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Eigen::Vector2d d = (path[i] - path[i - 1]).head<2>().cast<double>();
      if (d.norm() < 1e-4) continue;  // a repeated vertex has no direction
      length += d.norm();
      const double h = std::atan2(d.y(), d.x());
      if (have_heading) {
        const double turn = std::abs(core::WrapAngle(h - heading));
        turned += turn;
        ++out.vertices;
        out.sharp += turn > std::numbers::pi / 6.0;
      }
      heading = h;
      have_heading = true;
    }
    if (length > 0.0) per_metre.push_back(turned / length);
  }
  out.median_rad_per_m = core::MedianOf(per_metre);
  return out;
}

}  // namespace autoscan::trial

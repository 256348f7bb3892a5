// The ray traversal of RayTraversalVisible: a grid of voxels over the points' bounds, a bit per
// voxel for the non-ground points and a height per column for the ground, walked voxel by voxel
// (Amanatides and Woo 1987) from the viewpoint towards each point.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "visibility_methods.h"

namespace autoscan::planner::detail {
namespace {

using Vector3l = Eigen::Matrix<long, 3, 1>;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kMostVoxels = 1u << 27;  // 16 MiB of bits; coarser voxels beyond

class OccupancyGrid {
 public:
  OccupancyGrid(const ThinnedCloud& cloud, float voxel) {
    lo_ = hi_ = cloud.points.front();
    for (const Eigen::Vector3f& p : cloud.points) {
      lo_ = lo_.cwiseMin(p);
      hi_ = hi_.cwiseMax(p);
    }
    voxel_ = voxel;
    while (Count(voxel_) > kMostVoxels) voxel_ *= 2.0f;
    for (int k = 0; k < 3; ++k) n_[k] = static_cast<long>((hi_[k] - lo_[k]) / voxel_) + 1;
    hi_ = lo_ + voxel_ * n_.cast<float>();
    occupied_.assign(static_cast<std::size_t>(n_.prod()), false);
    height_.assign(static_cast<std::size_t>(n_.x() * n_.y()), -kInf);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      const Vector3l c = CellOf(cloud.points[i]);
      if (cloud.ground[i]) {
        float& h = height_[static_cast<std::size_t>(c.y() * n_.x() + c.x())];
        h = std::max(h, cloud.points[i].z());
      } else {
        occupied_[Index(c)] = true;
      }
    }
  }
  float voxel() const { return voxel_; }

  // Whether the segment from `from` along unit `dir` up to `length` meets an occupied voxel or
  // passes below a column's ground by more than `tolerance`.
  bool Blocked(const Eigen::Vector3f& from, const Eigen::Vector3f& dir, float length,
               float tolerance) const {
    float t = 0.0f, t_end = length;
    for (int k = 0; k < 3; ++k) {  // clip to the grid's box
      if (std::abs(dir[k]) < 1e-12f) {
        if (from[k] < lo_[k] || from[k] > hi_[k]) return false;
        continue;
      }
      float a = (lo_[k] - from[k]) / dir[k], b = (hi_[k] - from[k]) / dir[k];
      if (a > b) std::swap(a, b);
      t = std::max(t, a);
      t_end = std::min(t_end, b);
    }
    if (t >= t_end) return false;
    Vector3l cell = CellOf(from + t * dir);
    Vector3l step;
    Eigen::Vector3f next, delta;  // the t of each axis's next boundary, and between boundaries
    for (int k = 0; k < 3; ++k) {
      step[k] = dir[k] > 0.0f ? 1 : -1;
      const float edge = lo_[k] + voxel_ * static_cast<float>(cell[k] + (dir[k] > 0.0f ? 1 : 0));
      next[k] = std::abs(dir[k]) < 1e-12f ? kInf : (edge - from[k]) / dir[k];
      delta[k] = std::abs(dir[k]) < 1e-12f ? kInf : voxel_ / std::abs(dir[k]);
    }
    while (true) {
      int axis = 0;
      if (next[1] < next[axis]) axis = 1;
      if (next[2] < next[axis]) axis = 2;
      const float leave = std::min(next[axis], t_end);
      if (occupied_[Index(cell)]) return true;
      const float ground = height_[static_cast<std::size_t>(cell.y() * n_.x() + cell.x())];
      if (ground > std::min(from.z() + dir.z() * t, from.z() + dir.z() * leave) + tolerance) {
        return true;
      }
      if (leave >= t_end) return false;
      t = leave;
      cell[axis] += step[axis];
      if (cell[axis] < 0 || cell[axis] >= n_[axis]) return false;
      next[axis] += delta[axis];
    }
  }

 private:
  double Count(float voxel) const {
    const Eigen::Vector3d extent = ((hi_ - lo_) / voxel).cast<double>().array() + 1.0;
    return extent.prod();
  }
  Vector3l CellOf(const Eigen::Vector3f& p) const {
    Vector3l c;
    for (int k = 0; k < 3; ++k) {
      c[k] = std::clamp(static_cast<long>(std::floor((p[k] - lo_[k]) / voxel_)), 0L, n_[k] - 1);
    }
    return c;
  }
  std::size_t Index(const Vector3l& c) const {
    return static_cast<std::size_t>((c.z() * n_.y() + c.y()) * n_.x() + c.x());
  }

  Eigen::Vector3f lo_, hi_;
  float voxel_ = 0.0f;
  Vector3l n_;
  std::vector<bool> occupied_;
  std::vector<float> height_;
};

}  // namespace

std::vector<bool> RayTraversalVisible(const ThinnedCloud& cloud, const Eigen::Vector3f& viewpoint,
                                      const VisibilityParams& params) {
  const OccupancyGrid grid(cloud, SurfaceSize(params));
  std::vector<bool> visible(cloud.points.size(), true);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f d = cloud.points[i] - viewpoint;
    const float range = d.norm();
    // The point's own voxel and its neighbours' are never in its way.
    const float reach = range - 2.0f * grid.voxel();
    if (reach <= 0.0f) continue;
    visible[i] = !grid.Blocked(viewpoint, d / range, reach, params.tolerance);
  }
  return visible;
}

}  // namespace autoscan::planner::detail

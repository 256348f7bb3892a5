// The spherical depth buffer of DepthBufferVisible: pixels of pixel_deg in azimuth and
// elevation around the viewpoint. Non-ground points are splatted as discs on their surface
// (facing the viewpoint, and smaller, where they have none) and fill a nearest-range buffer;
// ground points lie flat and raise a horizon per azimuth column, swept in order of range. A
// splat covers the pixels whose centres it contains, and always its own.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "autoscan/core/voxel_key.h"
#include "buckets.h"
#include "visibility_methods.h"

namespace autoscan::planner::detail {
namespace {

// A splat's half-size as a fraction of its voxel: 0.5 tiles a surface sampled one point per
// voxel; the rest closes the gaps between points that sit off their voxels' centres.
constexpr float kSplatHalf = 0.6f;
// A point with no surface (vegetation, edges) is splatted at 0.4 of that: foliage lets rays
// through between its points. Measured on the bench scenes (bench planner --closed-loop): at 1,
// rooty_forest's recall 0.913 and square_trees' 0.900; at 0.5, 0.957 and 0.945; at 0.4, 0.970
// and 0.952, precision 0.971 or more on every scene.
constexpr float kLoneSplat = 0.4f;
// Ground nearer than a point hides it when the terrain's horizon passes above the point by more
// than this: the map's ground voxels sit a few centimetres off the surface, and on gentle
// slopes the line of sight to a visible point grazes them (valley: ground recall 0.91 with 0,
// 0.98 with 0.02 m, precision 0.99 -> 0.98).
constexpr float kHorizonMargin = 0.02f;
constexpr float kInf = std::numeric_limits<float>::infinity();

// A point as the viewpoint sees it, with its splat's angular half-sizes.
struct Polar {
  float range = 0.0f, azimuth = 0.0f, elevation = 0.0f, half_azimuth = 0.0f, half_elevation = 0.0f;
};

// The point's splat: a disc of its voxel's size on its surface (normal `n`), or facing the
// viewpoint where it has none (n zero). A disc seen at incidence c = |n . d| is an ellipse whose
// short axis, c times the long one, points along n's projection u; its reach along the azimuth
// and elevation axes follows from u's components on them.
Polar ToPolar(const Eigen::Vector3f& d, const Eigen::Vector3f& n, float voxel) {
  Polar p;
  p.range = d.norm();
  if (p.range <= 0.0f) return p;
  p.azimuth = std::atan2(d.y(), d.x());
  p.elevation = std::asin(std::clamp(d.z() / p.range, -1.0f, 1.0f));
  const float half = kSplatHalf * voxel / p.range;
  float along_azimuth = n.squaredNorm() > 0.0f ? half : kLoneSplat * half;
  p.half_elevation = along_azimuth;
  const Eigen::Vector3f ray = d / p.range;
  const Eigen::Vector3f u = n - n.dot(ray) * ray;
  if (u.squaredNorm() > 1e-12f) {
    const float short_axis = half * std::abs(n.dot(ray));
    const Eigen::Vector3f unit = u.normalized();
    const float ca = std::cos(p.azimuth), sa = std::sin(p.azimuth);
    const float se = std::sin(p.elevation), ce = std::cos(p.elevation);
    const float ua = unit.dot(Eigen::Vector3f(-sa, ca, 0.0f));
    const float ue = unit.dot(Eigen::Vector3f(-se * ca, -se * sa, ce));
    p.half_elevation = std::hypot(short_axis * ue, half * ua);
    along_azimuth = std::hypot(short_axis * ua, half * ue);
  }
  p.half_azimuth =
      std::min(std::numbers::pi_v<float>, along_azimuth / std::max(std::cos(p.elevation), 1e-3f));
  return p;
}

}  // namespace

std::vector<Eigen::Vector3f> SurfaceNormals(const ThinnedCloud& cloud, float voxel) {
  std::vector<Eigen::Vector3f> normals(cloud.points.size(), Eigen::Vector3f::Zero());
  core::VoxelIndex index;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.ground[i]) {
      normals[i] = Eigen::Vector3f::UnitZ();
      continue;
    }
    bool added = false;
    index.FindOrAdd(core::VoxelKey(cloud.points[i], voxel), static_cast<std::uint32_t>(i), added);
  }
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.ground[i]) continue;
    const Eigen::Vector3f& p = cloud.points[i];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int count = 0;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3f q = p + voxel * Eigen::Vector3f(dx, dy, dz);
          const std::uint32_t* j = index.Find(core::VoxelKey(q, voxel));
          if (j == nullptr) continue;
          const Eigen::Vector3d x = (cloud.points[*j] - p).cast<double>();
          sum += x;
          outer += x * x.transpose();
          ++count;
        }
      }
    }
    if (count < 4) continue;
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d covariance = outer / count - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(covariance);
    if (eigen.eigenvalues()[0] < 0.25 * eigen.eigenvalues()[1]) {
      normals[i] = eigen.eigenvectors().col(0).cast<float>();
    }
  }
  return normals;
}

namespace {

// The pixel along one axis that holds `at` (in pixels from the axis's first lower edge).
long Own(float at) { return static_cast<long>(std::floor(at)); }

// Pixels along one axis whose centres lie within `half` of `at` (both in pixels), and always
// the one holding `at`.
struct Span {
  long first = 0, last = 0;
};
Span Covered(float at, float half) {
  return {std::min(static_cast<long>(std::ceil(at - half - 0.5f)), Own(at)),
          std::max(static_cast<long>(std::floor(at + half - 0.5f)), Own(at))};
}

class SphereGrid {
 public:
  SphereGrid(float pixel, float lowest, float highest)
      : pixel_(pixel),
        lowest_(lowest),
        cols_(static_cast<long>(std::ceil(2.0f * std::numbers::pi_v<float> / pixel))),
        rows_(static_cast<long>((highest - lowest) / pixel) + 1) {}
  long cols() const { return cols_; }
  long rows() const { return rows_; }
  long Col(float azimuth) const { return Wrap(Own((azimuth + kPi) / pixel_)); }
  long Row(float elevation) const {
    return std::clamp(Own((elevation - lowest_) / pixel_), 0L, rows_ - 1);
  }
  // Calls visit(col) for each azimuth column the splat covers.
  template <class Visit>
  void Columns(const Polar& p, const Visit& visit) const {
    const Span s = Covered((p.azimuth + kPi) / pixel_, p.half_azimuth / pixel_);
    const long last = std::min(s.last, s.first + cols_ - 1);
    // Wrapped once, then stepped round: no division per pixel.
    for (long c = s.first, col = Wrap(s.first); c <= last; ++c) {
      visit(col);
      if (++col == cols_) col = 0;
    }
  }
  // Calls visit(row) for each elevation row the splat covers.
  template <class Visit>
  void Rows(const Polar& p, const Visit& visit) const {
    const Span s = Covered((p.elevation - lowest_) / pixel_, p.half_elevation / pixel_);
    for (long r = std::max(s.first, 0L); r <= std::min(s.last, rows_ - 1); ++r) visit(r);
  }

 private:
  static constexpr float kPi = std::numbers::pi_v<float>;
  long Wrap(long c) const { return ((c % cols_) + cols_) % cols_; }
  float pixel_, lowest_;
  long cols_, rows_;
};

}  // namespace

std::vector<bool> DepthBufferVisible(const ThinnedCloud& cloud, const Eigen::Vector3f& viewpoint,
                                     const VisibilityParams& params) {
  const std::size_t n = cloud.points.size();
  const float voxel = SurfaceSize(params);
  const std::vector<Eigen::Vector3f>& normals = cloud.normals;
  std::vector<Polar> polar(n);
  float lowest = kInf, highest = -kInf;
  for (std::size_t i = 0; i < n; ++i) {
    polar[i] = ToPolar(cloud.points[i] - viewpoint, normals[i], voxel);
    lowest = std::min(lowest, polar[i].elevation - polar[i].half_elevation);
    highest = std::max(highest, polar[i].elevation + polar[i].half_elevation);
  }
  const SphereGrid grid(params.pixel_deg * std::numbers::pi_v<float> / 180.0f, lowest, highest);
  // The nearest non-ground splat per pixel.
  std::vector<float> nearest(static_cast<std::size_t>(grid.rows() * grid.cols()), kInf);
  for (std::size_t i = 0; i < n; ++i) {
    if (cloud.ground[i] || polar[i].range <= 0.0f) continue;
    const Polar& p = polar[i];
    grid.Rows(p, [&](long row) {
      grid.Columns(p, [&](long col) {
        float& cell = nearest[static_cast<std::size_t>(row * grid.cols() + col)];
        cell = std::min(cell, p.range);
      });
    });
  }
  // By range (ties by index: the same answer on every machine); the ground nearer than the
  // point by the tolerance has raised each column's horizon to its patches' upper edges.
  // A range is never negative, so its bits order as it does.
  std::vector<std::uint32_t> range_bits(n);
  for (std::size_t i = 0; i < n; ++i) range_bits[i] = std::bit_cast<std::uint32_t>(polar[i].range);
  const std::vector<std::uint32_t> order = OrderByKey(range_bits);
  std::vector<float> horizon(static_cast<std::size_t>(grid.cols()), -kInf);
  std::vector<bool> visible(n, true);
  std::size_t raised = 0;
  for (const std::uint32_t i : order) {
    const Polar& p = polar[i];
    for (; raised < n && polar[order[raised]].range < p.range - params.tolerance; ++raised) {
      const std::uint32_t g = order[raised];
      if (!cloud.ground[g]) continue;
      const float top = polar[g].elevation + polar[g].half_elevation;
      grid.Columns(polar[g], [&](long col) {
        float& h = horizon[static_cast<std::size_t>(col)];
        h = std::max(h, top);
      });
    }
    if (p.range <= 0.0f) continue;
    const long col = grid.Col(p.azimuth);
    const float front =
        nearest[static_cast<std::size_t>(grid.Row(p.elevation) * grid.cols() + col)];
    visible[i] = front >= p.range - params.tolerance &&
                 horizon[static_cast<std::size_t>(col)] <= p.elevation + kHorizonMargin / p.range;
  }
  return visible;
}

}  // namespace autoscan::planner::detail

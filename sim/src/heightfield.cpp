#include "autoscan/sim/heightfield.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/heightmap.h"

namespace autoscan::sim {
namespace {

// Uniform in [0, 1) from the top 53 bits: the same on every standard library, unlike
// std::uniform_real_distribution.
double Uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void Require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream msg;
  msg << "heightfield." << field << " = " << value << ": must be " << rule;
  throw InputError(msg.str());
}

// Value noise on a lattice of spacing `cell` with smooth (cosine) interpolation.
class ValueNoise {
 public:
  ValueNoise(std::mt19937_64& rng, double extent_x, double extent_y, double cell)
      : cell_(cell),
        nx_(static_cast<int>(std::ceil(extent_x / cell)) + 2),
        ny_(static_cast<int>(std::ceil(extent_y / cell)) + 2),
        offset_x_(Uniform01(rng) * cell),
        offset_y_(Uniform01(rng) * cell) {
    values_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (double& v : values_) v = 2.0 * Uniform01(rng) - 1.0;
  }
  // u, v are coordinates from the terrain's corner [m].
  double At(double u, double v) const {
    const double gx = (u + offset_x_) / cell_;
    const double gy = (v + offset_y_) / cell_;
    const int i = std::clamp(static_cast<int>(gx), 0, nx_ - 2);
    const int j = std::clamp(static_cast<int>(gy), 0, ny_ - 2);
    const double sx = Smooth(gx - i);
    const double sy = Smooth(gy - j);
    const double a = Value(i, j) * (1 - sx) + Value(i + 1, j) * sx;
    const double b = Value(i, j + 1) * (1 - sx) + Value(i + 1, j + 1) * sx;
    return a * (1 - sy) + b * sy;
  }

 private:
  static double Smooth(double t) {
    return 0.5 - 0.5 * std::cos(std::numbers::pi * std::clamp(t, 0.0, 1.0));
  }
  double Value(int i, int j) const { return values_[static_cast<std::size_t>(j) * nx_ + i]; }
  double cell_;
  int nx_, ny_;
  double offset_x_, offset_y_;
  std::vector<double> values_;
};

}  // namespace

const core::ParamTable<HeightfieldParams>& HeightfieldParamTable() {
  using P = HeightfieldParams;
  using core::Range;
  static const auto table =
      core::ParamTable<P>()
          .Add("size_x", &P::size_x, "m", Range::Positive(), "extent along x, centred (size[0])",
               "ours: the bench scenes")
          .Add("size_y", &P::size_y, "m", Range::Positive(), "extent along y, centred (size[1])",
               "ours: the bench scenes")
          .Add("resolution", &P::resolution, "m", Range::Positive(),
               "grid spacing, at most half the smaller size",
               "ours: 0.5 m resolves the Husky's 0.33 m wheelbase gaps")
          .Add("relief", &P::relief, "m", Range::NonNegative(), "peak-to-peak height of the hills",
               "ours: the bench scenes")
          .Add("feature_size", &P::feature_size, "m", Range::Positive(), "typical hill wavelength",
               "ours: the bench scenes")
          .Add("slope_deg", &P::slope_deg, "deg", Range::Open(-60, 60),
               "overall tilt rising along +x", "ours: steeper than the Husky climbs")
          .Add("seed", &P::seed, "", Range::NonNegative(), "random seed of the hills", "ours");
  return table;
}

void HeightfieldParams::Validate() const {
  HeightfieldParamTable().Validate(*this, "heightfield.");
  Require(resolution <= 0.5 * std::min(size_x, size_y), "resolution", resolution,
          "at most half the smaller size");
  Require(size_x / resolution * size_y / resolution <= 2.5e7, "resolution", resolution,
          "coarse enough for at most 25 million cells");
}

Heightfield::Heightfield(const HeightfieldParams& params) : params_(params) {
  params_.Validate();
  nx_ = static_cast<int>(std::lround(params_.size_x / params_.resolution)) + 1;
  ny_ = static_cast<int>(std::lround(params_.size_y / params_.resolution)) + 1;
  std::mt19937_64 rng(params_.seed);
  // Three octaves: the hill wavelength, then half and a quarter of it at lower amplitude.
  std::vector<ValueNoise> octaves;
  const std::array<double, 3> amplitude = {1.0, 0.35, 0.12};
  for (int o = 0; o < 3; ++o) {
    octaves.emplace_back(rng, params_.size_x, params_.size_y, params_.feature_size / (1 << o));
  }
  heights_.resize(static_cast<std::size_t>(nx_) * ny_);
  const double dx = params_.size_x / (nx_ - 1);
  const double dy = params_.size_y / (ny_ - 1);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      double h = 0.0;
      for (int o = 0; o < 3; ++o) h += amplitude[o] * octaves[o].At(i * dx, j * dy);
      heights_[static_cast<std::size_t>(j) * nx_ + i] = h;
    }
  }
  // Scale the noise to the requested peak-to-peak relief, lowest point at z = 0, then tilt.
  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  const double low = *lo;
  const double span = *hi - *lo;
  const double gain = span > 0 ? params_.relief / span : 0.0;
  const double tilt = std::tan(params_.slope_deg * std::numbers::pi / 180.0);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      double& h = heights_[static_cast<std::size_t>(j) * nx_ + i];
      h = (h - low) * gain + tilt * (i * dx - 0.5 * params_.size_x);
    }
  }
}

double Heightfield::HeightAt(double x, double y) const {
  const double gx =
      std::clamp((x + 0.5 * params_.size_x) / params_.size_x * (nx_ - 1), 0.0, nx_ - 1.0);
  const double gy =
      std::clamp((y + 0.5 * params_.size_y) / params_.size_y * (ny_ - 1), 0.0, ny_ - 1.0);
  const int i = std::min(static_cast<int>(gx), nx_ - 2);
  const int j = std::min(static_cast<int>(gy), ny_ - 2);
  const double sx = gx - i;
  const double sy = gy - j;
  const double a = Node(i, j) * (1 - sx) + Node(i + 1, j) * sx;
  const double b = Node(i, j + 1) * (1 - sx) + Node(i + 1, j + 1) * sx;
  return a * (1 - sy) + b * sy;
}

TriangleMesh Heightfield::ToMesh() const {
  HeightGrid grid;
  grid.nx = nx_;
  grid.ny = ny_;
  grid.dx = params_.size_x / (nx_ - 1);
  grid.dy = params_.size_y / (ny_ - 1);
  grid.x0 = -0.5 * params_.size_x;
  grid.y0 = -0.5 * params_.size_y;
  grid.heights = heights_;
  return GridMesh(grid);
}

}  // namespace autoscan::sim

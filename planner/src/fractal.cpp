#include "autoscan/planner/fractal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>

#include "autoscan/planner/planner_error.h"
#include "parallel.h"

namespace autoscan::planner {

int FractalLevels(const FractalParams& p) {
  if (!(p.finest_box > 0.0f) || !std::isfinite(p.finest_box) || !(p.radius > 0.0f) ||
      !std::isfinite(p.radius) || p.radius < p.finest_box) {
    throw PlannerInputError("fractal radius " + std::to_string(p.radius) + " m, finest box " +
                            std::to_string(p.finest_box) +
                            " m: both must be positive and the radius at least the finest box");
  }
  int levels = 0;
  while (p.finest_box * std::ldexp(1.0f, levels + 1) <= 2.0f * p.radius * (1.0f + 1e-6f)) ++levels;
  if (levels > 6) {
    throw PlannerInputError("fractal radius " + std::to_string(p.radius) +
                            " m is over 64 finest boxes (" + std::to_string(p.finest_box) +
                            " m); use a coarser finest box");
  }
  return std::max(levels, 2);
}

std::vector<float> BoxCountingDimension(const PointIndex& index,
                                        const std::vector<std::size_t>& queries,
                                        const FractalParams& params) {
  std::vector<Eigen::Vector3f> centres;
  centres.reserve(queries.size());
  for (const std::size_t q : queries) centres.push_back(index.points()[q]);
  return BoxCountingDimensionAt(index, centres, params);
}

std::vector<float> BoxCountingDimensionAt(const PointIndex& index,
                                          const std::vector<Eigen::Vector3f>& centres,
                                          const FractalParams& params, int threads) {
  const int levels = FractalLevels(params);
  const float half = 0.5f * params.finest_box * std::ldexp(1.0f, levels);  // cube half-side
  // x = log(1 / eps_k) is the same ladder for every point: precompute its mean and spread.
  std::vector<double> x(levels);
  for (int k = 0; k < levels; ++k) x[k] = -std::log(params.finest_box * std::ldexp(1.0, k));
  const double x_mean = std::accumulate(x.begin(), x.end(), 0.0) / levels;
  double x_var = 0.0;
  for (const double v : x) x_var += (v - x_mean) * (v - x_mean);

  const std::vector<Eigen::Vector3f>& points = index.points();
  std::vector<float> result(centres.size(), 0.0f);
  // Neighbours' cells on a grid of half the finest box, so that every level can also be counted
  // on a grid shifted by half its box along any axis.
  const float cell = 0.5f * params.finest_box;
  const std::uint32_t side = 1u << (levels + 1);
  const int bits = levels + 1;  // per axis: a level's box index is at most 2^(levels-k) + 1
  // Contiguous blocks of centres, one scratch grid per block.
  constexpr int kBlock = 64;
  const int blocks = static_cast<int>((centres.size() + kBlock - 1) / kBlock);
  detail::ParallelFor(threads, blocks, [&](int block) {
    std::vector<bool> occupied(std::size_t{1} << (3 * bits), false);
    std::vector<std::uint32_t> set_keys;
    std::vector<std::array<std::uint32_t, 3>> cells;
    const std::size_t end = std::min(centres.size(), static_cast<std::size_t>(block + 1) * kBlock);
    for (std::size_t q = static_cast<std::size_t>(block) * kBlock; q < end; ++q) {
      const Eigen::Vector3f centre = centres[q];
      const Eigen::Vector3f corner = centre.array() - half;
      cells.clear();
      for (const std::size_t i : index.Radius(centre, half * std::sqrt(3.0f))) {
        const Eigen::Vector3f local = (points[i] - corner) / cell;
        if ((local.array() < 0.0f).any()) continue;
        const std::array<std::uint32_t, 3> c = {static_cast<std::uint32_t>(local.x()),
                                                static_cast<std::uint32_t>(local.y()),
                                                static_cast<std::uint32_t>(local.z())};
        if (c[0] < side && c[1] < side && c[2] < side) cells.push_back(c);
      }
      if (cells.size() < 2) continue;
      // C(P, eps_k): the fewest occupied boxes over the 8 grids shifted by 0 or half a box per
      // axis. A surface lying on a box boundary would otherwise count twice at the fine levels
      // where noise spreads it over both sides, and bias the slope low.
      std::vector<double> y(levels);
      double y_mean = 0.0;
      for (int k = 0; k < levels; ++k) {
        std::size_t fewest = cells.size();
        for (int shift = 0; shift < 8; ++shift) {
          std::size_t count = 0;
          for (const auto& c : cells) {
            std::uint32_t key = 0;
            for (int a = 0; a < 3; ++a) {
              const std::uint32_t offset = (shift >> a) & 1 ? (1u << k) : 0u;
              key = (key << bits) | ((c[a] + offset) >> (k + 1));
            }
            if (!occupied[key]) {
              occupied[key] = true;
              set_keys.push_back(key);
              ++count;
            }
          }
          for (const std::uint32_t key : set_keys) occupied[key] = false;
          set_keys.clear();
          fewest = std::min(fewest, count);
        }
        y[k] = std::log(static_cast<double>(fewest));
        y_mean += y[k] / levels;
      }
      double cov = 0.0;
      for (int k = 0; k < levels; ++k) cov += (x[k] - x_mean) * (y[k] - y_mean);
      result[q] = static_cast<float>(cov / x_var);
    }
  });
  return result;
}

std::vector<float> BoxCountingDimension(const PointIndex& index, const FractalParams& params) {
  std::vector<std::size_t> all(index.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return BoxCountingDimension(index, all, params);
}

}  // namespace autoscan::planner

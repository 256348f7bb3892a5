#pragma once
/// Median, p95 and maximum of a series (timings of benchmarks and trials).

#include <algorithm>
#include <cmath>
#include <vector>

namespace autoscan::core {

struct Spread {
  double median = 0, p95 = 0, max = 0;
  double mean = 0;
};

/// All zero for an empty series; the median is the upper middle value, p95 the
/// ceil(0.95 n)-th smallest.
inline Spread SpreadOf(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t k95 = std::min(
      v.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1);
  double sum = 0;
  for (const double x : v) sum += x;
  return {v[v.size() / 2], v[k95], v.back(), sum / static_cast<double>(v.size())};
}

/// The median proper: the mean of the middle two of an even count (0 for an empty series).
inline double MedianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace autoscan::core

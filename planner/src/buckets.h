#pragma once
// Items grouped by an integer key, as a counting sort: over a dense key range when that is small
// enough to allocate, else over the distinct keys only (points spread far apart). The ground
// split's columns (and the medial term's search order) and the box counting's cubes are found
// this way. And items ordered by a 32-bit key, a radix sort (the depth buffer's ranges, the
// sites' tau).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace autoscan::planner::detail {

struct Buckets {
  std::vector<std::uint32_t> of;     // per item: its group
  std::vector<std::uint32_t> start;  // per group: where its items start in `order`; and the end
  std::vector<std::uint32_t> order;  // item indices by group, in item order within each group
  std::vector<std::uint64_t> keys;   // when sparse: each group's key, ascending; else empty

  /// The group of `key` (the key itself when dense), or -1 when no item has it.
  long Find(std::uint64_t key) const {
    if (keys.empty()) return key + 1 < start.size() ? static_cast<long>(key) : -1;
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return it != keys.end() && *it == key ? static_cast<long>(it - keys.begin()) : -1;
  }
};

/// Groups items by key[i]: with dense > 0 every key is below it and group g holds key g; with
/// dense 0 the groups are the distinct keys, ascending.
inline Buckets GroupByKey(const std::vector<std::uint64_t>& key, std::uint64_t dense) {
  Buckets b;
  b.of.resize(key.size());
  if (dense > 0) {
    for (std::size_t i = 0; i < key.size(); ++i) b.of[i] = static_cast<std::uint32_t>(key[i]);
    b.start.assign(dense + 1, 0);
  } else {
    b.keys = key;
    std::sort(b.keys.begin(), b.keys.end());
    b.keys.erase(std::unique(b.keys.begin(), b.keys.end()), b.keys.end());
    for (std::size_t i = 0; i < key.size(); ++i) {
      b.of[i] = static_cast<std::uint32_t>(std::lower_bound(b.keys.begin(), b.keys.end(), key[i]) -
                                           b.keys.begin());
    }
    b.start.assign(b.keys.size() + 1, 0);
  }
  for (const std::uint32_t g : b.of) ++b.start[g + 1];
  for (std::size_t g = 1; g < b.start.size(); ++g) b.start[g] += b.start[g - 1];
  b.order.resize(key.size());
  std::vector<std::uint32_t> fill(b.start.begin(), b.start.end() - 1);
  for (std::size_t i = 0; i < key.size(); ++i)
    b.order[fill[b.of[i]]++] = static_cast<std::uint32_t>(i);
  return b;
}

/// Points grouped by the square column of `cell` metres each stands in (floor(x / cell),
/// floor(y / cell)), the points lying within [lo, hi]: over the columns of those bounds, or the
/// occupied ones only for points spread apart.
inline Buckets GroupByColumn(const std::vector<Eigen::Vector3f>& points, float cell,
                             const Eigen::Vector2f& lo, const Eigen::Vector2f& hi) {
  const auto column = [cell](float v) { return static_cast<long>(std::floor(v / cell)); };
  const long x0 = column(lo.x()), y0 = column(lo.y());
  const long nx = column(hi.x()) - x0 + 1, ny = column(hi.y()) - y0 + 1;
  const bool dense =
      static_cast<double>(nx) * static_cast<double>(ny) <= 8.0 * points.size() + 1024.0;
  std::vector<std::uint64_t> key(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto x = static_cast<std::uint64_t>(column(points[i].x()) - x0);
    const auto y = static_cast<std::uint64_t>(column(points[i].y()) - y0);
    key[i] = dense ? y * static_cast<std::uint64_t>(nx) + x : (y << 32) | x;
  }
  return GroupByKey(key, dense ? static_cast<std::uint64_t>(nx * ny) : 0);
}

// The indices 0 .. n - 1 ordered by key, ties in index order: a stable radix sort of the keys,
// 11 bits a pass from the lowest (three passes over the items instead of a comparison sort's
// dozen; the same order as sorting (key, index) pairs, or a stable sort by key).
inline std::vector<std::uint32_t> OrderByKey(const std::vector<std::uint32_t>& key) {
  constexpr int kBits = 11;
  constexpr std::uint32_t kDigits = 1u << kBits;
  std::vector<std::uint32_t> order(key.size()), next(key.size());
  std::iota(order.begin(), order.end(), 0u);
  for (int shift = 0; shift < 32; shift += kBits) {
    std::vector<std::uint32_t> start(kDigits + 1, 0);
    for (const std::uint32_t k : key) ++start[((k >> shift) & (kDigits - 1)) + 1];
    for (std::uint32_t d = 1; d <= kDigits; ++d) start[d] += start[d - 1];
    for (const std::uint32_t i : order) next[start[(key[i] >> shift) & (kDigits - 1)]++] = i;
    order.swap(next);
  }
  return order;
}

}  // namespace autoscan::planner::detail

#include "triangle_bvh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace autoscan::sim::detail {
namespace {

constexpr int kBins = 16;
constexpr float kTraversalCost = 1.0f;  // SAH: a node visit against one triangle test
constexpr float kTriangleCost = 1.5f;
// The triangle test takes points whose barycentric coordinates are down to -kEdgeTolerance: a
// little beyond the triangle's box. Boxes grow by twice that share of the longest edge.
constexpr auto kEdgeReach = static_cast<float>(2.0 * RayTriangles::kEdgeTolerance);
constexpr float kAbsoluteReach = 1e-6f;  // [m]

struct Box {
  Eigen::Array3f lo = Eigen::Array3f::Constant(std::numeric_limits<float>::max());
  Eigen::Array3f hi = Eigen::Array3f::Constant(-std::numeric_limits<float>::max());
  void Extend(const Box& b) {
    lo = lo.min(b.lo);
    hi = hi.max(b.hi);
  }
  void Extend(const Eigen::Array3f& p) {
    lo = lo.min(p);
    hi = hi.max(p);
  }
  float HalfArea() const {
    if ((lo > hi).any()) return 0.0f;
    const Eigen::Array3f e = hi - lo;
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

Eigen::Array3f Arr(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

struct TriangleBvh::Build {
  std::vector<Box> boxes;               // per input triangle, grown
  std::vector<Eigen::Array3f> centres;  // per input triangle
  std::vector<int> order;               // input triangles, permuted into leaf order
  std::vector<Node>& nodes;
  bool median_only = false;  // halve every node (a tree of depth log2 n)
  int depth = 0;             // the deepest node so far

  // Node `n` over order[begin, end), at `level` below the root.
  void Split(std::size_t n, int begin, int end, int level) {
    depth = std::max(depth, level);
    Box bounds, centre_bounds;
    for (int i = begin; i < end; ++i) {
      bounds.Extend(boxes[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]);
      centre_bounds.Extend(centres[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])]);
    }
    for (int k = 0; k < 3; ++k) {
      nodes[n].lo[k] = bounds.lo[k];
      nodes[n].hi[k] = bounds.hi[k];
    }
    const int count = end - begin;
    int axis = -1, split_bin = 0;
    if (count > kMaxLeaf / 2 && !median_only) {
      float best = kTriangleCost * static_cast<float>(count);  // cost of a leaf, in units of area
      const float area = bounds.HalfArea();
      for (int k = 0; k < 3; ++k) {
        const float extent = centre_bounds.hi[k] - centre_bounds.lo[k];
        if (!(extent > 0.0f)) continue;
        std::array<Box, kBins> bin_box;
        std::array<int, kBins> bin_count{};
        const float scale = kBins / extent;
        for (int i = begin; i < end; ++i) {
          const auto t = static_cast<std::size_t>(order[static_cast<std::size_t>(i)]);
          const int b =
              std::min(kBins - 1, static_cast<int>((centres[t][k] - centre_bounds.lo[k]) * scale));
          bin_box[static_cast<std::size_t>(b)].Extend(boxes[t]);
          bin_count[static_cast<std::size_t>(b)]++;
        }
        // Sweep from the right, then from the left, for the cost of each of kBins - 1 planes.
        std::array<float, kBins> right_cost{};
        Box right;
        int right_n = 0;
        for (int b = kBins - 1; b > 0; --b) {
          right.Extend(bin_box[static_cast<std::size_t>(b)]);
          right_n += bin_count[static_cast<std::size_t>(b)];
          right_cost[static_cast<std::size_t>(b)] = right.HalfArea() * static_cast<float>(right_n);
        }
        Box left;
        int left_n = 0;
        for (int b = 0; b + 1 < kBins; ++b) {
          left.Extend(bin_box[static_cast<std::size_t>(b)]);
          left_n += bin_count[static_cast<std::size_t>(b)];
          if (left_n == 0 || left_n == count) continue;
          const float cost = kTraversalCost + kTriangleCost *
                                                  (left.HalfArea() * static_cast<float>(left_n) +
                                                   right_cost[static_cast<std::size_t>(b + 1)]) /
                                                  std::max(area, std::numeric_limits<float>::min());
          if (cost < best) {
            best = cost;
            axis = k;
            split_bin = b;
          }
        }
      }
    }
    if (axis < 0 && count <= kMaxLeaf) {
      nodes[n].first = static_cast<std::uint32_t>(begin);
      nodes[n].count = static_cast<std::uint32_t>(count);
      return;
    }
    int middle = begin + count / 2;
    if (axis >= 0) {
      const float scale = kBins / (centre_bounds.hi[axis] - centre_bounds.lo[axis]);
      const float lo = centre_bounds.lo[axis];
      middle = static_cast<int>(
          std::partition(
              order.begin() + begin, order.begin() + end,
              [&](int t) {
                const int b = std::min(
                    kBins - 1,
                    static_cast<int>((centres[static_cast<std::size_t>(t)][axis] - lo) * scale));
                return b <= split_bin;
              }) -
          order.begin());
    } else {
      // No plane pays, yet too many for a leaf: halve along the longest centre extent.
      const Eigen::Array3f e = centre_bounds.hi - centre_bounds.lo;
      int k = 0;
      e.maxCoeff(&k);
      std::nth_element(order.begin() + begin, order.begin() + middle, order.begin() + end,
                       [&](int a, int b) {
                         return centres[static_cast<std::size_t>(a)][k] <
                                centres[static_cast<std::size_t>(b)][k];
                       });
    }
    const auto children = static_cast<std::uint32_t>(nodes.size());
    nodes[n].first = children;
    nodes[n].count = 0;
    nodes.resize(nodes.size() + 2);
    Split(children, begin, middle, level + 1);
    Split(children + 1, middle, end, level + 1);
  }
};

TriangleBvh::TriangleBvh(const std::vector<btVector3>& corners) {
  const std::size_t n = corners.size() / 3;
  if (n == 0) return;
  Build b{{}, {}, {}, nodes_};
  b.boxes.resize(n);
  b.centres.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    Box box;
    float longest = 0.0f;
    for (int k = 0; k < 3; ++k) {
      box.Extend(Arr(corners[3 * t + k]));
      longest = std::max(longest, (corners[3 * t + k] - corners[3 * t + (k + 1) % 3]).length());
    }
    const float reach = kEdgeReach * longest + kAbsoluteReach;
    box.lo -= reach;
    box.hi += reach;
    b.boxes[t] = box;
    b.centres[t] = 0.5f * (box.lo + box.hi);
  }
  b.order.resize(n);
  std::iota(b.order.begin(), b.order.end(), 0);
  nodes_.reserve(2 * n);
  nodes_.resize(1);
  b.Split(0, 0, static_cast<int>(n), 0);
  if (b.depth >= kMaxDepth) {  // a pathological mesh: a balanced tree instead
    nodes_.assign(1, Node{});
    std::iota(b.order.begin(), b.order.end(), 0);
    b.median_only = true;
    b.Split(0, 0, static_cast<int>(n), 0);
  }
  std::vector<btVector3> ordered;
  ordered.reserve(3 * n);
  index_.reserve(n);
  for (const int t : b.order) {
    const btVector3* c = &corners[3 * static_cast<std::size_t>(t)];
    ordered.insert(ordered.end(), c, c + 3);
    index_.push_back(t);
  }
  tests_ = RayTriangles(ordered);
}

FloatSlabs::FloatSlabs(const RaySegment& g) {
  for (int k = 0; k < 3; ++k) {
    p[k] = static_cast<float>(g.p[k]);
    // A direction without a component along an axis: a huge, finite reciprocal of the right
    // sign, so that the slab products stay numbers.
    const auto dk = static_cast<float>(g.d[k]);
    inverse[k] = 1.0f / (dk == 0.0f ? 1e-30f : dk);
    near_side[k] = inverse[k] < 0.0f;
  }
}

void TriangleBvh::Cast(const RaySegment& g, const FloatSlabs& slabs, double s0, double s1,
                       NearestTriangle& nearest) const {
  if (nodes_.empty()) return;
  const auto start = static_cast<float>(std::max(0.0, s0));
  const auto end = static_cast<float>(std::min(1.0, s1));
  // The fractions [t0, t1] of the segment inside a node's box within [start, limit]; t0 > t1
  // when none. Without branches or indexed loads: min and max sort each axis's two faces.
  const auto clip = [&](const Node& node, float limit, float& t0, float& t1) {
    t0 = start;
    t1 = limit;
    for (int k = 0; k < 3; ++k) {
      const float a = (node.lo[k] - slabs.p[k]) * slabs.inverse[k];
      const float b = (node.hi[k] - slabs.p[k]) * slabs.inverse[k];
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
    }
  };
  // Entry fraction of the segment into a node's box, or +inf when it misses it before `limit`.
  const auto enter = [&](const Node& node, float limit) {
    float t0, t1;
    clip(node, limit, t0, t1);
    return t0 <= t1 ? t0 : std::numeric_limits<float>::infinity();
  };
  // The walk's limit: the piece's end or the nearest hit, whichever comes first; the hit's
  // fraction rounded to float and then up by a little more than that rounding.
  const auto limit = [&] { return std::min(end, static_cast<float>(nearest.s) * (1.0f + 1e-6f)); };
  float reach = limit();
  std::array<std::uint32_t, kMaxDepth> stack;
  std::array<float, kMaxDepth> stack_t;
  int top = 0;
  if (enter(nodes_[0], reach) == std::numeric_limits<float>::infinity()) return;
  std::uint32_t node = 0;
  while (true) {
    const Node& n = nodes_[node];
    if (n.count > 0) {
      for (std::uint32_t t = n.first; t < n.first + n.count; ++t) tests_.Test(t, g, nearest);
      reach = limit();
    } else {
      float t_left = enter(nodes_[n.first], reach);
      float t_right = enter(nodes_[n.first + 1], reach);
      std::uint32_t near = n.first, far = n.first + 1;
      if (t_right < t_left) {
        std::swap(near, far);
        std::swap(t_left, t_right);
      }
      if (t_left != std::numeric_limits<float>::infinity()) {
        if (t_right != std::numeric_limits<float>::infinity()) {
          stack[static_cast<std::size_t>(top)] = far;
          stack_t[static_cast<std::size_t>(top)] = t_right;
          ++top;
        }
        node = near;
        continue;
      }
    }
    // The next node on the stack that still starts before the nearest hit.
    do {
      if (top == 0) return;
      --top;
    } while (stack_t[static_cast<std::size_t>(top)] > reach);
    node = stack[static_cast<std::size_t>(top)];
  }
}

}  // namespace autoscan::sim::detail

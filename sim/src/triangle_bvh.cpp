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
// Bullet's triangle test takes points up to 1e-4 of |edge cross product|^2 outside an edge: a
// little beyond the triangle's box. Boxes grow by this share of the triangle's longest edge.
constexpr float kEdgeReach = 2e-4f;
constexpr float kAbsoluteReach = 1e-6f;  // [m]
// How far [m] from a triangle's plane both ends of the piece in a leaf's box must lie, on one
// side, for the triangle to be skipped: far beyond the float rounding of the box's fractions
// (1e-7 of a ray of at most 200 m) and of Bullet's own plane test.
constexpr double kPlaneSlack = 1e-4;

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
  corners_.reserve(3 * n);
  index_.reserve(n);
  planes_.reserve(n);
  for (const int t : b.order) {
    const btVector3* c = &corners[3 * static_cast<std::size_t>(t)];
    corners_.insert(corners_.end(), c, c + 3);
    index_.push_back(t);
    const Eigen::Vector3d p0(c[0].x(), c[0].y(), c[0].z()), p1(c[1].x(), c[1].y(), c[1].z()),
        p2(c[2].x(), c[2].y(), c[2].z());
    Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0);
    // A degenerate triangle has no plane to reject by: every piece goes to Bullet's test.
    normal = normal.norm() > 0 ? Eigen::Vector3d(normal.normalized()) : Eigen::Vector3d::Zero();
    planes_.push_back({normal.x(), normal.y(), normal.z(), normal.dot(p0)});
  }
}

void TriangleBvh::Cast(btTriangleRaycastCallback& callback) const {
  if (nodes_.empty()) return;
  const btVector3& a = callback.m_from;
  const btVector3 d = callback.m_to - a;
  float inverse[3], offset[3];
  int near_side[3];  // per axis, whether the near face of a box is its hi (1) or lo (0) face
  for (int k = 0; k < 3; ++k) {
    // A direction without a component along an axis: a huge, finite reciprocal of the right
    // sign, so that the slab products stay numbers.
    const float dk = d[k] == 0.0f ? 1e-30f : d[k];
    inverse[k] = 1.0f / dk;
    offset[k] = a[k] * inverse[k];
    near_side[k] = inverse[k] < 0.0f;
  }
  // The fractions [t0, t1] of the segment inside a node's box up to `limit`; t0 > t1 when none.
  // The near and far faces per axis are known from the direction's signs.
  const auto clip = [&](const Node& node, float limit, float& t0, float& t1) {
    const float* faces[2] = {node.lo, node.hi};
    t0 = 0.0f;
    t1 = limit;
    for (int k = 0; k < 3; ++k) {
      t0 = std::max(t0, faces[near_side[k]][k] * inverse[k] - offset[k]);
      t1 = std::min(t1, faces[1 - near_side[k]][k] * inverse[k] - offset[k]);
    }
  };
  // Entry fraction of the segment into a node's box, or +inf when it misses it before `limit`.
  const auto enter = [&](const Node& node, float limit) {
    float t0, t1;
    clip(node, limit, t0, t1);
    return t0 <= t1 ? t0 : std::numeric_limits<float>::infinity();
  };
  const double ax = a.x(), ay = a.y(), az = a.z(), dx = d.x(), dy = d.y(), dz = d.z();
  std::array<std::uint32_t, kMaxDepth> stack;
  std::array<float, kMaxDepth> stack_t;
  int top = 0;
  if (enter(nodes_[0], callback.m_hitFraction) == std::numeric_limits<float>::infinity()) return;
  std::uint32_t node = 0;
  btVector3 triangle[3];
  while (true) {
    const Node& n = nodes_[node];
    if (n.count > 0) {
      // Where the segment is inside the leaf's box: a triangle whose plane that piece does not
      // cross (by more than kPlaneSlack) cannot be hit, and Bullet's test would reject it.
      float t0, t1;
      clip(n, callback.m_hitFraction, t0, t1);
      for (std::uint32_t t = n.first; t < n.first + n.count; ++t) {
        const Plane& q = planes_[t];
        const double e = q.nx * ax + q.ny * ay + q.nz * az - q.d;
        const double slope = q.nx * dx + q.ny * dy + q.nz * dz;
        const double e0 = e + slope * t0, e1 = e + slope * t1;
        if ((e0 > kPlaneSlack && e1 > kPlaneSlack) || (e0 < -kPlaneSlack && e1 < -kPlaneSlack)) {
          continue;
        }
        triangle[0] = corners_[3 * t];
        triangle[1] = corners_[3 * t + 1];
        triangle[2] = corners_[3 * t + 2];
        callback.processTriangle(triangle, 0, index_[t]);
      }
    } else {
      const float limit = callback.m_hitFraction;
      float t_left = enter(nodes_[n.first], limit);
      float t_right = enter(nodes_[n.first + 1], limit);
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
    // The next node on the stack that still starts before the closest hit.
    do {
      if (top == 0) return;
      --top;
    } while (stack_t[static_cast<std::size_t>(top)] > callback.m_hitFraction);
    node = stack[static_cast<std::size_t>(top)];
  }
}

}  // namespace autoscan::sim::detail

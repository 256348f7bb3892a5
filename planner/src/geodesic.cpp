#include "autoscan/planner/geodesic.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {

namespace {

// The search's open set: a 4-ary min-heap of (length, node) entries, ordered as std::pair orders
// them. Equal entries are the same value, so it pops the very sequence a binary heap (the
// std::priority_queue it replaces) pops, in fewer cache lines per step.
class OpenSet {
 public:
  struct Entry {
    float key;
    std::uint32_t node;
  };
  bool empty() const { return heap_.empty(); }
  void Push(float key, std::uint32_t node) {
    heap_.push_back({key, node});
    std::size_t i = heap_.size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / kArity;
      if (!Less(heap_[i], heap_[parent])) break;
      std::swap(heap_[i], heap_[parent]);
      i = parent;
    }
  }
  Entry Pop() {
    const Entry top = heap_.front();
    heap_.front() = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    for (std::size_t i = 0;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t least = first;
      for (std::size_t c = first + 1; c < std::min(first + kArity, n); ++c) {
        if (Less(heap_[c], heap_[least])) least = c;
      }
      if (!Less(heap_[least], heap_[i])) break;
      std::swap(heap_[i], heap_[least]);
      i = least;
    }
    return top;
  }

 private:
  static constexpr std::size_t kArity = 4;
  static bool Less(const Entry& a, const Entry& b) {
    return a.key < b.key || (a.key == b.key && a.node < b.node);
  }
  std::vector<Entry> heap_;
};

// Dijkstra's open set: a radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, "Faster algorithms for
// the shortest path problem", J. ACM 37(2), 1990) over the lengths' bits, which order as the
// lengths do for lengths >= 0. A search's keys never fall below the last one popped, which is
// all it needs. Nodes of equal length come out in no particular order, which changes no length:
// each is the least of the same candidates, and a candidate from a node of equal length is never
// less than that length.
class MonotoneQueue {
 public:
  bool empty() const { return size_ == 0; }
  void Push(float key, std::uint32_t node) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(key);
    buckets_[Bucket(bits)].push_back({bits, node});
    ++size_;
  }
  // The least entry (one of them on a tie): its key and node.
  std::pair<float, std::uint32_t> Pop() {
    if (buckets_[0].empty()) {
      std::size_t b = 1;
      while (buckets_[b].empty()) ++b;
      std::vector<Entry>& from = buckets_[b];
      last_ = std::min_element(from.begin(), from.end(), [](const Entry& x, const Entry& y) {
                return x.bits < y.bits;
              })->bits;
      for (const Entry& e : from) buckets_[Bucket(e.bits)].push_back(e);
      from.clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<float>(e.bits), e.node};
  }

 private:
  struct Entry {
    std::uint32_t bits, node;
  };
  // 0 for the last key popped, else one more than the highest bit in which the key differs.
  std::size_t Bucket(std::uint32_t bits) const {
    return bits == last_ ? 0 : 32 - static_cast<std::size_t>(std::countl_zero(bits ^ last_));
  }
  std::array<std::vector<Entry>, 33> buckets_;
  std::uint32_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace

const char* PathStatusName(PathStatus status) {
  switch (status) {
    case PathStatus::kFound:
      return "found";
    case PathStatus::kStartBlocked:
      return "start blocked";
    case PathStatus::kGoalBlocked:
      return "goal blocked";
    case PathStatus::kUnreachable:
      return "unreachable";
  }
  return "?";
}

GroundGraph::GroundGraph(std::vector<Eigen::Vector3f> ground,
                         const std::vector<Eigen::Vector3f>& obstacles,
                         const GeodesicParams& params)
    : GroundGraph(std::move(ground), PointIndex(obstacles), params) {}

GroundGraph::GroundGraph(std::vector<Eigen::Vector3f> ground, const PointIndex& obstacle_index,
                         const GeodesicParams& params)
    : params_(params), ground_(std::move(ground)) {
  params_.Validate();
  const std::vector<Eigen::Vector3f>& nodes = ground_.points();
  clearance_.assign(nodes.size(), std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    // Euclidean distance to the nearest obstacle point: a canopy well above the mast is clear.
    float d = std::numeric_limits<float>::infinity();
    if (obstacle_index.size() > 0) obstacle_index.Nearest(nodes[i], &d);
    clearance_[i] = d;
  }
  std::vector<std::vector<Edge>> adjacency(nodes.size());
  const float climb = std::tan(params_.max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!Clear(i)) continue;
    for (const std::size_t j : ground_.Knn(nodes[i], static_cast<std::size_t>(params_.k) + 1)) {
      if (j == i || !Clear(j)) continue;
      const float length = (nodes[j] - nodes[i]).norm();
      const float rise = std::abs(nodes[j].z() - nodes[i].z());
      const float run = (nodes[j] - nodes[i]).head<2>().norm();
      // A slope the robot climbs, plus a step it climbs: no edge up a cliff or down a drop.
      if (length > params_.max_edge || rise > params_.max_step + climb * run) continue;
      // Both ends clear and the edge short: its midpoint stays within half an edge of them.
      adjacency[i].push_back({static_cast<std::uint32_t>(j), length});
      adjacency[j].push_back({static_cast<std::uint32_t>(i), length});
    }
  }
  // Each node's edges by neighbour, once each, laid out one node after the other.
  first_edge_.assign(nodes.size() + 1, 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    std::vector<Edge>& out = adjacency[i];
    std::sort(out.begin(), out.end(), [](const Edge& a, const Edge& b) { return a.to < b.to; });
    out.erase(std::unique(out.begin(), out.end(),
                          [](const Edge& a, const Edge& b) { return a.to == b.to; }),
              out.end());
    first_edge_[i + 1] = first_edge_[i] + static_cast<std::uint32_t>(out.size());
  }
  edges_.reserve(first_edge_.back());
  for (const std::vector<Edge>& out : adjacency)
    edges_.insert(edges_.end(), out.begin(), out.end());
}

GroundGraph::~GroundGraph() = default;
GroundGraph::GroundGraph(GroundGraph&&) noexcept = default;

std::size_t GroundGraph::nodes() const { return ground_.size(); }

std::size_t GroundGraph::edges() const { return edges_.size() / 2; }

bool GroundGraph::Clear(std::size_t i) const { return clearance_[i] >= params_.clearance; }

long GroundGraph::Attach(const Eigen::Vector3f& q) const {
  for (const std::size_t i : ground_.Radius(q, params_.max_edge)) {
    if (Clear(i)) return static_cast<long>(i);
  }
  return -1;
}

std::vector<float> GroundGraph::DistancesFrom(long source) const {
  std::vector<float> g;
  Dijkstra(source, {}, g);
  return g;
}

std::vector<float> GroundGraph::DistancesTo(long source, const std::vector<long>& targets) const {
  std::vector<float> g;
  Dijkstra(source, targets, g);
  std::vector<float> d(targets.size(), std::numeric_limits<float>::infinity());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (targets[t] >= 0 && static_cast<std::size_t>(targets[t]) < g.size()) {
      d[t] = g[static_cast<std::size_t>(targets[t])];
    }
  }
  return d;
}

// A node's length is final once it leaves the open set, so with targets the search stops when the
// last of them has: their lengths are those of the whole search, bit for bit (the same steps up to
// there).
void GroundGraph::Dijkstra(long source, const std::vector<long>& targets,
                           std::vector<float>& g) const {
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t n = ground_.size();
  g.assign(n, inf);
  if (source < 0 || static_cast<std::size_t>(source) >= n) return;
  std::vector<std::uint8_t> wanted(targets.empty() ? 0 : n, 0);
  std::size_t remaining = 0;
  for (const long t : targets) {
    if (t < 0 || static_cast<std::size_t>(t) >= n || wanted[static_cast<std::size_t>(t)]) continue;
    wanted[static_cast<std::size_t>(t)] = 1;
    ++remaining;
  }
  MonotoneQueue open;
  g[static_cast<std::size_t>(source)] = 0.0f;
  open.Push(0.0f, static_cast<std::uint32_t>(source));
  while (!open.empty()) {
    const auto [d, u] = open.Pop();
    if (d > g[u]) continue;
    if (!wanted.empty() && wanted[u] && --remaining == 0) return;
    for (std::uint32_t k = first_edge_[u]; k < first_edge_[u + 1]; ++k) {
      const Edge& e = edges_[k];
      if (d + e.length < g[e.to]) {
        g[e.to] = d + e.length;
        open.Push(g[e.to], e.to);
      }
    }
  }
}

GeodesicPath GroundGraph::Find(const Eigen::Vector3f& from, const Eigen::Vector3f& to) const {
  GeodesicPath path;
  if (!from.allFinite() || !to.allFinite()) {
    throw PlannerInputError("geodesic: start and goal must be finite");
  }
  const long start = Attach(from), goal = Attach(to);
  if (start < 0) {
    path.status = PathStatus::kStartBlocked;
    return path;
  }
  if (goal < 0) {
    path.status = PathStatus::kGoalBlocked;
    return path;
  }
  const std::vector<Eigen::Vector3f>& nodes = ground_.points();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> g(nodes.size(), inf);
  std::vector<long> parent(nodes.size(), -1);
  std::vector<bool> closed(nodes.size(), false);
  OpenSet open;  // (f = g + h, node); ties by node index
  g[start] = 0.0f;
  open.Push((nodes[goal] - nodes[start]).norm(), static_cast<std::uint32_t>(start));
  while (!open.empty()) {
    const std::uint32_t u = open.Pop().node;
    if (closed[u]) continue;
    closed[u] = true;
    if (static_cast<long>(u) == goal) break;
    for (std::uint32_t k = first_edge_[u]; k < first_edge_[u + 1]; ++k) {
      const Edge& e = edges_[k];
      const float candidate = g[u] + e.length;
      if (candidate < g[e.to]) {
        g[e.to] = candidate;
        parent[e.to] = u;
        open.Push(candidate + (nodes[goal] - nodes[e.to]).norm(), e.to);
      }
    }
  }
  if (g[goal] == inf) return path;  // kUnreachable
  for (long v = goal; v >= 0; v = parent[v]) path.nodes.push_back(static_cast<std::size_t>(v));
  std::reverse(path.nodes.begin(), path.nodes.end());
  for (const std::size_t v : path.nodes) path.points.push_back(nodes[v]);
  path.length = g[goal];
  path.status = PathStatus::kFound;
  return path;
}

}  // namespace autoscan::planner

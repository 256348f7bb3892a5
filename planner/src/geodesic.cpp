#include "autoscan/planner/geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "autoscan/planner/planner_error.h"
#include "search_queues.h"

namespace autoscan::planner {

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
  clear_.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    // Euclidean distance to the obstacle points: a canopy well above the mast is clear.
    clear_[i] = !obstacle_index.AnyNearer(nodes[i], params_.clearance);
  }
  // Each edge once as found (from a node to one of its neighbours), both ways in the graph.
  struct Found {
    std::uint32_t from, to;
    float length;
  };
  std::vector<Found> found;
  found.reserve(nodes.size() * static_cast<std::size_t>(params_.k));
  const float climb = std::tan(params_.max_slope_deg * std::numbers::pi_v<float> / 180.0f);
  PointIndex::KnnScratch scratch;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!Clear(i)) continue;
    for (const std::size_t j :
         ground_.Knn(nodes[i], static_cast<std::size_t>(params_.k) + 1, scratch)) {
      if (j == i || !Clear(j)) continue;
      const float length = (nodes[j] - nodes[i]).norm();
      const float rise = std::abs(nodes[j].z() - nodes[i].z());
      const float run = (nodes[j] - nodes[i]).head<2>().norm();
      // A slope the robot climbs, plus a step it climbs: no edge up a cliff or down a drop.
      if (length > params_.max_edge || rise > params_.max_step + climb * run) continue;
      // Both ends clear and the edge short: its midpoint stays within half an edge of them.
      found.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), length});
    }
  }
  // Laid out node by node (a counting sort), then each node's edges by neighbour, once each (an
  // edge found from both ends has the same length either way).
  std::vector<std::uint32_t> start(nodes.size() + 1, 0);
  for (const Found& f : found) {
    ++start[f.from + 1];
    ++start[f.to + 1];
  }
  for (std::size_t i = 0; i < nodes.size(); ++i) start[i + 1] += start[i];
  std::vector<Edge> all(start.back());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const Found& f : found) {
      all[fill[f.from]++] = {f.to, f.length};
      all[fill[f.to]++] = {f.from, f.length};
    }
  }
  first_edge_.assign(nodes.size() + 1, 0);
  edges_.reserve(all.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const auto first = all.begin() + start[i], last = all.begin() + start[i + 1];
    std::sort(first, last, [](const Edge& a, const Edge& b) { return a.to < b.to; });
    const auto end =
        std::unique(first, last, [](const Edge& a, const Edge& b) { return a.to == b.to; });
    edges_.insert(edges_.end(), first, end);
    first_edge_[i + 1] = static_cast<std::uint32_t>(edges_.size());
  }
}

GroundGraph::~GroundGraph() = default;
GroundGraph::GroundGraph(GroundGraph&&) noexcept = default;

std::size_t GroundGraph::nodes() const { return ground_.size(); }

std::size_t GroundGraph::edges() const { return edges_.size() / 2; }

bool GroundGraph::Clear(std::size_t i) const { return clear_[i] != 0; }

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
  detail::MonotoneQueue open;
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
  detail::OpenSet open;  // (f = g + h, node); ties by node index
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

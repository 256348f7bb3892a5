#include "autoscan/planner/geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <string>

#include "autoscan/planner/planner_error.h"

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
  clearance_.assign(nodes.size(), std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    // Euclidean distance to the nearest obstacle point: a canopy well above the mast is clear.
    float d = std::numeric_limits<float>::infinity();
    if (obstacle_index.size() > 0) obstacle_index.Nearest(nodes[i], &d);
    clearance_[i] = d;
  }
  adjacency_.resize(nodes.size());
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
      adjacency_[i].push_back({static_cast<std::uint32_t>(j), length});
      adjacency_[j].push_back({static_cast<std::uint32_t>(i), length});
    }
  }
  for (auto& edges : adjacency_) {
    std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.to < b.to; });
    edges.erase(std::unique(edges.begin(), edges.end(),
                            [](const Edge& a, const Edge& b) { return a.to == b.to; }),
                edges.end());
  }
}

GroundGraph::~GroundGraph() = default;
GroundGraph::GroundGraph(GroundGraph&&) noexcept = default;

std::size_t GroundGraph::nodes() const { return ground_.size(); }

std::size_t GroundGraph::edges() const {
  std::size_t total = 0;
  for (const auto& e : adjacency_) total += e.size();
  return total / 2;
}

bool GroundGraph::Clear(std::size_t i) const { return clearance_[i] >= params_.clearance; }

long GroundGraph::Attach(const Eigen::Vector3f& q) const {
  for (const std::size_t i : ground_.Radius(q, params_.max_edge)) {
    if (Clear(i)) return static_cast<long>(i);
  }
  return -1;
}

std::vector<float> GroundGraph::DistancesFrom(long source) const {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> g(ground_.size(), inf);
  if (source < 0 || static_cast<std::size_t>(source) >= ground_.size()) return g;
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[static_cast<std::size_t>(source)] = 0.0f;
  open.push({0.0f, static_cast<std::uint32_t>(source)});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > g[u]) continue;
    for (const Edge& e : adjacency_[u]) {
      if (d + e.length < g[e.to]) {
        g[e.to] = d + e.length;
        open.push({g[e.to], e.to});
      }
    }
  }
  return g;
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
  using Entry = std::pair<float, std::uint32_t>;  // (f = g + h, node); ties by node index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[start] = 0.0f;
  open.push({(nodes[goal] - nodes[start]).norm(), static_cast<std::uint32_t>(start)});
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (closed[u]) continue;
    closed[u] = true;
    if (static_cast<long>(u) == goal) break;
    for (const Edge& e : adjacency_[u]) {
      const float candidate = g[u] + e.length;
      if (candidate < g[e.to]) {
        g[e.to] = candidate;
        parent[e.to] = u;
        open.push({candidate + (nodes[goal] - nodes[e.to]).norm(), e.to});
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

#include "clearance_map.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>

namespace autoscan::planner {
namespace {

constexpr int kNeighbours = 8;
constexpr long kDx[kNeighbours] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr long kDy[kNeighbours] = {0, 0, 1, -1, 1, -1, 1, -1};

}  // namespace

ClearanceMap::ClearanceMap(const DrivableRaster& area) : area_(area) {
  const long nx = area_.nx, ny = area_.ny;
  const float inf = std::numeric_limits<float>::infinity();
  const auto cell = static_cast<float>(area_.cell);
  const float diagonal = cell * std::sqrt(2.0f);
  distance_.assign(static_cast<std::size_t>(nx * ny), inf);
  // Off the raster counts as undrivable: a border cell is one cell from it.
  const auto at = [&](long x, long y) -> float {
    if (x < 0 || y < 0 || x >= nx || y >= ny) return 0.0f;
    return distance_[static_cast<std::size_t>(y * nx + x)];
  };
  for (long y = 0; y < ny; ++y) {
    for (long x = 0; x < nx; ++x) {
      if (!area_.At(x, y)) distance_[static_cast<std::size_t>(y * nx + x)] = 0.0f;
    }
  }
  for (long y = 0; y < ny; ++y) {
    for (long x = 0; x < nx; ++x) {
      float& d = distance_[static_cast<std::size_t>(y * nx + x)];
      d = std::min({d, at(x - 1, y) + cell, at(x, y - 1) + cell, at(x - 1, y - 1) + diagonal,
                    at(x + 1, y - 1) + diagonal});
    }
  }
  for (long y = ny; y-- > 0;) {
    for (long x = nx; x-- > 0;) {
      float& d = distance_[static_cast<std::size_t>(y * nx + x)];
      d = std::min({d, at(x + 1, y) + cell, at(x, y + 1) + cell, at(x + 1, y + 1) + diagonal,
                    at(x - 1, y + 1) + diagonal});
    }
  }
  // From centre to centre so far: the undrivable cell reaches half a cell nearer.
  for (float& d : distance_) d = std::max(0.0f, d - 0.5f * cell);
  reached_.assign(distance_.size(), 0);
}

long ClearanceMap::Index(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = (p - area_.origin) / area_.cell;
  const long x = std::lround(q.x()), y = std::lround(q.y());
  if (x < 0 || y < 0 || x >= area_.nx || y >= area_.ny) return -1;
  return y * area_.nx + x;
}

Eigen::Vector2d ClearanceMap::Centre(long index) const {
  return area_.Centre(index % area_.nx, index / area_.nx);
}

bool ClearanceMap::Free(const Eigen::Vector2d& p, double clearance) const {
  const long i = Index(p);
  return i >= 0 && distance_[static_cast<std::size_t>(i)] >= clearance;
}

bool ClearanceMap::SegmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               double clearance) const {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * area_.cell))));
  for (int k = 0; k <= steps; ++k) {
    if (!Free(a + (b - a) * (static_cast<double>(k) / steps), clearance)) return false;
  }
  return true;
}

void ClearanceMap::FloodFrom(const Eigen::Vector2d& start, double clearance) {
  // The free cell nearest the start: breadth first over all cells from the start's.
  const long n = area_.nx * area_.ny;
  long seed = -1;
  const long first = Index(start);
  if (first >= 0) {
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(n), 0);
    std::deque<long> open = {first};
    seen[static_cast<std::size_t>(first)] = 1;
    while (!open.empty() && seed < 0) {
      const long i = open.front();
      open.pop_front();
      if (distance_[static_cast<std::size_t>(i)] >= clearance) {
        seed = i;
        break;
      }
      for (int k = 0; k < kNeighbours; ++k) {
        const long x = i % area_.nx + kDx[k], y = i / area_.nx + kDy[k];
        if (x < 0 || y < 0 || x >= area_.nx || y >= area_.ny) continue;
        const long j = y * area_.nx + x;
        if (!seen[static_cast<std::size_t>(j)]) {
          seen[static_cast<std::size_t>(j)] = 1;
          open.push_back(j);
        }
      }
    }
  }
  if (seed < 0) return;
  std::deque<long> open = {seed};
  reached_[static_cast<std::size_t>(seed)] = 1;
  while (!open.empty()) {
    const long i = open.front();
    open.pop_front();
    for (int k = 0; k < kNeighbours; ++k) {
      const long x = i % area_.nx + kDx[k], y = i / area_.nx + kDy[k];
      if (x < 0 || y < 0 || x >= area_.nx || y >= area_.ny) continue;
      const long j = y * area_.nx + x;
      if (reached_[static_cast<std::size_t>(j)] ||
          distance_[static_cast<std::size_t>(j)] < clearance) {
        continue;
      }
      reached_[static_cast<std::size_t>(j)] = 1;
      open.push_back(j);
    }
  }
}

bool ClearanceMap::Reached(const Eigen::Vector2d& p) const {
  const long i = Index(p);
  if (i < 0) return false;
  if (reached_[static_cast<std::size_t>(i)]) return true;
  for (int k = 0; k < kNeighbours; ++k) {
    const long x = i % area_.nx + kDx[k], y = i / area_.nx + kDy[k];
    if (x >= 0 && y >= 0 && x < area_.nx && y < area_.ny &&
        reached_[static_cast<std::size_t>(y * area_.nx + x)]) {
      return true;
    }
  }
  return false;
}

std::vector<Eigen::Vector2d> ClearanceMap::Path(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                                double narrow, double wide) const {
  const long from = Index(a), to = Index(b);
  if (from < 0 || to < 0) return {};
  const long n = area_.nx * area_.ny;
  const auto cost_of = [&](int k, long j) {
    const double tight =
        wide > narrow
            ? std::clamp((wide - distance_[static_cast<std::size_t>(j)]) / (wide - narrow), 0.0,
                         1.0)
            : 0.0;
    return area_.cell * (k < 4 ? 1.0 : std::sqrt(2.0)) * (1.0 + 3.0 * tight);
  };
  const Eigen::Vector2d goal = Centre(to);
  const auto heuristic = [&](long i) { return (Centre(i) - goal).norm(); };
  std::vector<double> g(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<long> came(static_cast<std::size_t>(n), -1);
  using Entry = std::pair<double, long>;  // (f, cell); ties by the cell's index
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[static_cast<std::size_t>(from)] = 0.0;
  open.emplace(heuristic(from), from);
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == to) break;
    if (f > g[static_cast<std::size_t>(i)] + heuristic(i) + 1e-9) continue;  // a stale entry
    for (int k = 0; k < kNeighbours; ++k) {
      const long x = i % area_.nx + kDx[k], y = i / area_.nx + kDy[k];
      if (x < 0 || y < 0 || x >= area_.nx || y >= area_.ny) continue;
      const long j = y * area_.nx + x;
      if (j != to && distance_[static_cast<std::size_t>(j)] < narrow) continue;
      const double through = g[static_cast<std::size_t>(i)] + cost_of(k, j);
      if (through < g[static_cast<std::size_t>(j)]) {
        g[static_cast<std::size_t>(j)] = through;
        came[static_cast<std::size_t>(j)] = i;
        open.emplace(through + heuristic(j), j);
      }
    }
  }
  if (from != to && came[static_cast<std::size_t>(to)] < 0) return {};
  std::vector<Eigen::Vector2d> path = {b};
  for (long i = came[static_cast<std::size_t>(to)]; i >= 0 && i != from;
       i = came[static_cast<std::size_t>(i)]) {
    path.push_back(Centre(i));
  }
  path.push_back(a);
  std::reverse(path.begin(), path.end());
  return Shorten(std::move(path), wide);
}

// Greedy line of sight: from each kept point, on to the farthest point the straight line
// reaches free.
std::vector<Eigen::Vector2d> ClearanceMap::Shorten(std::vector<Eigen::Vector2d> path,
                                                   double clearance) const {
  std::vector<Eigen::Vector2d> out = {path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = i + 1;
    while (j + 1 < path.size() && SegmentFree(path[i], path[j + 1], clearance)) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace autoscan::planner

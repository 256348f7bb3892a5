#include "autoscan/planner/octree_frontier.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "autoscan/planner/obstacle_band.h"

namespace autoscan::planner {
namespace {

using CellKey = std::pair<long, long>;  // a column: x and y in cells of the resolution

// A column of the projected map: its ground (lowest occupied voxel's bottom and the voxel's
// centre height) and whether anything stands in the obstacle band above it.
struct Column {
  float ground_bottom = std::numeric_limits<float>::infinity();
  float ground_z = 0.0f;
  float free_bottom = std::numeric_limits<float>::infinity();  // lowest free voxel's bottom
  bool grazed = false;  // no return from its ground: a neighbour's, rays passed just above
  bool obstacle = false;
};

}  // namespace

struct OctreeFrontier::Impl {
  explicit Impl(const FrontierExplorerParams& p) : params(p), tree(p.resolution) {}

  CellKey KeyOf(float x, float y) const {
    return {static_cast<long>(std::floor(x / params.resolution)),
            static_cast<long>(std::floor(y / params.resolution))};
  }
  static constexpr std::size_t kOutside = ~std::size_t{0};
  // The index of a cell key's column on the projection's grid, or kOutside.
  std::size_t IndexOf(const CellKey& k) const {
    const long x = k.first - lo.first, y = k.second - lo.second;
    if (x < 0 || y < 0 || x >= nx || y >= ny) return kOutside;
    return static_cast<std::size_t>(y * nx + x);
  }
  const Column* Find(const CellKey& k) const {
    const std::size_t i = IndexOf(k);
    return i == kOutside ? nullptr : &columns[i];
  }
  // Calls visit(column) for every column an octree leaf of edge `size` centred at (x, y) covers.
  template <class Visit>
  void ForColumns(double x, double y, double size, const Visit& visit) {
    const double half = 0.5 * size - 0.25 * params.resolution;  // centres strictly inside
    const CellKey a = KeyOf(static_cast<float>(x - half), static_cast<float>(y - half));
    const CellKey b = KeyOf(static_cast<float>(x + half), static_cast<float>(y + half));
    for (long cy = a.second; cy <= b.second; ++cy) {
      for (long cx = a.first; cx <= b.first; ++cx) {
        const std::size_t i = IndexOf({cx, cy});
        if (i != kOutside) visit(columns[i]);
      }
    }
  }
  Cell State(const CellKey& k) const {
    const Column* c = Find(k);
    if (c == nullptr || !std::isfinite(c->ground_bottom)) return Cell::kUnknown;
    return c->obstacle ? Cell::kObstacle : Cell::kFree;
  }

  FrontierExplorerParams params;
  octomap::OcTree tree;
  // The projected map: a dense grid over the octree's extent (a column with no ground is
  // unknown).
  CellKey lo{0, 0};
  long nx = 0, ny = 0;
  std::vector<Column> columns;
};

OctreeFrontier::OctreeFrontier(const FrontierExplorerParams& params)
    : impl_((params.Validate(), std::make_unique<Impl>(params))) {}
OctreeFrontier::~OctreeFrontier() = default;
OctreeFrontier::OctreeFrontier(OctreeFrontier&&) noexcept = default;
OctreeFrontier& OctreeFrontier::operator=(OctreeFrontier&&) noexcept = default;

double OctreeFrontier::Insert(const std::vector<Eigen::Vector3f>& points_W,
                              const Eigen::Vector3f& sensor) {
  const auto start = std::chrono::steady_clock::now();
  octomap::Pointcloud cloud;
  cloud.reserve(points_W.size());
  for (const Eigen::Vector3f& p : points_W) {
    if (p.allFinite()) cloud.push_back(p.x(), p.y(), p.z());
  }
  // Discretized: one ray per endpoint voxel, each voxel updated once per scan.
  impl_->tree.insertPointCloud(cloud, octomap::point3d(sensor.x(), sensor.y(), sensor.z()),
                               impl_->params.max_range, false, true);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

OctreeFrontier::State OctreeFrontier::At(const Eigen::Vector3f& p) const {
  const octomap::OcTreeNode* node = impl_->tree.search(p.x(), p.y(), p.z());
  if (node == nullptr) return State::kUnknown;
  return impl_->tree.isNodeOccupied(node) ? State::kOccupied : State::kFree;
}

// Over the leaves (a pruned leaf covers several columns): each column's lowest occupied and lowest
// free voxel; then the columns no return came from but rays grazed (a free voxel within one voxel
// of a neighbour's ground: the gaps between the far rings of a scan) are taken as free ground,
// the others dropped as unknown; then what stands in the obstacle band above each ground.
void OctreeFrontier::Project() {
  Impl& m = *impl_;
  const octomap::OcTree& tree = m.tree;
  const float res = m.params.resolution;
  m.columns.clear();
  m.nx = m.ny = 0;
  if (tree.size() == 0) return;
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  m.lo = m.KeyOf(static_cast<float>(x0), static_cast<float>(y0));
  const CellKey hi = m.KeyOf(static_cast<float>(x1), static_cast<float>(y1));
  m.nx = hi.first - m.lo.first + 1;
  m.ny = hi.second - m.lo.second + 1;
  m.columns.assign(static_cast<std::size_t>(m.nx * m.ny), Column{});
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    const double size = it.getSize();
    const auto bottom = static_cast<float>(it.getZ() - 0.5 * size);
    const bool occupied = tree.isNodeOccupied(*it);
    m.ForColumns(it.getX(), it.getY(), size, [&](Column& c) {
      if (!occupied) {
        c.free_bottom = std::min(c.free_bottom, bottom);
      } else if (bottom < c.ground_bottom) {
        c.ground_bottom = bottom;
        c.ground_z = bottom + 0.5f * res;
      }
    });
  }
  // Grazed columns take their lowest grounded neighbour's ground, from the ground seen before
  // this pass (no column's taking spreads to the next).
  const std::vector<Column> seen = m.columns;
  for (long y = 0; y < m.ny; ++y) {
    for (long x = 0; x < m.nx; ++x) {
      Column& c = m.columns[static_cast<std::size_t>(y * m.nx + x)];
      if (std::isfinite(c.ground_bottom) || !std::isfinite(c.free_bottom)) continue;
      const Column* lowest = nullptr;
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dx = -1; dx <= 1; ++dx) {
          const long ax = x + dx, ay = y + dy;
          if (ax < 0 || ay < 0 || ax >= m.nx || ay >= m.ny) continue;
          const Column& n = seen[static_cast<std::size_t>(ay * m.nx + ax)];
          if (!std::isfinite(n.ground_bottom)) continue;
          if (lowest == nullptr || n.ground_bottom < lowest->ground_bottom) lowest = &n;
        }
      }
      if (lowest != nullptr && c.free_bottom <= lowest->ground_bottom + res) {
        c.ground_bottom = lowest->ground_bottom;
        c.ground_z = lowest->ground_z;
        c.grazed = true;
      }
    }
  }
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const auto bottom = static_cast<float>(it.getZ() - 0.5 * size);
    m.ForColumns(it.getX(), it.getY(), size, [&](Column& c) {
      // The voxel starts inside the band above the column's ground voxel (a pruned one may
      // reach higher).
      const float above = bottom - c.ground_bottom;
      if (!c.grazed && above >= kObstacleBandLow && above <= kObstacleBandHigh) c.obstacle = true;
    });
  }
}

OctreeFrontier::Cell OctreeFrontier::CellAt(float x, float y) const {
  return impl_->State(impl_->KeyOf(x, y));
}

std::vector<Eigen::Vector3f> OctreeFrontier::FrontierCells() const {
  const Impl& m = *impl_;
  std::vector<Eigen::Vector3f> cells;
  for (long y = 0; y < m.ny; ++y) {
    for (long x = 0; x < m.nx; ++x) {
      const CellKey k{m.lo.first + x, m.lo.second + y};
      if (m.State(k) != Cell::kFree) continue;
      const CellKey around[4] = {{k.first + 1, k.second},
                                 {k.first - 1, k.second},
                                 {k.first, k.second + 1},
                                 {k.first, k.second - 1}};
      if (std::none_of(std::begin(around), std::end(around),
                       [&](const CellKey& n) { return m.State(n) == Cell::kUnknown; })) {
        continue;
      }
      cells.emplace_back((static_cast<float>(k.first) + 0.5f) * m.params.resolution,
                         (static_cast<float>(k.second) + 0.5f) * m.params.resolution,
                         m.Find(k)->ground_z);
    }
  }
  return cells;
}

std::vector<FrontierCluster> OctreeFrontier::Clusters(
    const std::vector<Eigen::Vector3f>& frontier) const {
  std::map<CellKey, Eigen::Vector3f> cells;
  for (const Eigen::Vector3f& c : frontier) cells.emplace(impl_->KeyOf(c.x(), c.y()), c);
  std::vector<FrontierCluster> clusters;
  std::map<CellKey, bool> done;
  for (const auto& [seed, unused] : cells) {
    if (done[seed]) continue;
    FrontierCluster cluster;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    std::vector<CellKey> todo{seed};
    done[seed] = true;
    while (!todo.empty()) {
      const CellKey cell = todo.back();
      todo.pop_back();
      ++cluster.cells;
      sum += cells.at(cell);
      for (long dx = -1; dx <= 1; ++dx) {
        for (long dy = -1; dy <= 1; ++dy) {
          const CellKey next{cell.first + dx, cell.second + dy};
          if (!cells.contains(next) || done[next]) continue;
          done[next] = true;
          todo.push_back(next);
        }
      }
    }
    cluster.centroid = sum / static_cast<float>(cluster.cells);
    cluster.size_m = static_cast<float>(cluster.cells) * impl_->params.resolution;
    clusters.push_back(cluster);
  }
  return clusters;
}

std::size_t OctreeFrontier::memory_bytes() const { return impl_->tree.memoryUsage(); }
std::size_t OctreeFrontier::leaves() const { return impl_->tree.getNumLeafNodes(); }

}  // namespace autoscan::planner

#include "autoscan/planner/frontier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "autoscan/core/voxel_key.h"
#include "autoscan/planner/planner_error.h"

namespace autoscan::planner {
namespace {

// 32 bits per axis, offset so that negative cells sort below positive ones.
constexpr long kOffset = 1L << 30;

}  // namespace

FrontierGrid::FrontierGrid(float cell) : cell_(cell) {
  if (!(cell > 0.0f) || !std::isfinite(cell)) {
    throw PlannerInputError("frontier: the cell size must be a positive number of metres");
  }
}

std::uint64_t FrontierGrid::Key(long ix, long iy) const {
  return (static_cast<std::uint64_t>(ix + kOffset) << 32) |
         (static_cast<std::uint64_t>(iy + kOffset) & 0xFFFFFFFFu);
}

long FrontierGrid::Index(float v) const { return static_cast<long>(std::floor(v / cell_)); }

void FrontierGrid::Merge(Cell& into, std::uint8_t flags, float ground_z) {
  if ((flags & kGround) != 0 && ((into.flags & kGround) == 0 || ground_z < into.ground_z)) {
    into.ground_z = ground_z;
  }
  into.flags |= flags;
}

void FrontierGrid::MarkOne(const Eigen::Vector3f& p, std::uint8_t flag) {
  if (!p.allFinite()) return;
  Merge(cells_[Key(Index(p.x()), Index(p.y()))], flag, p.z());
}

std::vector<bool> FrontierGrid::Overhead(const std::vector<Eigen::Vector3f>& points,
                                         const std::vector<bool>& ground, float overhead) const {
  std::vector<bool> above(points.size(), false);
  if (!(overhead > 0.0f)) return above;
  // The lowest ground per cell, hashed by cell: a slot of `lowest`.
  core::VoxelIndex slot_of;
  std::vector<float> lowest;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!ground[i] || !points[i].allFinite()) continue;
    bool added = false;
    const std::uint32_t k = slot_of.FindOrAdd(Key(Index(points[i].x()), Index(points[i].y())),
                                              static_cast<std::uint32_t>(lowest.size()), added);
    if (added) lowest.push_back(points[i].z());
    lowest[k] = std::min(lowest[k], points[i].z());
  }
  if (lowest.empty()) return above;
  // Per cell holding obstacle points, the lowest ground of it and its 8 neighbours (+inf: none).
  core::VoxelIndex reference_of;
  std::vector<float> reference;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ground[i] || !points[i].allFinite()) continue;
    const long ix = Index(points[i].x()), iy = Index(points[i].y());
    bool added = false;
    const std::uint32_t r =
        reference_of.FindOrAdd(Key(ix, iy), static_cast<std::uint32_t>(reference.size()), added);
    if (added) {
      float least = std::numeric_limits<float>::infinity();
      for (long dy = -1; dy <= 1; ++dy) {
        for (long dx = -1; dx <= 1; ++dx) {
          if (const std::uint32_t* k = slot_of.Find(Key(ix + dx, iy + dy))) {
            least = std::min(least, lowest[*k]);
          }
        }
      }
      reference.push_back(least);
    }
    above[i] = points[i].z() > reference[r] + overhead;
  }
  return above;
}

void FrontierGrid::Mark(const std::vector<Eigen::Vector3f>& points, const std::vector<bool>& ground,
                        float overhead) {
  if (ground.size() != points.size()) {
    throw PlannerInputError("frontier: one ground flag per point is needed");
  }
  // Each finite point's cell, worked out once for the bounds and the passes below.
  std::vector<std::array<long, 2>> cell(points.size());
  long x0 = std::numeric_limits<long>::max(), y0 = x0, x1 = std::numeric_limits<long>::min();
  long y1 = x1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const long ix = Index(points[i].x()), iy = Index(points[i].y());
    cell[i] = {ix, iy};
    x0 = std::min(x0, ix);
    x1 = std::max(x1, ix);
    y0 = std::min(y0, iy);
    y1 = std::max(y1, iy);
  }
  if (x0 > x1) return;  // no finite point
  const double nx = static_cast<double>(x1 - x0) + 1.0, ny = static_cast<double>(y1 - y0) + 1.0;
  if (nx * ny > 4.0 * static_cast<double>(points.size()) + 1024.0) {
    const std::vector<bool> left_out = Overhead(points, ground, overhead);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!left_out[i]) MarkOne(points[i], ground[i] ? kGround : kObstacle);
    }
    return;
  }
  // The batch's cells on a dense grid over its bounds: flags or-ed, the lowest ground kept (the
  // first of equal heights, as one-by-one marking keeps it). The ground first, so that each
  // obstacle point is judged against the batch's ground around it (as Overhead() judges it).
  const long width = x1 - x0 + 1, height = y1 - y0 + 1;
  std::vector<Cell> batch(static_cast<std::size_t>(width * height));
  const auto cell_of = [&](std::size_t i) {
    return static_cast<std::size_t>((cell[i][1] - y0) * width + cell[i][0] - x0);
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ground[i] && points[i].allFinite()) Merge(batch[cell_of(i)], kGround, points[i].z());
  }
  std::vector<float> reference;  // per cell, the least ground of it and its 8 neighbours
  if (overhead > 0.0f) {
    reference.assign(batch.size(), std::numeric_limits<float>::infinity());
    for (long y = 0; y < height; ++y) {
      for (long x = 0; x < width; ++x) {
        float& least = reference[static_cast<std::size_t>(y * width + x)];
        for (long v = std::max(0L, y - 1); v <= std::min(height - 1, y + 1); ++v) {
          for (long u = std::max(0L, x - 1); u <= std::min(width - 1, x + 1); ++u) {
            const Cell& c = batch[static_cast<std::size_t>(v * width + u)];
            if ((c.flags & kGround) != 0) least = std::min(least, c.ground_z);
          }
        }
      }
    }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (ground[i] || !points[i].allFinite()) continue;
    const std::size_t k = cell_of(i);
    if (!reference.empty() && points[i].z() > reference[k] + overhead) continue;
    Merge(batch[k], kObstacle, points[i].z());
  }
  for (std::size_t k = 0; k < batch.size(); ++k) {
    const Cell& b = batch[k];
    if (b.flags == 0) continue;
    const long ix = x0 + static_cast<long>(k) % width, iy = y0 + static_cast<long>(k) / width;
    Merge(cells_[Key(ix, iy)], b.flags, b.ground_z);
  }
}

void FrontierGrid::MarkGround(const Eigen::Vector3f& p) { MarkOne(p, kGround); }
void FrontierGrid::MarkObstacle(const Eigen::Vector3f& p) { MarkOne(p, kObstacle); }

const FrontierGrid::Cell* FrontierGrid::Find(long ix, long iy) const {
  const auto it = cells_.find(Key(ix, iy));
  return it == cells_.end() ? nullptr : &it->second;
}

std::uint8_t FrontierGrid::Flags(long ix, long iy) const {
  const Cell* c = Find(ix, iy);
  return c == nullptr ? 0 : c->flags;
}

bool FrontierGrid::IsGround(const Eigen::Vector2f& p) const {
  return (Flags(Index(p.x()), Index(p.y())) & kGround) != 0;
}

bool FrontierGrid::IsKnown(const Eigen::Vector2f& p) const {
  return Flags(Index(p.x()), Index(p.y())) != 0;
}

std::vector<FrontierCell> FrontierGrid::Frontier(
    const std::function<bool(const Eigen::Vector2f&)>& keep) const {
  constexpr long kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<std::uint64_t> keys;
  for (const auto& [key, cell] : cells_) {
    if ((cell.flags & kGround) == 0) continue;
    const long ix = static_cast<long>(key >> 32) - kOffset;
    const long iy = static_cast<long>(key & 0xFFFFFFFFu) - kOffset;
    for (const auto& step : kSteps) {
      const long jx = ix + step[0], jy = iy + step[1];
      if (Flags(jx, jy) == 0) keys.push_back(Key(jx, jy));
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  const auto centre = [&](long ix, long iy) {
    return Eigen::Vector2f((static_cast<float>(ix) + 0.5f) * cell_,
                           (static_cast<float>(iy) + 0.5f) * cell_);
  };
  std::vector<FrontierCell> cells;
  for (const std::uint64_t key : keys) {
    const long ix = static_cast<long>(key >> 32) - kOffset;
    const long iy = static_cast<long>(key & 0xFFFFFFFFu) - kOffset;
    FrontierCell f;
    f.centre = centre(ix, iy);
    if (keep && !keep(f.centre)) continue;
    for (const auto& step : kSteps) {  // the first ground neighbour, in a fixed order
      const Cell* c = Find(ix + step[0], iy + step[1]);
      if (c != nullptr && (c->flags & kGround) != 0) {
        const Eigen::Vector2f g = centre(ix + step[0], iy + step[1]);
        f.ground = {g.x(), g.y(), c->ground_z};
        break;
      }
    }
    cells.push_back(f);
  }
  return cells;
}

int CountWithin(const std::vector<FrontierCell>& cells, const Eigen::Vector2f& p, float radius) {
  const float r2 = radius * radius;
  return static_cast<int>(std::count_if(cells.begin(), cells.end(), [&](const FrontierCell& c) {
    return (c.centre - p).squaredNorm() <= r2;
  }));
}

}  // namespace autoscan::planner

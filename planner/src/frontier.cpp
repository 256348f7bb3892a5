#include "autoscan/planner/frontier.h"

#include <algorithm>
#include <cmath>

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

void FrontierGrid::Mark(const Eigen::Vector3f& p, std::uint8_t flag) {
  if (!p.allFinite()) return;
  Cell& c = cells_[Key(Index(p.x()), Index(p.y()))];
  if (flag == kGround && ((c.flags & kGround) == 0 || p.z() < c.ground_z)) c.ground_z = p.z();
  c.flags |= flag;
}

void FrontierGrid::MarkGround(const Eigen::Vector3f& p) { Mark(p, kGround); }
void FrontierGrid::MarkObstacle(const Eigen::Vector3f& p) { Mark(p, kObstacle); }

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

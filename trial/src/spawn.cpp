#include "spawn.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/ground_truth.h"

namespace autoscan::trial {

namespace fs = std::filesystem;

core::Pose2 DrawSpawn(const sim::World& world, std::uint64_t seed, double margin) {
  constexpr double kCell = 0.5;
  const std::vector<Eigen::Vector2d> cells = sim::DrivableCells(world, kCell);
  std::set<std::pair<long, long>> drivable;
  const auto index = [](const Eigen::Vector2d& c) {
    return std::make_pair(std::lround(std::floor(c.x() / kCell)),
                          std::lround(std::floor(c.y() / kCell)));
  };
  for (const Eigen::Vector2d& c : cells) drivable.insert(index(c));
  const long reach = std::lround(std::ceil(margin / kCell));
  std::vector<Eigen::Vector2d> candidates;
  for (const Eigen::Vector2d& c : cells) {
    const auto [x, y] = index(c);
    bool free = true;
    for (long dx = -reach; dx <= reach && free; ++dx) {
      for (long dy = -reach; dy <= reach && free; ++dy) {
        if (std::hypot(dx, dy) * kCell > margin) continue;
        free = drivable.count({x + dx, y + dy}) != 0;
      }
    }
    if (free) candidates.push_back(c);
  }
  if (candidates.empty()) {
    throw core::InputError(world.spec().file + ": region: no drivable cell with " +
                           std::to_string(margin) +
                           " m free around it to draw a spawn from; use --seed 0 (the world's "
                           "robot.spawn)");
  }
  std::mt19937_64 rng(seed);
  const Eigen::Vector2d p = candidates[rng() % candidates.size()];
  const double yaw = static_cast<double>(rng() % 3600) / 3600.0 * 2.0 * std::numbers::pi;
  return {p.x(), p.y(), core::WrapAngle(yaw)};
}

void CheckSpawnInRegion(const sim::WorldSpec& spec) {
  const Eigen::Vector2d p(spec.robot.spawn.x, spec.robot.spawn.y);
  if (!spec.region.Contains(p)) {
    throw core::InputError(spec.file + ": robot.spawn (" + std::to_string(p.x()) + ", " +
                           std::to_string(p.y()) +
                           ") is outside the region; move the spawn into the region or widen it");
  }
}

}  // namespace autoscan::trial

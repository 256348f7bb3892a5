#include "spawn.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "autoscan/core/params.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/ground_truth.h"

namespace autoscan::trial {

namespace fs = std::filesystem;

namespace {

// The region's drivable cells with drivable cells at least `margin` all around.
std::vector<Eigen::Vector2d> SpawnCandidates(const sim::World& world, double margin) {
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
  return candidates;
}

}  // namespace

core::Pose2 DrawSpawn(sim::World& world, const sim::RobotModel& robot,
                      const sim::VehicleParams& drive, std::uint64_t seed, double margin) {
  const std::vector<Eigen::Vector2d> candidates = SpawnCandidates(world, margin);
  const std::string seed_flag = "--seed " + std::to_string(seed);
  if (candidates.empty()) {
    throw core::InputError(world.spec().file + ": " + seed_flag + ": the region has no drivable " +
                           "cell with " + core::FormatNumber(margin) +
                           " m free around it to draw a spawn from; use --seed 0 (the world's "
                           "robot.spawn)");
  }
  std::mt19937_64 rng(seed);
  std::string in_the_way;
  for (int draw = 0; draw < kSpawnDraws; ++draw) {
    const Eigen::Vector2d p = candidates[rng() % candidates.size()];
    const double yaw = static_cast<double>(rng() % 3600) / 3600.0 * 2.0 * std::numbers::pi;
    const core::Pose2 pose{p.x(), p.y(), core::WrapAngle(yaw)};
    try {
      sim::Vehicle::Spawn(world, robot, drive, pose);  // removed from the world again at once
      return pose;
    } catch (const sim::SpawnError& e) {
      in_the_way = e.in_the_way().empty() ? "is off the terrain" : "overlaps " + e.in_the_way();
    }
  }
  throw core::InputError(world.spec().file + ": " + seed_flag + ": none of the " +
                         std::to_string(kSpawnDraws) +
                         " spawns drawn from the seed is clear (the last one " + in_the_way +
                         "); try another seed, or --seed 0 (the world's robot.spawn)");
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

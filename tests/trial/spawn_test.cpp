// Seeded spawns: drawn from the drivable cells, checked against the exact geometry.

#include "spawn.h"

#include <gtest/gtest.h>

#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/sim/world_spec.h"
#include "test_support.h"

namespace autoscan::trial {
namespace {

// A plane with 0.2 m posts on a square grid of `pitch` [m] at 0.5 m cell corners: they slip
// between the centres of the 0.5 m drivable cells, so every cell counts as drivable.
std::string PostsWorld(const test::ScratchDir& dir, double pitch, double radius) {
  std::ostringstream yaml;
  yaml << "terrain:\n  plane: {size: [40, 40]}\nobjects:\n";
  const int n = static_cast<int>(radius / pitch) + 1;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      yaml << "  - {name: post_" << i + n << "_" << j + n << ", type: box, position: [" << i * pitch
           << ", " << j * pitch << ", 0], size: [0.2, 0.2, 1]}\n";
    }
  }
  yaml << "region:\n  disc: {center: [0, 0], radius: " << radius << "}\n";
  return dir.Write("posts.yaml", yaml.str());
}

TEST(SeededSpawn, IsDrawnAgainUntilTheRobotIsClearOfObjectsSmallerThanACell) {
  test::ScratchDir dir;
  sim::WorldSpec spec = sim::LoadWorldSpec(PostsWorld(dir, 1.5, 8.0));
  const sim::RobotModel robot = sim::LoadRobotFor(spec);
  sim::World world(spec);
  // A robot dropped anywhere here overlaps a post about every other time: one draw per seed
  // would put a dozen seeds into posts.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const core::Pose2 pose = DrawSpawn(world, robot, spec.robot.drive, seed);
    spec.robot.spawn = pose;
    EXPECT_NO_THROW(sim::Simulation(spec, robot)) << "seed " << seed;
    const core::Pose2 again = DrawSpawn(world, robot, spec.robot.drive, seed);
    EXPECT_EQ(again.x, pose.x);
    EXPECT_EQ(again.y, pose.y);
    EXPECT_EQ(again.yaw, pose.yaw);
  }
}

TEST(SeededSpawn, NoneClearIsAnErrorNamingTheSeed) {
  test::ScratchDir dir;
  const sim::WorldSpec spec = sim::LoadWorldSpec(PostsWorld(dir, 0.5, 4.0));
  const sim::RobotModel robot = sim::LoadRobotFor(spec);
  sim::World world(spec);
  const std::string e =
      test::ErrorOf<core::InputError>([&] { DrawSpawn(world, robot, spec.robot.drive, 3); });
  EXPECT_NE(e.find("posts.yaml: --seed 3: none of the 200 spawns drawn from the seed is clear "
                   "(the last one overlaps object 'post_"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("try another seed, or --seed 0"), std::string::npos) << e;
}

}  // namespace
}  // namespace autoscan::trial

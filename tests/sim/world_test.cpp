#include "autoscan/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "autoscan/core/pose.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/ground_truth.h"
#include "autoscan/sim/sample_meshes.h"
#include "autoscan/sim/simulation.h"
#include "test_support.h"
#include "third_party_files.h"

namespace autoscan::sim {
namespace {

using test::ErrorOf;

/// Float (single precision Bullet) ray casts over tens of metres [m].
constexpr double kRayTol = 2e-3;

WorldSpec Hills() { return LoadWorldSpec(test::SourcePath("worlds/hills.yaml")); }

TEST(World, TerrainHeightMatchesTheHeightfield) {
  const WorldSpec spec = Hills();
  const World world(spec);
  const Heightfield h(spec.terrain.heightfield);
  // Grid nodes lie on the mesh exactly, so the ray cast must find their height.
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {10.0, -7.5}, {-20.5, 13.0}}) {
    const std::optional<double> z = world.TerrainHeight(x, y);
    ASSERT_TRUE(z.has_value());
    EXPECT_NEAR(*z, h.HeightAt(x, y), kRayTol) << x << ", " << y;
  }
  EXPECT_FALSE(world.TerrainHeight(100.0, 0.0).has_value());  // off the 80 m terrain
}

TEST(World, ObjectsSitOnTheTerrainUnlessAbsolute) {
  WorldSpec spec = Hills();
  ObjectSpec box;
  box.name = "shed";
  box.size = {2, 2, 2};
  box.position = {8, 8, 0};
  spec.objects.push_back(box);
  box.name = "floating";
  box.absolute_z = true;
  box.position = {-8, 8, 20};
  spec.objects.push_back(box);
  const World world(spec);
  ASSERT_EQ(world.bodies().size(), 3u);
  EXPECT_NEAR(ComputeBounds(world.bodies()[1].mesh_W).min.z(), *world.TerrainHeight(8, 8), kRayTol);
  EXPECT_NEAR(ComputeBounds(world.bodies()[2].mesh_W).min.z(), 20.0, kRayTol);
  EXPECT_EQ(world.bodies()[1].semantic, SemanticClass::kOther);
  EXPECT_EQ(world.TriangleCount(), world.bodies()[0].mesh_W.triangles.size() + 2 * 12);
}

TEST(World, ObjectOffTheTerrainIsAnError) {
  WorldSpec spec = Hills();
  ObjectSpec box;
  box.name = "lost";
  box.position = {500, 0, 0};
  spec.objects.push_back(box);
  const std::string e = ErrorOf<InputError>([&] { World w(spec); });
  EXPECT_NE(e.find("object 'lost' at (500, 0) is off the terrain"), std::string::npos) << e;
}

TEST(World, ColladaTerrainInCentimetresLoadsInMetresTheRightWayUp) {
  // A 40 x 40 m irregular terrain written as a Z-up Collada document in centimetres, its node
  // shifted 3 m up: in metres, the right way up and where the node puts it, the robot settles
  // upright on it.
  test::ScratchDir dir;
  sim::TriangleMesh terrain = JitteredTerrain(40.0, 40, 1.0, 7);
  for (Eigen::Vector3d& v : terrain.vertices) v *= 100.0;  // in centimetres
  dir.Write("terrain.dae", test::ColladaDocument(terrain, 0.01, "<translate>0 0 300</translate>"));
  const std::string path =
      dir.Write("terrain.yaml", "terrain:\n  mesh: {file: terrain.dae}\nrobot:\n  urdf: " +
                                    test::SourcePath("robots/husky/husky.urdf") + "\n");
  Simulation sim(LoadWorldSpec(path));
  const Bounds3 own = ComputeBounds(terrain);
  const Bounds3 loaded = sim.world().TerrainBounds();
  EXPECT_NEAR(loaded.Size().x(), 0.01 * own.Size().x(), kRayTol);
  EXPECT_NEAR(loaded.Size().y(), 0.01 * own.Size().y(), kRayTol);
  EXPECT_NEAR(loaded.Size().z(), 0.01 * own.Size().z(), kRayTol);
  EXPECT_NEAR(loaded.min.z(), 0.01 * own.min.z() + 3.0, kRayTol);
  sim.Settle(1.0);
  const VehicleState& s = sim.vehicle().state();
  EXPECT_GT(s.X_WR.linear()(2, 2), 0.95);  // upright: the mesh is Z up
  const double clearance = s.X_WR.translation().z() - *sim.world().TerrainHeight(0, 0);
  EXPECT_NEAR(clearance, 0.132, 0.05);  // on its wheels (0.132 m on flat ground), on a slope
}

TEST(World, ReferenceColladaTerrainLoadsInMetresTheRightWayUp) {
  AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES();
  // Clearpath's agriculture world, placed as its launch files do (rotated by pi about z).
  test::ScratchDir dir;
  const std::string path = dir.Write(
      "agriculture.yaml", "terrain:\n  mesh: {file: " +
                              test::ReferencePath("worlds/agriculture/agriculture_world.dae") +
                              ", rpy_deg: [0, 0, 180]}\nrobot:\n  urdf: " +
                              test::SourcePath("robots/husky/husky.urdf") + "\n");
  Simulation sim(LoadWorldSpec(path));
  const Eigen::Vector3d size = sim.world().TerrainBounds().Size();
  EXPECT_NEAR(size.x(), 120.0, 1.0);  // published: about 120 x 160 m, 18 m of relief
  EXPECT_NEAR(size.y(), 160.0, 1.0);
  EXPECT_NEAR(size.z(), 18.0, 0.5);
  const double settle = sim.Settle(1.0);
  const VehicleState& s = sim.vehicle().state();
  const double clearance = s.X_WR.translation().z() - *sim.world().TerrainHeight(0, 0);
  std::printf("agriculture: settled in %.2f s, base %.3f m above the terrain\n", settle, clearance);
  EXPECT_LT(settle, 1.0);
  EXPECT_GT(s.X_WR.linear()(2, 2), 0.95);  // upright on the field: the mesh is Z up
  EXPECT_NEAR(clearance, 0.132, 0.03);     // resting on its wheels (0.132 m on flat ground)
}

TEST(World, APlaneCanBeRaisedAndTilted) {
  test::ScratchDir dir;
  const std::string file =
      dir.Write("tilted.yaml",
                "terrain:\n  plane: {size: [40, 40], position: [3, 0, 2], rpy_deg: [0, 10, 0]}\n"
                "region:\n  disc: {center: [3, 0], radius: 10}\n");
  const World world(LoadWorldSpec(file));
  const double slope = std::tan(10.0 * std::numbers::pi / 180.0);
  // Pitch +10 degrees turns the plane's +x downwards: z = 2 - (x - 3) tan 10 deg.
  ASSERT_TRUE(world.TerrainHeight(3.0, 0.0).has_value());
  EXPECT_NEAR(*world.TerrainHeight(3.0, 0.0), 2.0, 1e-6);
  EXPECT_NEAR(*world.TerrainHeight(8.0, 4.0), 2.0 - 5.0 * slope, 1e-6);
  EXPECT_NEAR(*world.TerrainHeight(-7.0, -3.0), 2.0 + 10.0 * slope, 1e-6);
  EXPECT_FALSE(world.TerrainHeight(30.0, 0.0).has_value());  // past its 20 m half size
  const std::string bad = test::ErrorOf<InputError>([&] {
    LoadWorldSpec(dir.Write("bad.yaml", "terrain:\n  plane: {size: [4, 4], rpy_deg: [0, 10]}\n"));
  });
  EXPECT_NE(bad.find("terrain.plane.rpy_deg: must be a list of 3 numbers"), std::string::npos)
      << bad;
}

TEST(Spawn, OffTheTerrainIsASpawnError) {
  WorldSpec spec = Hills();
  spec.robot.spawn = {39.9, 0, 0};  // the front wheels would hang past x = 40
  const std::string e = ErrorOf<SpawnError>([&] { Simulation s(spec); });
  EXPECT_NE(e.find("robot.spawn (39.9, 0): wheel 'front_left_wheel' is off the terrain"),
            std::string::npos)
      << e;
}

TEST(Spawn, InsideAnObjectIsASpawnError) {
  WorldSpec spec = LoadWorldSpec(test::SourcePath("worlds/flat.yaml"));
  ObjectSpec house;
  house.name = "house";
  house.size = {10, 10, 4};
  spec.objects.push_back(house);  // wholly around the spawn at the origin
  std::string e = ErrorOf<SpawnError>([&] { Simulation s(spec); });
  EXPECT_NE(e.find("overlaps object 'house'"), std::string::npos) << e;
  spec.objects.back().position = {0.9, 0, 0};  // its wall cuts through the robot
  spec.objects.back().size = {1, 4, 1};
  e = ErrorOf<SpawnError>([&] { Simulation s(spec); });
  EXPECT_NE(e.find("overlaps object 'house'"), std::string::npos) << e;
}

TEST(Spawn, UncheckedItStandsWhereAskedAndNamesNothingInTheWay) {
  WorldSpec spec = LoadWorldSpec(test::SourcePath("worlds/flat.yaml"));
  ObjectSpec post;
  post.name = "post";
  post.position = {3, 2, 0};
  post.size = {0.3, 0.3, 2};
  spec.objects.push_back(post);
  spec.robot.spawn = {3, 2, 0.5};  // the post stands in the robot's middle
  try {
    Simulation s(spec);
    ADD_FAILURE() << "a spawn inside the post was accepted";
  } catch (const SpawnError& e) {
    EXPECT_EQ(e.in_the_way(), "object 'post'");
  }
  const Simulation unchecked(spec, SpawnCheck::kNone);
  const Eigen::Isometry3d& X_WR = unchecked.vehicle().state().X_WR;
  EXPECT_NEAR(X_WR.translation().x(), 3.0, 1e-9);
  EXPECT_NEAR(X_WR.translation().y(), 2.0, 1e-9);
  EXPECT_NEAR(core::YawOf(X_WR), 0.5, 1e-9);
  // Off the terrain there is nowhere to stand, checked or not; nothing is in the way.
  spec.robot.spawn = {49.9, 0, 0};
  try {
    Simulation s(spec, SpawnCheck::kNone);
    ADD_FAILURE() << "a spawn off the terrain was accepted";
  } catch (const SpawnError& e) {
    EXPECT_TRUE(e.in_the_way().empty()) << e.in_the_way();
  }
}

TEST(Spawn, NoWheelsIsAClearError) {
  test::ScratchDir dir;
  const std::string urdf = dir.Write("cart.urdf", R"(<robot name="cart">
  <link name="base"><collision><geometry><box size="1 1 1"/></geometry></collision>
  <inertial><mass value="10"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
</robot>)");
  WorldSpec spec = LoadWorldSpec(test::SourcePath("worlds/flat.yaml"));
  spec.robot.urdf = urdf;
  const std::string e = ErrorOf<InputError>([&] { Simulation s(spec); });
  EXPECT_NE(e.find("cart.urdf: robot 'cart' has no wheels"), std::string::npos) << e;
  EXPECT_NE(e.find("type=\"continuous\""), std::string::npos) << e;
}

}  // namespace
}  // namespace autoscan::sim

namespace autoscan::sim {
namespace {

TEST(GroundTruth, DrivableCellsLeaveOutObjectFootprintsButNotCrowns) {
  const World streets(LoadWorldSpec(test::SourcePath("worlds/bench/streets.yaml")));
  // 44 x 44 m region less four 14 x 14 m blocks; the two kerb trees take only their trunks.
  const double area = 0.0625 * static_cast<double>(DrivableCells(streets).size());
  EXPECT_NEAR(area, 44.0 * 44.0 - 4 * 14.0 * 14.0, 1.0);
  const std::vector<Eigen::Vector2d> cells = DrivableCells(streets, 0.5);
  for (const Eigen::Vector2d& c : cells) {
    EXPECT_FALSE(std::abs(c.x() - 10) < 6.9 && std::abs(c.y() - 10) < 6.9) << c.transpose();
  }
  EXPECT_THROW(DrivableCells(streets, 0.0), InputError);
}

}  // namespace
}  // namespace autoscan::sim

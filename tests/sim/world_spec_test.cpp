#include "autoscan/sim/world_spec.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar_spec.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

using test::ErrorOf;

constexpr double kAngleTol = 1e-12;  // [rad], degree conversion round-off

class WorldSpecTest : public ::testing::Test {
 protected:
  std::string Load(const std::string& yaml) {
    const std::string path = dir_.Write("world.yaml", yaml);
    return ErrorOf<InputError>([&] { LoadWorldSpec(path); });
  }
  test::ScratchDir dir_;
};

TEST_F(WorldSpecTest, ShippedWorldsLoad) {
  for (const std::string name : {"flat", "hills", "ramps", "valley", "tuning/side_slope",
                                 "tuning/climb", "tuning/bumps", "tuning/mud"}) {
    const WorldSpec w = LoadWorldSpec(test::SourcePath("worlds/" + name + ".yaml"));
    EXPECT_EQ(w.name, name.substr(name.find('/') + 1));
    EXPECT_FALSE(w.robot.urdf.empty());
  }
  EXPECT_EQ(LoadWorldSpec(test::SourcePath("worlds/tuning/mud.yaml")).terrain.zones.size(), 3u);
}

TEST_F(WorldSpecTest, ReadsEveryPart) {
  const std::string path = dir_.Write("w.yaml", R"(
name: demo
terrain:
  heightfield: {size: [30, 20], resolution: 0.5, relief: 2, feature_size: 10, slope_deg: 5, seed: 3}
  friction: 0.8
objects:
  - {name: house, type: box, class: building, position: [5, 2, 0], yaw_deg: 90, size: [4, 3, 2.5]}
  - {type: tree, position: [-5, 0, 0], height: 5, crown_radius: 1.5}
robot:
  spawn: {x: 1, y: 2, yaw_deg: 45}
  drive: {max_wheel_torque: 15}
region:
  polygon: [[0, 0], [10, 0], [10, 5], [0, 5]]
physics: {step_hz: 480}
)");
  const WorldSpec w = LoadWorldSpec(path);
  EXPECT_EQ(w.terrain.kind, TerrainSpec::Kind::kHeightfield);
  EXPECT_EQ(w.terrain.heightfield.seed, 3u);
  EXPECT_EQ(w.terrain.friction, 0.8);
  ASSERT_EQ(w.objects.size(), 2u);
  EXPECT_EQ(w.objects[0].semantic, SemanticClass::kBuilding);
  EXPECT_NEAR(w.objects[0].rpy.z(), std::numbers::pi / 2, kAngleTol);
  EXPECT_EQ(w.objects[1].semantic, SemanticClass::kVegetation);  // trees default to vegetation
  EXPECT_EQ(w.objects[1].name, "tree_1");
  EXPECT_NEAR(w.robot.spawn.yaw, std::numbers::pi / 4, kAngleTol);
  EXPECT_EQ(w.robot.drive.max_wheel_torque, 15.0);
  EXPECT_EQ(w.region.Area(), 50.0);  // 10 x 5
  EXPECT_TRUE(w.region.Contains({5, 2}));
  EXPECT_FALSE(w.region.Contains({11, 2}));
  EXPECT_EQ(w.physics.step_hz, 480.0);
}

TEST_F(WorldSpecTest, MissingFileNamesIt) {
  const std::string e = ErrorOf<InputError>([&] { LoadWorldSpec(dir_.Path("absent.yaml")); });
  EXPECT_NE(e.find("absent.yaml: file not found"), std::string::npos) << e;
}

TEST_F(WorldSpecTest, MalformedYamlGivesTheLine) {
  const std::string e = Load("name: x\nterrain:\n  plane: {size: [1, 2]\n");
  EXPECT_NE(e.find("world.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST_F(WorldSpecTest, UnknownKeyGetsADidYouMean) {
  const std::string e = Load("name: x\nterain:\n  plane: {}\n");
  EXPECT_NE(e.find("world.yaml:2: unknown key 'terain'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'terrain'?"), std::string::npos) << e;
  const std::string nested = Load("terrain:\n  heightfield: {resolutoin: 1}\n");
  EXPECT_NE(nested.find("did you mean 'resolution'?"), std::string::npos) << nested;
}

TEST_F(WorldSpecTest, NanAndNegativeSizesAreRejected) {
  const std::string nan = Load("terrain:\n  heightfield: {relief: .nan}\n");
  EXPECT_NE(nan.find("terrain.heightfield.relief = nan: must be >= 0"), std::string::npos) << nan;
  const std::string negative = Load("terrain:\n  plane: {size: [-5, 10]}\n");
  EXPECT_NE(negative.find("terrain.plane.size: both sizes must be > 0"), std::string::npos)
      << negative;
  const std::string box =
      Load("terrain:\n  plane: {}\nobjects:\n  - {type: box, size: [1, -2, 1]}\n");
  EXPECT_NE(box.find("world.yaml:4: objects[0].size: every size must be > 0"), std::string::npos)
      << box;
}

TEST_F(WorldSpecTest, UnknownTypeOrClassIsNamed) {
  const std::string type = Load("terrain:\n  plane: {}\nobjects:\n  - {type: bx}\n");
  EXPECT_NE(type.find("objects[0].type = 'bx': unknown object type; did you mean 'box'?"),
            std::string::npos)
      << type;
  const std::string cls =
      Load("terrain:\n  plane: {}\nobjects:\n  - {type: box, class: bilding}\n");
  EXPECT_NE(cls.find("did you mean 'building'?"), std::string::npos) << cls;
}

TEST_F(WorldSpecTest, MissingMeshFileIsNamedWithItsResolvedPath) {
  const std::string e = Load("terrain:\n  mesh: {file: meshes/none.obj}\n");
  EXPECT_NE(e.find("terrain.mesh.file = 'meshes/none.obj': file not found"), std::string::npos)
      << e;
}

TEST_F(WorldSpecTest, MeshScaleIsOneNumberOrOnePerAxis) {
  dir_.Write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto spec_of = [&](const std::string& scale) {
    return LoadWorldSpec(dir_.Write("w.yaml",
                                    "terrain:\n  plane: {}\nobjects:\n  - {type: mesh, "
                                    "file: m.obj, scale: " +
                                        scale + "}\n"));
  };
  EXPECT_EQ(spec_of("0.01").objects[0].mesh_import.scale, Eigen::Vector3d::Constant(0.01));
  EXPECT_EQ(spec_of("[2, 2, 1]").objects[0].mesh_import.scale, Eigen::Vector3d(2, 2, 1));
  EXPECT_NE(Load("terrain:\n  plane: {}\nobjects:\n  - {type: mesh, file: m.obj, scale: [1, 2]}\n")
                .find("objects[0].scale: must be a list of 3 numbers"),
            std::string::npos);
  const std::string negative =
      Load("terrain:\n  plane: {}\nobjects:\n  - {type: mesh, file: m.obj, scale: [1, -2, 1]}\n");
  EXPECT_NE(negative.find("scale: every axis must be > 0"), std::string::npos) << negative;
  EXPECT_NE(negative.find("world.yaml:4"), std::string::npos) << negative;
}

TEST_F(WorldSpecTest, ModelAndPackageUrisResolveAgainstModelPathThenTheEnvironment) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string crate = dir_.Write("models/crate/meshes/crate.obj", tri);
  const std::string ground = dir_.Write("shared_models/field/meshes/field.obj", tri);
  const std::string world =
      dir_.Write("worlds/w.yaml",
                 "model_path: [../models]\n"
                 "terrain:\n  mesh: {file: 'package://field/meshes/field.obj'}\n"
                 "objects:\n  - {type: mesh, file: 'model://crate/meshes/crate.obj'}\n");
  // field is in neither the world's model_path nor the environment yet.
  ::unsetenv("GAZEBO_MODEL_PATH");
  const std::string missing = ErrorOf<InputError>([&] { LoadWorldSpec(world); });
  EXPECT_NE(missing.find("w.yaml:3: terrain.mesh.file = 'package://field/meshes/field.obj': file "
                         "not found (looked for "),
            std::string::npos)
      << missing;
  EXPECT_NE(missing.find("model_path: list or to GAZEBO_MODEL_PATH"), std::string::npos) << missing;
  ::setenv("GAZEBO_MODEL_PATH", ("/nonexistent:" + dir_.Path("shared_models")).c_str(), 1);
  const WorldSpec spec = LoadWorldSpec(world);
  ::unsetenv("GAZEBO_MODEL_PATH");
  EXPECT_TRUE(std::filesystem::equivalent(spec.terrain.mesh_path, ground))
      << spec.terrain.mesh_path;
  ASSERT_EQ(spec.objects.size(), 1u);
  EXPECT_TRUE(std::filesystem::equivalent(spec.objects[0].mesh_path, crate))
      << spec.objects[0].mesh_path;
}

TEST_F(WorldSpecTest, TerrainNeedsExactlyOneKind) {
  EXPECT_NE(Load("name: x\n").find("terrain is missing"), std::string::npos);
  EXPECT_NE(Load("terrain:\n  plane: {}\n  heightfield: {}\n")
                .find("exactly one of plane, heightfield, heightmap or mesh"),
            std::string::npos);
}

TEST_F(WorldSpecTest, DegenerateRegionIsRejected) {
  const std::string e =
      Load("terrain:\n  plane: {}\nregion:\n  polygon: [[0, 0], [1, 1], [2, 2]]\n");
  EXPECT_NE(e.find("encloses no area"), std::string::npos) << e;
}

TEST_F(WorldSpecTest, FrictionZonesNameAMaterialOrAFriction) {
  const std::string path = dir_.Write("z.yaml", R"(
terrain:
  plane: {}
  zones:
    - {material: ice, polygon: [[0, 0], [4, 0], [4, 4]]}
    - {name: puddle, friction: 0.3, polygon: [[10, 0], [12, 0], [12, 2], [10, 2]]}
)");
  const WorldSpec w = LoadWorldSpec(path);
  ASSERT_EQ(w.terrain.zones.size(), 2u);
  EXPECT_EQ(w.terrain.zones[0].name, "ice");
  EXPECT_EQ(w.terrain.zones[0].friction, 0.1);
  EXPECT_EQ(w.terrain.zones[1].name, "puddle");
  EXPECT_EQ(w.terrain.zones[1].friction, 0.3);
  EXPECT_TRUE(PolygonContains(w.terrain.zones[1].polygon, {11, 1}));
  EXPECT_FALSE(PolygonContains(w.terrain.zones[1].polygon, {13, 1}));

  const std::string zone = "terrain:\n  plane: {}\n  zones:\n    - ";
  const std::string square = "polygon: [[0, 0], [1, 0], [1, 1]]";
  std::string e = Load(zone + "{material: mudd, " + square + "}\n");
  EXPECT_NE(e.find("terrain.zones[0].material = 'mudd': unknown material; did you mean 'mud'?"),
            std::string::npos)
      << e;
  e = Load(zone + "{material: mud, friction: 0.2, " + square + "}\n");
  EXPECT_NE(e.find("exactly one of material"), std::string::npos) << e;
  e = Load(zone + "{friction: -1, " + square + "}\n");
  EXPECT_NE(e.find("terrain.zones[0].friction"), std::string::npos) << e;
  e = Load(zone + "{friction: 0.5, polygon: [[0, 0], [1, 0]]}\n");
  EXPECT_NE(e.find("terrain.zones[0].polygon: must be a list of at least 3"), std::string::npos)
      << e;
  e = Load(zone + "{friction: 0.5, polygon: [[0, 0], [1, .nan], [1, 1]]}\n");
  EXPECT_NE(e.find("corners must be finite"), std::string::npos) << e;
}

TEST(WorldSpec, PathsThroughASymlinkedFolderStillNameTheirFiles) {
  // A worlds folder reached through a symbolic link: "LINK/../robots" is the link target's
  // sibling, not the link's; the sensor preset and the robot beside the worlds folder are found.
  test::ScratchDir dir;
  std::filesystem::create_directory_symlink(test::SourcePath("worlds"), dir.Path("link"));
  const WorldSpec spec = LoadWorldSpec(dir.Path("link/valley.yaml"));
  EXPECT_TRUE(std::filesystem::is_regular_file(spec.sensor)) << spec.sensor;
  EXPECT_TRUE(std::filesystem::is_regular_file(spec.robot.urdf)) << spec.robot.urdf;
  EXPECT_TRUE(std::filesystem::is_regular_file(spec.terrain.mesh_path)) << spec.terrain.mesh_path;
  EXPECT_EQ(LoadLidarSpec(spec.sensor).channels.size(), 40u);  // the Pandar40P
}

}  // namespace
}  // namespace autoscan::sim

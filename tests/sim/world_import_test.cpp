#include "autoscan/sim/world_import.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"
#include "raster_files.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

// A Gazebo-style model folder: model.config naming model.sdf.
void WriteModel(const test::ScratchDir& dir, const std::string& name, const std::string& body) {
  dir.Write("models/" + name + "/model.config",
            "<?xml version=\"1.0\"?>\n<model><name>" + name +
                "</name><version>1.0</version><sdf version=\"1.7\">model.sdf</sdf></model>\n");
  dir.Write("models/" + name + "/model.sdf",
            "<?xml version=\"1.0\"?>\n<sdf version=\"1.7\"><model name=\"" + name + "\">" + body +
                "</model></sdf>\n");
}

// A trunk-like box mesh 0.4 x 0.4 x 3 m with its base at the origin.
constexpr const char* kTrunkObj = R"(v -0.2 -0.2 0
v 0.2 -0.2 0
v 0.2 0.2 0
v -0.2 0.2 0
v -0.2 -0.2 3
v 0.2 -0.2 3
v 0.2 0.2 3
v -0.2 0.2 3
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
)";

constexpr const char* kWorld = R"(<?xml version="1.0"?>
<sdf version="1.7">
  <world name="orchard">
    <light type="directional" name="sun"><direction>0 0 -1</direction></light>
    <plugin name="physics" filename="libgazebo_ros_state.so"/>
    <include><uri>model://hill</uri></include>
    <model name="ground_plane"><static>true</static>
      <link name="link"><collision name="collision"><geometry>
        <plane><normal>0 0 1</normal><size>100 100</size></plane></geometry></collision></link>
    </model>
    <include><uri>model://pine_tree</uri><name>pine_1</name><pose>5 2 0 0 0 0.5</pose></include>
    <include><uri>model://pine_tree</uri><name>pine_2</name><pose>-6 3 0 0 0 0</pose></include>
    <include><uri>model://hut</uri><pose>2 -5 0 0 0 1.5707963267948966</pose></include>
    <model name="marker"><static>true</static><pose>-3 -4 0 0 0 0</pose>
      <link name="post"><pose>0 0 1 0 0 0</pose>
        <collision name="c"><geometry><cylinder><radius>0.1</radius><length>2</length></cylinder></geometry></collision>
      </link>
      <model name="stone_ball"><pose>1 0 0.3 0 0 0</pose>
        <link name="link"><collision name="c"><geometry><sphere><radius>0.3</radius></sphere></geometry></collision></link>
      </model>
    </model>
    <model name="cart"><pose>0 8 0.5 0 0 0</pose>
      <link name="link"><collision name="c"><geometry><box><size>1 1 1</size></box></geometry></collision></link>
    </model>
  </world>
</sdf>
)";

class WorldImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.Write("models/pine_tree/meshes/trunk.obj", kTrunkObj);
    WriteModel(dir_, "pine_tree", R"(<static>true</static><link name="link">
      <collision name="collision"><geometry><mesh><uri>model://pine_tree/meshes/trunk.obj</uri>
        <scale>2 2 1</scale></mesh></geometry></collision>
      <visual name="visual"><geometry><mesh><uri>model://pine_tree/meshes/trunk.obj</uri></mesh></geometry></visual>
    </link>)");
    WriteModel(dir_, "hut", R"(<static>true</static>
      <link name="walls"><pose>0 0 1.5 0 0 0</pose>
        <collision name="c"><geometry><box><size>4 3 3</size></box></geometry></collision></link>
      <link name="flag"><visual name="v"><geometry><box><size>1 1 1</size></box></geometry></visual></link>)");
    WriteModel(dir_, "hill", R"(<static>true</static><link name="link">
      <collision name="collision"><geometry><heightmap>
        <uri>model://hill/materials/hill.png</uri><size>40 30 4</size><pos>0 0 -1</pos>
      </heightmap></geometry></collision></link>)");
    test::RasterOptions png;
    png.georeferenced = false;
    std::vector<double> grey(5 * 5, 0.0);
    grey[12] = 255.0;  // the centre pixel is white: 4 m above black
    dir_.Write("models/hill/materials/.keep", "");
    test::WriteRaster(dir_.Path("models/hill/materials/hill.png"), "PNG", 5, 5, grey, png);
    dir_.Write("site/orchard.world", kWorld);
    options_.model_path = {dir_.Path("models")};
    options_.classes = LoadClassRules(test::SourcePath("worlds/import_classes.yaml"));
    options_.out = dir_.Path("out/orchard.yaml");
  }

  // Imports and writes the world file, then loads it as any world is loaded.
  WorldSpec ImportAndLoad(const std::string& sdf, WorldImport& report) {
    report = ImportSdfWorld(sdf, options_);
    std::filesystem::create_directories(dir_.Path("out"));
    core::WriteFileAtomically(options_.out, report.yaml);
    return LoadWorldSpec(options_.out);
  }

  const ObjectSpec& Named(const WorldSpec& w, const std::string& name) {
    for (const ObjectSpec& o : w.objects) {
      if (o.name == name) return o;
    }
    throw std::runtime_error("no object " + name);
  }

  test::ScratchDir dir_;
  WorldImportOptions options_;
};

TEST_F(WorldImportTest, BodiesLandAtTheSdfPosesWithTheirShapesAndClasses) {
  WorldImport report;
  const WorldSpec w = ImportAndLoad(dir_.Path("site/orchard.world"), report);
  ASSERT_EQ(w.objects.size(), 5u) << report.yaml;

  const ObjectSpec& pine = Named(w, "pine_1");
  EXPECT_EQ(pine.type, ObjectSpec::Type::kMesh);
  EXPECT_EQ(pine.semantic, SemanticClass::kVegetation);
  EXPECT_EQ(pine.mesh_import.scale, Eigen::Vector3d(2, 2, 1));
  EXPECT_TRUE(pine.position.isApprox(Eigen::Vector3d(5, 2, 0)));
  EXPECT_NEAR(pine.rpy.z(), 0.5, 1e-9);

  // The hut's walls: a 4 x 3 x 3 box centred 1.5 m up, the model turned by 90 degrees.
  const ObjectSpec& hut = Named(w, "hut/walls/c");
  EXPECT_EQ(hut.type, ObjectSpec::Type::kBox);
  EXPECT_EQ(hut.semantic, SemanticClass::kBuilding);
  EXPECT_TRUE(hut.size.isApprox(Eigen::Vector3d(4, 3, 3)));
  EXPECT_NEAR((hut.position - Eigen::Vector3d(2, -5, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(hut.rpy.z(), M_PI / 2, 1e-9);
  EXPECT_TRUE(hut.absolute_z);

  // Nested poses: the post 1 m up its link, the ball 1 m along and 0.3 m up from the marker.
  const ObjectSpec& post = Named(w, "marker");
  EXPECT_EQ(post.type, ObjectSpec::Type::kCylinder);
  EXPECT_NEAR((post.position - Eigen::Vector3d(-3, -4, 0)).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(post.height, 2.0);
  const ObjectSpec& ball = Named(w, "marker/stone_ball");
  EXPECT_EQ(ball.type, ObjectSpec::Type::kSphere);
  EXPECT_EQ(ball.semantic, SemanticClass::kRock);
  EXPECT_NEAR((ball.position - Eigen::Vector3d(-2, -4, 0)).norm(), 0.0, 1e-9);

  // The heightmap is the terrain; the ground plane and the moving cart are left out.
  ASSERT_EQ(w.terrain.kind, TerrainSpec::Kind::kHeightmap);
  EXPECT_EQ(report.skipped.at("planes after the terrain's"), 1);
  EXPECT_EQ(report.skipped.at("non-static models (the world holds static bodies only)"), 1);
  EXPECT_EQ(report.skipped.at("links with visuals but no collision"), 1);
  EXPECT_EQ(report.skipped.at("lights"), 1);
  EXPECT_EQ(report.skipped.at("plugins"), 1);
  EXPECT_EQ(report.imported.at("mesh"), 2);
  EXPECT_NE(report.yaml.find("model://pine_tree/meshes/trunk.obj"), std::string::npos);
}

TEST_F(WorldImportTest, TheImportedWorldBuildsWithTheSameGeometry) {
  WorldImport report;
  const World w(ImportAndLoad(dir_.Path("site/orchard.world"), report));
  // Heightmap: 40 x 30 m, black at -1 m, the white centre 4 m above.
  EXPECT_NEAR(*w.TerrainHeight(0.0, 0.0), 3.0, 1e-4);
  EXPECT_NEAR(*w.TerrainHeight(-15.0, 10.0), -1.0, 1e-4);
  for (const WorldBody& b : w.bodies()) {
    const Bounds3 box = ComputeBounds(b.mesh_W);
    if (b.name == "pine_2") {  // the trunk doubled across: 0.8 x 0.8 x 3 m at (-6, 3)
      EXPECT_NEAR(box.min.x(), -6.4, 1e-6);
      EXPECT_NEAR(box.max.y(), 3.4, 1e-6);
      EXPECT_NEAR(box.max.z(), 3.0, 1e-6);
    }
    if (b.name == "hut/walls/c") {  // turned by 90 degrees: 3 m along x, 4 m along y
      EXPECT_NEAR(box.Size().x(), 3.0, 1e-6);
      EXPECT_NEAR(box.Size().y(), 4.0, 1e-6);
      EXPECT_NEAR(box.min.z(), 0.0, 1e-6);
    }
    if (b.name == "marker/stone_ball") {
      EXPECT_NEAR(box.max.z(), 0.6, 1e-3);
      EXPECT_NEAR(0.5 * (box.min.x() + box.max.x()), -2.0, 1e-6);
    }
  }
}

TEST_F(WorldImportTest, TheStateBlockGivesTheSavedPoses) {
  std::string saved = kWorld;
  saved.replace(saved.find("  </world>"), 0, R"(    <state world_name="orchard">
      <model name="pine_2"><pose>10 -10 0 0 0 1</pose></model>
    </state>
)");
  dir_.Write("site/saved.world", saved);
  WorldImport report;
  const WorldSpec w = ImportAndLoad(dir_.Path("site/saved.world"), report);
  EXPECT_TRUE(Named(w, "pine_2").position.isApprox(Eigen::Vector3d(10, -10, 0)));
  EXPECT_NEAR(Named(w, "pine_2").rpy.z(), 1.0, 1e-9);
  EXPECT_TRUE(Named(w, "pine_1").position.isApprox(Eigen::Vector3d(5, 2, 0)));
}

TEST_F(WorldImportTest, MissingModelsAndBrokenFilesAreNamed) {
  options_.model_path.clear();
  const std::string missing =
      test::ErrorOf<InputError>([&] { ImportSdfWorld(dir_.Path("site/orchard.world"), options_); });
  // Without the model folder the includes are not found; the inline bodies still import, and
  // the one mesh-less world still names what is missing only as skipped includes.
  EXPECT_TRUE(missing.empty()) << missing;
  const WorldImport r = ImportSdfWorld(dir_.Path("site/orchard.world"), options_);
  EXPECT_EQ(r.skipped.at("includes not found (give their folder with --model-path)"), 4);
  EXPECT_EQ(r.imported.at("cylinder"), 1);

  dir_.Write("site/bad.world",
             "<sdf version=\"1.7\"><world name=\"w\"><model name=\"m\">"
             "<link name=\"l\"><pose>1 2</pose></link></model></world></sdf>");
  const std::string bad =
      test::ErrorOf<InputError>([&] { ImportSdfWorld(dir_.Path("site/bad.world"), options_); });
  EXPECT_NE(bad.find("bad.world"), std::string::npos) << bad;
  EXPECT_NE(bad.find("(libsdformat)"), std::string::npos) << bad;
}

TEST_F(WorldImportTest, WorldFilesThatAreSdfPointToTheImport) {
  const std::string e =
      test::ErrorOf<InputError>([&] { LoadWorldSpec(dir_.Path("site/orchard.world")); });
  EXPECT_NE(e.find("autoscan world import"), std::string::npos) << e;
}

TEST(ImportClasses, FirstMatchingPatternWinsOverEveryEnclosingName) {
  const std::vector<ClassRule> rules = {{"*tree*", "vegetation"}, {"house_?", "building"}};
  EXPECT_EQ(ClassifyModel(rules, {"Pine_TREE_3"}), "vegetation");
  EXPECT_EQ(ClassifyModel(rules, {"walls", "house_1"}), "building");
  EXPECT_EQ(ClassifyModel(rules, {"house_12"}), "other");
}

}  // namespace
}  // namespace autoscan::sim

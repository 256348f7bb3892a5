#include "autoscan/sim/robot_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

using test::ErrorOf;

/// Masses and lengths in URDF files are given to 3-4 decimals.
constexpr double kMassTol = 1e-9;    // [kg], sums of the file's values
constexpr double kLengthTol = 1e-9;  // [m]

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char kPublishedImuRpy[] = "rpy=\"$(optenv HUSKY_IMU_RPY 0 -1.5708 3.1416)\"";
const char kPublishedImuXyz[] = "xyz=\"$(optenv HUSKY_IMU_XYZ 0.19 0 0.149)\"";

TEST(OwnHusky, HasClearpathsFigures) {
  const RobotModel m = LoadUrdf(test::SourcePath("robots/husky/husky.urdf"));
  EXPECT_TRUE(m.warnings.empty());
  const auto wheels = m.WheelJoints();
  ASSERT_EQ(wheels.size(), 4u);
  EXPECT_NEAR(m.TotalMass(), 46.034, kMassTol);  // Clearpath's total
  const Joint& fl = *m.FindJoint("front_left_wheel");
  const Joint& rr = *m.FindJoint("rear_right_wheel");
  EXPECT_NEAR(fl.X_PJ.translation().x() - rr.X_PJ.translation().x(), 0.512,
              kLengthTol);  // wheelbase
  EXPECT_NEAR(fl.X_PJ.translation().y() - rr.X_PJ.translation().y(), 0.5708, kLengthTol);  // track
  const Link& wheel = *m.FindLink("front_left_wheel_link");
  EXPECT_NEAR(wheel.collisions.at(0).geometry.radius, 0.1651, kLengthTol);
  EXPECT_NEAR(wheel.collisions.at(0).geometry.length, 0.1143, kLengthTol);
  EXPECT_NEAR(wheel.inertial->mass, 2.637, kMassTol);
  const Link& base = *m.FindLink("base_link");
  EXPECT_EQ(base.collisions.at(0).geometry.size, Eigen::Vector3d(0.9874, 0.5709, 0.2475));
  ASSERT_NE(m.FindLink("lidar_link"), nullptr);
  EXPECT_GT(m.LinkPoseInRoot("lidar_link").translation().z(), 0.5);  // on the mast
  ASSERT_TRUE(base.visuals.at(0).geometry.mesh.has_value());         // own mesh loaded
  EXPECT_EQ(base.visuals.at(0).material, "husky_yellow");
  // The robot's <material>; urdfdom keeps colours as float.
  EXPECT_TRUE(base.visuals.at(0).rgba.isApprox(Eigen::Vector4d(0.95, 0.76, 0.05, 1.0), 1e-6));
}

// A robot written the way xacro-made descriptions leave it when nobody expanded them: an
// `$(optenv ...)` and a `${...}` left in attributes, on known lines.
constexpr char kUnexpandedXacroUrdf[] = R"xml(<?xml version="1.0"?>
<robot name="rover" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base_link">
    <collision><geometry><box size="0.8 0.5 0.2"/></geometry></collision>
    <inertial><mass value="30"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="imu_link"/>
    <origin xyz="${imu_offset} 0 0.149" rpy="$(optenv ROVER_IMU_RPY 0 -1.5708 3.1416)"/>
  </joint>
</robot>
)xml";
constexpr int kUnexpandedXacroLine = 11;  // the <origin> line above

TEST(UrdfLoader, UnexpandedXacroTextNamesTheLineTheJointAndTheFix) {
  test::ScratchDir dir;
  const std::string file = dir.Write("rover.urdf", kUnexpandedXacroUrdf);
  const std::string e = ErrorOf<InputError>([&] { LoadUrdf(file); });
  EXPECT_NE(e.find("rover.urdf:" + std::to_string(kUnexpandedXacroLine) + ": joint 'imu_joint'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("${imu_offset}"), std::string::npos) << e;  // the first leftover attribute
  EXPECT_NE(e.find("expand the xacro"), std::string::npos) << e;
}

// Found by fuzzing (fuzz/corpus/urdf/finding-utf8-lead-byte-at-the-end.urdf): TinyXML takes a
// UTF-8 lead byte's word for its character's length, and one at the file's end made it read
// past its buffer (AddressSanitizer). Text that is not UTF-8 is refused before TinyXML sees it.
TEST(UrdfLoader, TextThatIsNotUtf8IsRefusedWithItsByte) {
  test::ScratchDir dir;
  const std::string head = "<robot name=\"r\"><link name=\"base\"/>";
  for (const std::string& tail : {std::string("\xdf"), std::string("\xc9x</robot>"),
                                 std::string("\xff</robot>"), std::string("\0</robot>", 10)}) {
    const std::string file = dir.Write("bad.urdf", head + tail);
    const std::string e = ErrorOf<InputError>([&] { LoadUrdf(file); });
    EXPECT_NE(e.find("bad.urdf: byte " + std::to_string(head.size()) + " is not UTF-8 text"),
              std::string::npos)
        << e;
  }
  // Multi-byte characters are text like any other.
  const std::string ok =
      dir.Write("ok.urdf", "<robot name=\"r\xc3\xa9\"><link name=\"b\"/></robot>");
  EXPECT_EQ(ErrorOf<InputError>([&] { LoadUrdf(ok); }).find("UTF-8"), std::string::npos);
}

TEST(UrdfLoader, AMissingVisualMeshIsAWarningNamingTheLinkAndTheFile) {
  // The robot still loads (visuals are for drawing only): masses and joints as written.
  test::ScratchDir dir;
  dir.Write("meshes/body.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string file = dir.Write("rover.urdf", R"(<robot name="rover">
  <link name="base_link">
    <visual><geometry><mesh filename="meshes/body.obj"/></geometry></visual>
    <collision><geometry><box size="0.8 0.5 0.2"/></geometry></collision>
    <inertial><mass value="30"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <link name="front_bumper_link">
    <visual><geometry><mesh filename="meshes/bumper.stl"/></geometry></visual>
    <inertial><mass value="1.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="bumper_joint" type="fixed">
    <parent link="base_link"/><child link="front_bumper_link"/><origin xyz="0.5 0 0.1"/>
  </joint>
</robot>
)");
  const RobotModel m = LoadUrdf(file);
  EXPECT_NEAR(m.TotalMass(), 31.5, kMassTol);  // 30 + 1.5 as written
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("link 'front_bumper_link'"), std::string::npos) << m.warnings[0];
  EXPECT_NE(m.warnings[0].find("meshes/bumper.stl"), std::string::npos) << m.warnings[0];
}

TEST(ReferenceHusky, AsPublishedFailsOnTheUnexpandedXacro) {
  AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES();
  const std::string e =
      ErrorOf<InputError>([] { LoadUrdf(test::ReferencePath("husky/husky.urdf")); });
  EXPECT_NE(e.find("husky.urdf:97: joint 'imu_joint'"), std::string::npos) << e;
  EXPECT_NE(e.find(kPublishedImuRpy), std::string::npos) << e;
  EXPECT_NE(e.find("expand the xacro"), std::string::npos) << e;
}

TEST(ReferenceHusky, PatchedCopyLoadsWithABumperWarning) {
  AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES();
  std::string xml = ReadFile(test::ReferencePath("husky/husky.urdf"));
  // Patch the imu origin with the default values the xacro text carries.
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{kPublishedImuRpy, "rpy=\"0 -1.5708 3.1416\""},
        {kPublishedImuXyz, "xyz=\"0.19 0 0.149\""}}) {
    const std::size_t at = xml.find(from);
    ASSERT_NE(at, std::string::npos);
    xml.replace(at, from.size(), to);
  }
  test::ScratchDir dir;
  const std::string copy = dir.Write("husky.urdf", xml);
  std::filesystem::create_directory_symlink(test::ReferencePath("husky/meshes"),
                                            dir.Path("meshes"));
  const RobotModel m = LoadUrdf(copy);
  EXPECT_EQ(m.WheelJoints().size(), 4u);
  EXPECT_NEAR(m.TotalMass(), 33.455 + 4 * 2.637, kMassTol);
  ASSERT_FALSE(m.warnings.empty());
  bool bumper_warned = false;
  for (const std::string& w : m.warnings) {
    if (w.find("link 'front_bumper_link'") != std::string::npos &&
        w.find("meshes/bumper.stl") != std::string::npos) {
      bumper_warned = true;
    }
    EXPECT_NE(w.find("bumper"), std::string::npos) << "only the bumper mesh is missing: " << w;
  }
  EXPECT_TRUE(bumper_warned);
  // Its wheel radius differs from Clearpath's own description (0.1651 m).
  EXPECT_NEAR(m.FindLink("front_left_wheel_link")->collisions.at(0).geometry.radius, 0.17775,
              kLengthTol);
}

TEST(UrdfLoader, PackageUrisResolveThroughTheSearchPath) {
  test::ScratchDir dir;
  dir.Write("pkgs/my_robot/meshes/part.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string urdf = dir.Write("elsewhere/robot.urdf", R"(<robot name="r">
  <link name="base"><collision><geometry><mesh filename="package://my_robot/meshes/part.obj"/></geometry></collision></link>
</robot>)");
  const std::string missing = ErrorOf<InputError>([&] { LoadUrdf(urdf); });
  EXPECT_NE(
      missing.find("link 'base': collision mesh 'package://my_robot/meshes/part.obj' not found"),
      std::string::npos)
      << missing;
  UrdfOptions options;
  options.package_path = {dir.Path("pkgs")};
  const RobotModel m = LoadUrdf(urdf, options);
  const Geometry& g = m.FindLink("base")->collisions.at(0).geometry;
  EXPECT_EQ(g.mesh_path, dir.Path("pkgs/my_robot/meshes/part.obj"));
  ASSERT_TRUE(g.mesh.has_value());
  EXPECT_EQ(g.mesh->triangles.size(), 1u);
}

TEST(UrdfLoader, MalformedXmlGivesTheLine) {
  test::ScratchDir dir;
  const std::string urdf =
      dir.Write("bad.urdf", "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  const std::string e = ErrorOf<InputError>([&] { LoadUrdf(urdf); });
  EXPECT_NE(e.find("bad.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(UrdfLoader, UrdfdomRejectionIsOneClearError) {
  test::ScratchDir dir;
  // A joint naming a link that does not exist.
  const std::string urdf = dir.Write("r.urdf", R"(<robot name="r"><link name="a"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint></robot>)");
  const std::string e = ErrorOf<InputError>([&] { LoadUrdf(urdf); });
  EXPECT_NE(e.find("r.urdf: urdfdom rejected the URDF"), std::string::npos) << e;
}

TEST(UrdfLoader, MissingFileNamesIt) {
  const std::string e = ErrorOf<InputError>([] { LoadUrdf("/nonexistent/robot.urdf"); });
  EXPECT_NE(e.find("/nonexistent/robot.urdf: URDF file not found"), std::string::npos) << e;
}

}  // namespace
}  // namespace autoscan::sim

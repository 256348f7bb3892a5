#include "autoscan/sim/mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"
#include "test_support.h"
#include "third_party_files.h"

namespace autoscan::sim {
namespace {

/// Round-off of a few float operations on metre-sized values [m].
constexpr double kGeomTol = 1e-9;
/// assimp keeps vertices as float: metre-sized values round at about 1e-7 m.
constexpr double kFloatTol = 1e-6;
/// Published dimensions are given to 0.1 mm; mesh files carry a little more slack [m].
constexpr double kMeshTol = 2e-3;

// Signed volume by the divergence theorem: positive when every face winds counter-clockwise
// seen from outside, so it checks both the size and the winding of a closed mesh.
double SignedVolume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  }
  return v;
}

TEST(MeshPrimitives, BoxHasItsVolumeAndOutwardFaces) {
  EXPECT_NEAR(SignedVolume(MakeBox({2.0, 3.0, 4.0})), 24.0, kGeomTol);  // 2 x 3 x 4
}

TEST(MeshPrimitives, CylinderVolumeApproachesPiR2H) {
  const double r = 0.5, h = 2.0;
  const int n = 64;
  // An inscribed n-gon prism: (n/2) r^2 sin(2 pi / n) h.
  const double expected = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n) * h;
  EXPECT_NEAR(SignedVolume(MakeCylinder(r, h, n)), expected, kGeomTol);
}

TEST(MeshPrimitives, SphereIsClosedOutwardAndApproachesItsVolume) {
  const TriangleMesh s = MakeSphere(2.0, 96);
  const double v = SignedVolume(s);
  EXPECT_GT(v, 0.0);  // outward faces
  EXPECT_NEAR(v, 4.0 / 3.0 * std::numbers::pi * 8.0, 0.01 * v);
  const Bounds3 b = ComputeBounds(s);
  EXPECT_NEAR(b.min.z(), -2.0, kGeomTol);
  EXPECT_NEAR(b.max.z(), 2.0, kGeomTol);
  // Every edge is shared by exactly two triangles: closed.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : s.triangles) {
    for (int k = 0; k < 3; ++k) edges[std::minmax(t[k], t[(k + 1) % 3])]++;
  }
  for (const auto& [edge, n] : edges) EXPECT_EQ(n, 2);
}

TEST(MeshPrimitives, ConeAndRampAreClosedAndOutward) {
  const int n = 64;
  const double cone = 0.5 * n * std::sin(2 * std::numbers::pi / n) * 3.0 / 3.0;  // r = 1, h = 3
  EXPECT_NEAR(SignedVolume(MakeCone(1.0, 3.0, n)), cone, kGeomTol);
  const double slope = 20.0 * std::numbers::pi / 180.0;
  const double height = 4.0 * std::tan(slope);
  // Prism of the profile: triangle under the slope plus the rectangle under the top.
  const double ramp = (0.5 * 4.0 * height + 2.0 * height) * 3.0;
  EXPECT_NEAR(SignedVolume(MakeRamp(4.0, 3.0, slope, 2.0)), ramp, kGeomTol);
}

TEST(MeshIo, ObjRoundTripKeepsGeometry) {
  test::ScratchDir dir;
  const TriangleMesh box = MakeBox({1.0, 2.0, 0.5});
  WriteObj(box, dir.Path("box.obj"), "test");
  const TriangleMesh loaded = LoadMesh(dir.Path("box.obj"));
  EXPECT_EQ(loaded.triangles.size(), box.triangles.size());
  EXPECT_NEAR(SignedVolume(loaded), 1.0, kGeomTol);
}

TEST(MeshIo, ScaleAndUpAxisApply) {
  test::ScratchDir dir;
  // A box 1 x 2 x 3 in "centimetres", Y up: in metres, Z up it is 0.01 x 0.03 x 0.02.
  WriteObj(MakeBox({1.0, 2.0, 3.0}), dir.Path("box.obj"));
  const Bounds3 b = ComputeBounds(
      LoadMesh(dir.Path("box.obj"), {Eigen::Vector3d::Constant(0.01), UpAxis::kY, {}}));
  EXPECT_NEAR(b.Size().x(), 0.01, kGeomTol);
  EXPECT_NEAR(b.Size().y(), 0.03, kGeomTol);
  EXPECT_NEAR(b.Size().z(), 0.02, kGeomTol);
  // Per axis, after the up axis: Gazebo's <scale>2 2 1</scale> on a Z-up box.
  const Bounds3 s = ComputeBounds(LoadMesh(dir.Path("box.obj"), {{2.0, 2.0, 1.0}, UpAxis::kZ, {}}));
  EXPECT_NEAR(s.Size().x(), 2.0, kGeomTol);
  EXPECT_NEAR(s.Size().y(), 4.0, kGeomTol);
  EXPECT_NEAR(s.Size().z(), 3.0, kGeomTol);
  const std::string bad = test::ErrorOf<InputError>([&] {
    LoadMesh(dir.Path("box.obj"), {{1.0, 0.0, 1.0}, UpAxis::kZ, {}});
  });
  EXPECT_NE(bad.find("mesh scale must be finite and > 0 on every axis"), std::string::npos) << bad;
}

TEST(MeshIo, ColladaInCentimetresStaysZUpWithItsNodeTransform) {
  // As Gazebo-style model libraries write them: a Z-up document in centimetres whose node scales
  // the part 2x along x, turns it 90 degrees about z and lifts it. A 10 x 40 x 30 cm box becomes
  // 0.4 x 0.2 x 0.3 m centred on (1, 0, 0.5) m. Had the up axis been applied, the 0.2 m would
  // show along z; without the unit, every figure 100 times larger; without the node, the box
  // would keep its own size at the origin.
  test::ScratchDir dir;
  const std::string file = dir.Write(
      "part.dae", test::ColladaDocument(MakeBox({10.0, 40.0, 30.0}), 0.01,
                                        "<translate>100 0 50</translate><rotate>0 0 1 90</rotate>"
                                        "<scale>2 1 1</scale>"));
  const Bounds3 b = ComputeBounds(LoadMesh(file));
  EXPECT_NEAR(b.Size().x(), 0.4, kFloatTol);
  EXPECT_NEAR(b.Size().y(), 0.2, kFloatTol);
  EXPECT_NEAR(b.Size().z(), 0.3, kFloatTol);
  const Eigen::Vector3d centre = 0.5 * (b.min + b.max);
  EXPECT_NEAR(centre.x(), 1.0, kFloatTol);
  EXPECT_NEAR(centre.y(), 0.0, kFloatTol);
  EXPECT_NEAR(centre.z(), 0.5, kFloatTol);
}

TEST(MeshIo, ReferenceColladaStaysZUpInMetres) {
  AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES();
  // Clearpath's wheel: radius 0.17775 m, width 0.1143 m, spinning about y. Had assimp
  // rotated the Z-up file to Y-up, the wheel's width would show along z.
  const Bounds3 b = ComputeBounds(LoadMesh(test::ReferencePath("husky/meshes/wheel.dae")));
  EXPECT_NEAR(b.Size().x(), 2 * 0.17775, kMeshTol);
  EXPECT_NEAR(b.Size().z(), 2 * 0.17775, kMeshTol);
  EXPECT_NEAR(b.Size().y(), 0.1143, 0.01);  // tread bulges past the nominal width
}

TEST(MeshIo, ReferenceAgricultureWorldLoadsAtItsPublishedSize) {
  AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES();
  // Published: about 120 x 160 m with 18 m of relief.
  const Bounds3 b =
      ComputeBounds(LoadMesh(test::ReferencePath("worlds/agriculture/agriculture_world.dae")));
  EXPECT_NEAR(b.Size().x(), 120.0, 1.0);
  EXPECT_NEAR(b.Size().y(), 160.0, 1.0);
  EXPECT_NEAR(b.Size().z(), 18.0, 0.5);
}

TEST(MeshIo, MissingOrBrokenFilesAreInputErrors) {
  test::ScratchDir dir;
  EXPECT_NE(test::ErrorOf<InputError>([&] { LoadMesh(dir.Path("nope.stl")); }).find("not found"),
            std::string::npos);
  const std::string broken = dir.Write("broken.obj", "this is not a mesh\n");
  EXPECT_NE(test::ErrorOf<InputError>([&] { LoadMesh(broken); }).find("broken.obj"),
            std::string::npos);
}

TEST(MeshStats, SlopeOfATiltedPlane) {
  TriangleMesh m;
  const double slope = 0.3;  // [rad]
  m.vertices = {{0, 0, 0}, {1, 0, std::tan(slope)}, {1, 1, std::tan(slope)}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const SlopeStats s = ComputeSlopeStats(m);
  EXPECT_NEAR(s.mean, slope, kGeomTol);
  EXPECT_NEAR(s.max, slope, kGeomTol);
}

}  // namespace
}  // namespace autoscan::sim

namespace autoscan::sim {
namespace {

// One OBJ file of two objects: a 4 x 4 m ground square at z = 0 and a 1 m tetrahedron above it.
constexpr const char* kTwoObjects = R"(o ground
v -2 -2 0
v 2 -2 0
v 2 2 0
v -2 2 0
f 1 2 3
f 1 3 4
o rock
v 0 0 1
v 1 0 1
v 0 1 1
v 0 0 2
f 5 6 7
f 5 6 8
f 6 7 8
f 7 5 8
)";

TEST(MeshNodes, ChosenNodesAloneAreTaken) {
  test::ScratchDir dir;
  const std::string path = dir.Write("site.obj", kTwoObjects);
  EXPECT_EQ(LoadMesh(path).triangles.size(), 6u);
  MeshImportOptions rock;
  rock.nodes = {"rock"};
  const TriangleMesh r = LoadMesh(path, rock);
  EXPECT_EQ(r.triangles.size(), 4u);
  EXPECT_DOUBLE_EQ(ComputeBounds(r).min.z(), 1.0);
  MeshImportOptions both;
  both.nodes = {"ground", "rock"};
  EXPECT_EQ(LoadMesh(path, both).triangles.size(), 6u);
}

TEST(MeshNodes, AMissingNodeIsNamedWithTheFileAndItsNodes) {
  test::ScratchDir dir;
  const std::string path = dir.Write("site.obj", kTwoObjects);
  MeshImportOptions typo;
  typo.nodes = {"rok"};
  const std::string e = test::ErrorOf<InputError>([&] { LoadMesh(path, typo); });
  EXPECT_NE(e.find("site.obj: node 'rok' is not in the file; did you mean 'rock'?"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("ground"), std::string::npos) << e;
}

TEST(MeshNodes, AWorldTakesOneNodeAsTerrainAndAnotherAsAnObject) {
  test::ScratchDir dir;
  dir.Write("site.obj", kTwoObjects);
  const std::string world = dir.Write("w.yaml", R"(terrain:
  mesh: {file: site.obj, node: ground}
objects:
  - {type: mesh, name: rock, class: rock, file: site.obj, node: [rock], absolute: true}
region: {disc: {center: [0, 0], radius: 1}}
)");
  const World w(LoadWorldSpec(world));
  ASSERT_EQ(w.bodies().size(), 2u);
  EXPECT_EQ(w.bodies()[0].mesh_W.triangles.size(), 2u);
  EXPECT_EQ(w.bodies()[1].mesh_W.triangles.size(), 4u);
  EXPECT_NEAR(*w.TerrainHeight(0.5, 0.5), 0.0, 1e-6);  // the rock is not terrain
}

}  // namespace
}  // namespace autoscan::sim

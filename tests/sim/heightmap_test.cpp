#include "autoscan/sim/heightmap.h"

#include <gtest/gtest.h>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"
#include "raster_files.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

using test::ErrorOf;

// 5 x 4 cells, row 0 on top (north), heights 100 + 3 col + 7 row [m].
std::vector<double> DemValues() {
  std::vector<double> v;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 5; ++c) v.push_back(100.0 + 3.0 * c + 7.0 * r);
  }
  return v;
}

class HeightmapTest : public ::testing::Test {
 protected:
  test::ScratchDir dir_;
};

TEST_F(HeightmapTest, GeoTiffGivesCellSizeFromItsGeoreferencingAndHeightsInMetres) {
  const std::string tif = dir_.Path("dem.tif");
  test::WriteRaster(tif, "GTiff", 5, 4, DemValues());
  HeightmapSpec spec;
  spec.file = tif;
  spec.position = {10.0, -4.0, 1.5};
  const HeightGrid g = LoadHeightmap(spec);
  ASSERT_EQ(g.nx, 5);
  ASSERT_EQ(g.ny, 4);
  EXPECT_DOUBLE_EQ(g.dx, 2.0);
  EXPECT_DOUBLE_EQ(g.dy, 2.0);
  // Centred on (10, -4): 8 x 6 m between the outer nodes.
  EXPECT_DOUBLE_EQ(g.x0, 6.0);
  EXPECT_DOUBLE_EQ(g.y0, -7.0);
  // Node (i, j) is image row 3 - j; the lowest cell (row 0, col 0: 100 m) sits at z = 1.5.
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 5; ++i) {
      const double file_height = 100.0 + 3.0 * i + 7.0 * (3 - j);
      EXPECT_DOUBLE_EQ(g.At(i, j), file_height - 100.0 + 1.5) << i << "," << j;
    }
  }
}

TEST_F(HeightmapTest, PngTakesItsStatedSizeAndHeightRange) {
  const std::string png = dir_.Path("h.png");
  test::RasterOptions o;
  o.georeferenced = false;
  test::WriteRaster(png, "PNG", 3, 3, {0, 255, 0, 51, 102, 153, 255, 0, 255}, o);
  HeightmapSpec spec;
  spec.file = png;
  spec.size = Eigen::Vector2d(20.0, 10.0);
  spec.height_range = Eigen::Vector2d(-1.0, 4.0);
  const HeightGrid g = LoadHeightmap(spec);
  EXPECT_DOUBLE_EQ(g.dx, 10.0);
  EXPECT_DOUBLE_EQ(g.dy, 5.0);
  EXPECT_DOUBLE_EQ(g.At(1, 2), 4.0);   // top row, middle: white
  EXPECT_DOUBLE_EQ(g.At(0, 1), 0.0);   // 51 / 255 of 5 m above -1 m
  EXPECT_DOUBLE_EQ(g.At(2, 1), 2.0);   // 153
  EXPECT_DOUBLE_EQ(g.At(1, 0), -1.0);  // bottom row, middle: black
}

TEST_F(HeightmapTest, RefusesWhatItCannotPlaceWithTheFix) {
  HeightmapSpec spec;
  spec.file = dir_.Path("geo.tif");
  test::RasterOptions degrees;
  degrees.epsg = 4326;
  degrees.geotransform = {16.0, 0.0001, 0.0, 48.0, 0.0, -0.0001};
  test::WriteRaster(spec.file, "GTiff", 5, 4, DemValues(), degrees);
  EXPECT_NE(ErrorOf<InputError>([&] { LoadHeightmap(spec); }).find("gdalwarp -t_srs"),
            std::string::npos);

  spec.file = dir_.Path("holes.tif");
  test::RasterOptions holes;
  holes.has_nodata = true;
  std::vector<double> v = DemValues();
  v[7] = v[8] = holes.nodata;
  test::WriteRaster(spec.file, "GTiff", 5, 4, v, holes);
  EXPECT_NE(ErrorOf<InputError>([&] { LoadHeightmap(spec); }).find("2 cells hold no height"),
            std::string::npos);

  spec.file = dir_.Path("plain.png");
  test::RasterOptions plain;
  plain.georeferenced = false;
  test::WriteRaster(spec.file, "PNG", 3, 3, std::vector<double>(9, 7.0), plain);
  EXPECT_NE(ErrorOf<InputError>([&] { LoadHeightmap(spec); }).find("height_range: [low, high]"),
            std::string::npos);

  spec.file = dir_.Write("not_a_raster.tif", "hello");
  EXPECT_NE(ErrorOf<InputError>([&] { LoadHeightmap(spec); }).find("cannot read as a raster"),
            std::string::npos);
}

TEST_F(HeightmapTest, RefiningKeepsTheSurface) {
  HeightGrid g;
  g.nx = 3;
  g.ny = 2;
  g.dx = 2.0;
  g.dy = 1.5;
  g.heights = {0.0, 1.0, 3.0, 2.0, 2.0, 0.5};
  const HeightGrid fine = RefineGrid(g, 0.7);  // k = 3: 0.667 x 0.5 m cells
  ASSERT_EQ(fine.nx, 7);
  ASSERT_EQ(fine.ny, 4);
  EXPECT_NEAR(fine.dx, 2.0 / 3.0, 1e-15);
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(fine.At(3 * i, 3 * j), g.At(i, j));
  }
  // Halfway along the first x edge, a third of the way up: bilinear.
  EXPECT_NEAR(fine.At(1, 1),
              (2.0 / 3 * 0.0 + 1.0 / 3 * 1.0) * 2.0 / 3 + (2.0 / 3 * 2.0 + 1.0 / 3 * 2.0) * 1.0 / 3,
              1e-12);
  EXPECT_EQ(RefineGrid(g, 5.0).nx, 3);
}

TEST_F(HeightmapTest, WorldFileTerrainFollowsTheDem) {
  test::WriteRaster(dir_.Path("dem.tif"), "GTiff", 5, 4, DemValues());
  const std::string world = dir_.Write("w.yaml", R"(terrain:
  heightmap: {file: dem.tif, position: [0, 0, -2]}
region: {disc: {center: [0, 0], radius: 2}}
)");
  const WorldSpec spec = LoadWorldSpec(world);
  ASSERT_EQ(spec.terrain.kind, TerrainSpec::Kind::kHeightmap);
  const World w(spec);
  // 2 m cells split into 3 x 3 (the drivable edge); 12 cells -> 108 fine cells.
  EXPECT_EQ(w.bodies().front().mesh_W.triangles.size(), 2u * 108u);
  // The node at the grid's centre column, row 1 from the top: x = 0, y = 1 m.
  EXPECT_NEAR(*w.TerrainHeight(0.0, 1.0), 3.0 * 2 + 7.0 * 1 - 2.0, 1e-4);
  EXPECT_NEAR(*w.TerrainHeight(-2.0, 1.0), 3.0 * 1 + 7.0 * 1 - 2.0, 1e-4);
  // Near the north-west corner, the lowest node (0 + 1.5 * 0.1 m along x, 0.7 * 0.1 m along y).
  EXPECT_NEAR(*w.TerrainHeight(-3.9, 2.9), -2.0 + 0.15 + 0.35, 1e-4);
  EXPECT_FALSE(w.TerrainHeight(4.5, 0.0).has_value());
}

TEST_F(HeightmapTest, WorldFileRejectsABadHeightRange) {
  const std::string world = dir_.Write("w.yaml", R"(terrain:
  heightmap: {file: w.yaml, height_range: [3, 1]}
)");
  const std::string e = ErrorOf<InputError>([&] { LoadWorldSpec(world); });
  EXPECT_NE(e.find("w.yaml:2: terrain.heightmap.height_range: must be [low, high]"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace autoscan::sim

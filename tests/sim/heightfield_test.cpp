#include "autoscan/sim/heightfield.h"

#include <gtest/gtest.h>

#include <numbers>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_spec.h"
#include "test_support.h"

namespace autoscan::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kHeightTol = 1e-9;  // [m], arithmetic round-off

TEST(Heightfield, SameSeedSameTerrainOtherSeedOther) {
  HeightfieldParams p;
  p.size_x = p.size_y = 20;
  p.resolution = 1;
  const TriangleMesh a = Heightfield(p).ToMesh();
  const TriangleMesh b = Heightfield(p).ToMesh();
  p.seed = 2;
  const TriangleMesh c = Heightfield(p).ToMesh();
  ASSERT_EQ(a.vertices.size(), 21u * 21u);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_NE(a.vertices, c.vertices);
}

TEST(Heightfield, ReliefIsPeakToPeak) {
  HeightfieldParams p;
  p.relief = 3.0;
  const Bounds3 b = ComputeBounds(Heightfield(p).ToMesh());
  EXPECT_NEAR(b.min.z(), 0.0, kHeightTol);
  EXPECT_NEAR(b.max.z(), 3.0, kHeightTol);
}

TEST(Heightfield, TiltRisesAlongX) {
  HeightfieldParams p;
  p.relief = 0.0;
  p.slope_deg = 10.0;
  const Heightfield h(p);
  EXPECT_NEAR(h.HeightAt(10, 0) - h.HeightAt(0, 0), 10 * std::tan(10 / kRadToDeg), kHeightTol);
}

TEST(Heightfield, RejectsBadParameters) {
  HeightfieldParams p;
  p.resolution = -1;
  EXPECT_NE(test::ErrorOf<InputError>([&] { p.Validate(); }).find("heightfield.resolution = -1"),
            std::string::npos);
  p = {};
  p.size_x = std::nan("");
  EXPECT_NE(test::ErrorOf<InputError>([&] { p.Validate(); }).find("size_x"), std::string::npos);
}

TEST(Heightfield, HillsWorldHasTenToFifteenDegreeSlopes) {
  const WorldSpec spec = LoadWorldSpec(test::SourcePath("worlds/hills.yaml"));
  const SlopeStats s = ComputeSlopeStats(Heightfield(spec.terrain.heightfield).ToMesh());
  std::printf("hills slope: mean %.1f p90 %.1f max %.1f deg\n", s.mean * kRadToDeg,
              s.p90 * kRadToDeg, s.max * kRadToDeg);
  EXPECT_GE(s.p90 * kRadToDeg, 10.0);
  EXPECT_LE(s.p90 * kRadToDeg, 15.0);
}

}  // namespace
}  // namespace autoscan::sim

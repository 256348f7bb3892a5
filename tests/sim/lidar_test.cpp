// The LiDAR against analytic scenes, its noise model, motion distortion, labels, determinism.

#include "autoscan/sim/lidar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/sample_meshes.h"
#include "autoscan/sim/simulation.h"
#include "test_support.h"
#include "third_party_files.h"

namespace autoscan::sim {
namespace {

using test::ErrorOf;

constexpr double kDeg = std::numbers::pi / 180.0;
/// Analytic ranges must match within 1 mm (the bound; float casts give ~1e-5 m here).
constexpr double kRangeTol = 1e-3;
/// A ray cast in pieces re-parametrises the hit: float rounding on ranges of tens of metres [m].
constexpr double kPieceRangeTol = 1e-4;

LidarSpec Preset(const std::string& name) {
  return LoadLidarSpec(test::SourcePath("robots/sensors/" + name + ".yaml"));
}

LidarSpec Exact(LidarSpec spec) {
  spec.range_noise = 0.0;
  spec.dropout = spec.dropout_at_max_range = 0.0;
  return spec;
}

WorldSpec FlatWorld(double size = 100.0) {
  WorldSpec w;
  w.file = "test";
  w.terrain.kind = TerrainSpec::Kind::kPlane;
  w.terrain.plane_size = {size, size};
  return w;
}

Eigen::Isometry3d At(double x, double y, double z, double yaw = 0.0) {
  return core::MakePose({x, y, z}, {0.0, 0.0, yaw});
}

// Exit distance from a point inside a convex polyhedron along a unit direction, the polyhedron
// given by outward unit normals n and offsets d (n . x <= d inside).
double ExitDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& u,
                    const std::vector<std::pair<Eigen::Vector3d, double>>& planes) {
  double t = 1e300;
  for (const auto& [n, d] : planes) {
    const double denom = n.dot(u);
    if (denom > 1e-12) t = std::min(t, (d - n.dot(p)) / denom);
  }
  return t;
}

TEST(LidarSpec, PandarPresetHasThePublishedTable) {
  const LidarSpec s = Preset("pandar40p");
  ASSERT_EQ(s.channels.size(), 40u);
  EXPECT_NEAR(s.channels[0].elevation, 15 * kDeg, 1e-12);            // channel 1
  EXPECT_NEAR(s.channels[39].elevation, -25 * kDeg, 1e-12);          // channel 40
  EXPECT_NEAR(s.channels[6].azimuth_offset, 3.125 * kDeg, 1e-12);    // channel 7
  EXPECT_NEAR(s.channels[7].azimuth_offset, -5.208 * kDeg, 1e-12);   // channel 8
  EXPECT_NEAR(s.channels[30].azimuth_offset, -1.042 * kDeg, 1e-12);  // channel 31
  EXPECT_EQ(s.ColumnsPerRevolution(), 1800);                         // 360 / 0.2
  EXPECT_NEAR(s.RaysPerSecond(), 720000.0, 1e-6);                    // Hesai: 720,000 points/s
  EXPECT_EQ(s.mount_link, "lidar_link");
  EXPECT_EQ(Preset("vlp16").channels.size(), 16u);
  EXPECT_NEAR(Preset("paper").channels.back().elevation, 15 * kDeg, 1e-12);
}

TEST(LidarSpec, BadSpecsAreClearErrors) {
  test::ScratchDir dir;
  auto error = [&](const std::string& yaml) {
    const std::string path = dir.Write("s.yaml", yaml);
    return ErrorOf<InputError>([&] { LoadLidarSpec(path); });
  };
  EXPECT_NE(
      error("channels: {elevation_deg: []}\n").find("s.yaml: channels: the sensor has no channels"),
      std::string::npos);
  EXPECT_NE(error("channels: {elevation_deg: [95]}\n")
                .find("channels.elevation_deg[0] = 95: must be in [-90, 90]"),
            std::string::npos);
  EXPECT_NE(error("channels: {elevation_deg: [0]}\nmin_range: 5\nmax_range: 2\n")
                .find("max_range = 2: must be > min_range"),
            std::string::npos);
  EXPECT_NE(error("channels: {elevation_deg: [0]}\nrotation_hz: 0\n")
                .find("rotation_hz = 0: must be > 0"),
            std::string::npos);
  EXPECT_NE(error("channels: {elevation_deg: [0]}\nrotation_hertz: 10\n")
                .find("did you mean 'rotation_hz'?"),
            std::string::npos);
  LidarSpec s = Preset("vlp16");
  s.mount_link = "roof_link";
  const RobotModel husky = LoadUrdf(test::SourcePath("robots/husky/husky.urdf"));
  EXPECT_NE(ErrorOf<InputError>([&] {
              LidarMount(s, husky);
            }).find("mount.link = 'roof_link': the robot"),
            std::string::npos);
}

// Mesh terrains on no exact grid (irregular, third-party, rounded to float: cast through the
// terrain cells), a mesh-file terrain on a height grid and a heightfield one with buildings (both
// cast cell by cell on the grid, the buildings as convex solids), a forest (trunks and crowns cast
// apart, as convex solids) and trees of leaf cards (their trunks as convex solids, the cards
// through a BVH).
class RayCasterOn : public testing::TestWithParam<std::string> {};

WorldSpec WorldFor(const std::string& name, const test::ScratchDir& dir) {
  if (name == "irregular") {
    // A terrain mesh that is no grid (jittered vertices, random diagonals), as surveyed or
    // hand-modelled terrain comes, with a few boxes on it.
    WriteObj(JitteredTerrain(60.0, 48, 6.0, 11), dir.Path("irregular.obj"), "test");
    return LoadWorldSpec(
        dir.Write("irregular.yaml",
                  "terrain:\n  mesh: {file: irregular.obj}\nobjects:\n"
                  "  - {name: shed, type: box, size: [4, 3, 2.5], position: [6, -4, 0]}\n"
                  "  - {name: wall, type: box, size: [0.3, 12, 2], position: [-8, 5, 0], rpy_deg: "
                  "[0, 0, 30]}\n"
                  "robot:\n  urdf: " +
                      test::SourcePath("robots/husky/husky.urdf") + "\n"));
  }
  if (name == "leaf-cards") {
    WriteObj(FloatNoiseGrid(60.0, 80, 4.0), dir.Path("grid.obj"), "test");
    std::string objects;
    for (int k = 0; k < 8; ++k) {
      const std::string file = "tree" + std::to_string(k) + ".obj";
      WriteObj(LeafCardTree(8.0 + k, 2.5, 0.2, 300, static_cast<std::uint64_t>(k)), dir.Path(file),
               "test");
      objects += "  - {name: tree" + std::to_string(k) + ", type: mesh, file: " + file +
                 ", position: [" + std::to_string(-21 + 6 * k) + ", " +
                 std::to_string(k % 2 == 0 ? 4 : -5) + ", 0]}\n";
    }
    return LoadWorldSpec(dir.Write(
        "leaf_cards.yaml", "terrain:\n  mesh: {file: grid.obj}\nobjects:\n" + objects +
                               "robot:\n  urdf: " + test::SourcePath("robots/husky/husky.urdf") +
                               "\n"));
  }
  if (name != "agriculture") return LoadWorldSpec(test::SourcePath(name));
  // Clearpath's agriculture world, placed as its launch files do.
  return LoadWorldSpec(dir.Write(
      "agriculture.yaml", "terrain:\n  mesh: {file: " +
                              test::ReferencePath("worlds/agriculture/agriculture_world.dae") +
                              ", rpy_deg: [0, 0, 180]}\nrobot:\n  urdf: " +
                              test::SourcePath("robots/husky/husky.urdf") + "\n"));
}

// Whether rayTest's answer for the ray changes (another body or another face) when the ray is
// moved by a millimetre along an axis: the ray grazes an edge.
bool GrazesAnEdge(const World& world, const Ray& ray, const RayHit& hit) {
  std::vector<Ray> moved;
  for (int k = 0; k < 3; ++k) {
    for (const float shift : {-1e-3f, 1e-3f}) {
      Ray m = ray;
      m.from[k] += shift;
      m.to[k] += shift;
      moved.push_back(m);
    }
  }
  std::vector<RayHit> hits;
  RayCaster(world, 1).CastWithCollisionWorld(moved, hits);
  return std::any_of(hits.begin(), hits.end(), [&](const RayHit& h) {
    return h.body != hit.body || (h.normal - hit.normal).norm() > 1e-3f;
  });
}

TEST_P(RayCasterOn, MatchesCollisionWorldRayTestForAnyThreadCount) {
  if (GetParam() == "agriculture") AUTOSCAN_SKIP_WITHOUT_REFERENCE_FILES();
  test::ScratchDir dir;
  const World world(WorldFor(GetParam(), dir));
  std::mt19937_64 rng(3);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  std::vector<Ray> rays(20000);
  for (Ray& r : rays) {
    r.from = Eigen::Vector3f(u(-25, 25), u(-25, 25), u(1, 6));
    r.to = r.from + Eigen::Vector3f(u(-40, 40), u(-40, 40), u(-10, 3));
  }
  std::vector<RayHit> reference;
  RayCaster(world, 1).CastWithCollisionWorld(rays, reference);
  int hits = 0;
  for (const RayHit& h : reference) hits += h.body >= 0;
  EXPECT_GT(hits, 5000);  // the scene is really hit
  std::vector<RayHit> tiled_one_thread;
  RayCaster(world, 1).Cast(rays, tiled_one_thread, RayCaster::Mode::kTiled);
  ASSERT_EQ(tiled_one_thread.size(), reference.size());
  // Pieces and solids: the same body, the range within float rounding. Bullet's triangle test
  // takes hits up to a relative 1e-4 outside a triangle's edges (up to a millimetre on a crown's
  // or a wall's large triangles), a convex solid's planes none: only a ray grazing an edge may
  // find another face or pass by.
  int grazing = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit &tiled = tiled_one_thread[i], &whole = reference[i];
    const double length = (rays[i].to - rays[i].from).norm();
    if (tiled.body == whole.body &&
        std::abs(tiled.fraction * length - whole.fraction * length) <= kPieceRangeTol) {
      continue;
    }
    ++grazing;
    ASSERT_TRUE(GrazesAnEdge(world, rays[i], whole))
        << "ray " << i << ": body " << tiled.body << " at " << tiled.fraction * length
        << " m, rayTest body " << whole.body << " at " << whole.fraction * length << " m";
  }
  std::printf("%d of %zu rays graze an edge and differ\n", grazing, rays.size());
  EXPECT_LE(grazing, static_cast<int>(rays.size() / 2000));
  for (int threads : {1, 2, 3, 8}) {
    RayCaster caster(world, threads);
    std::vector<RayHit> exact, tiled;
    caster.Cast(rays, exact, RayCaster::Mode::kExact);
    caster.Cast(rays, tiled, RayCaster::Mode::kTiled);
    ASSERT_EQ(exact.size(), reference.size());
    ASSERT_EQ(tiled.size(), reference.size());
    for (std::size_t i = 0; i < exact.size(); ++i) {
      // Whole rays: bit for bit what btCollisionWorld::rayTest says.
      ASSERT_EQ(exact[i].body, reference[i].body) << "ray " << i << ", " << threads << " threads";
      ASSERT_EQ(exact[i].fraction, reference[i].fraction)
          << "ray " << i << ", " << threads << " threads";
      ASSERT_EQ(exact[i].normal, reference[i].normal) << "ray " << i;
      // Tiled: no dependence on threads.
      ASSERT_EQ(tiled[i].body, tiled_one_thread[i].body) << "ray " << i << ", " << threads;
      ASSERT_EQ(tiled[i].fraction, tiled_one_thread[i].fraction) << "ray " << i << ", " << threads;
      ASSERT_EQ(tiled[i].normal, tiled_one_thread[i].normal) << "ray " << i << ", " << threads;
    }
  }
}

std::string WorldName(const testing::TestParamInfo<std::string>& world) {
  if (world.param == "agriculture") return "ReferenceMeshTerrain";
  if (world.param == "irregular") return "IrregularMeshTerrain";
  if (world.param == "worlds/valley.yaml") return "GridMeshFile";
  if (world.param == "worlds/bench/streets.yaml") return "Heightfield";
  if (world.param == "leaf-cards") return "LeafCardTreesOnAFloatGrid";
  return "Forest";
}

INSTANTIATE_TEST_SUITE_P(Worlds, RayCasterOn,
                         testing::Values("irregular", "leaf-cards", "agriculture",
                                         "worlds/valley.yaml", "worlds/bench/streets.yaml",
                                         "worlds/bench/forest_trail.yaml"),
                         WorldName);

// Which way each body is cast: the float-rounded terrain through its cells, each leaf-card tree
// as its trunk's faces and a BVH over its cards; the leaf-card trees' rays are really hit.
TEST(RayCaster, CastsLeafCardTreesAsTrunkFacesAndACardBvh) {
  test::ScratchDir dir;
  const World world(WorldFor("leaf-cards", dir));
  const std::vector<std::string> paths = RayCaster(world, 1).BodyPaths();
  ASSERT_EQ(paths.size(), world.bodies().size());
  int trees = 0;
  for (std::size_t b = 0; b < paths.size(); ++b) {
    if (world.bodies()[b].is_terrain) {
      EXPECT_EQ(paths[b], "cells");
    } else {
      EXPECT_EQ(paths[b], "faces+bvh") << world.bodies()[b].name;
      ++trees;
    }
  }
  EXPECT_EQ(trees, 8);
}

// The block form: each ray is made and taken exactly once, on whichever thread, and its hit is
// the one the batch form gives.
TEST(RayCaster, BlockCallbacksSeeEachRayOnceWithTheBatchHit) {
  const World world(LoadWorldSpec(test::SourcePath("worlds/valley.yaml")));
  std::vector<Ray> rays;
  for (int i = 0; i < 3000; ++i) {
    const double a = 0.01 * i;
    rays.push_back({{0.0f, 0.0f, 3.0f},
                    {static_cast<float>(40 * std::cos(a)), static_cast<float>(40 * std::sin(a)),
                     static_cast<float>(-6 + 0.003 * i)}});
  }
  RayCaster caster(world, 3);
  std::vector<RayHit> batch;
  caster.Cast(rays, batch);
  std::vector<int> made(rays.size(), 0), taken(rays.size(), 0);
  std::vector<RayHit> hits(rays.size());
  caster.Cast(
      static_cast<int>(rays.size()),
      [&](int begin, int end, Ray* block) {
        for (int i = begin; i < end; ++i) {
          ++made[static_cast<std::size_t>(i)];
          block[i - begin] = rays[static_cast<std::size_t>(i)];
        }
      },
      [&](int begin, int end, const RayHit* block) {
        for (int i = begin; i < end; ++i) {
          ++taken[static_cast<std::size_t>(i)];
          hits[static_cast<std::size_t>(i)] = block[i - begin];
        }
      });
  int returns = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(made[i], 1) << "ray " << i;
    ASSERT_EQ(taken[i], 1) << "ray " << i;
    ASSERT_EQ(hits[i].body, batch[i].body) << "ray " << i;
    ASSERT_EQ(hits[i].fraction, batch[i].fraction) << "ray " << i;
    returns += hits[i].body >= 0;
  }
  EXPECT_GT(returns, 1000);
}

// A shed that reaches 2 m past the terrain's edge: the tiled caster lists it in the border tiles
// and must still find the part beyond them, which a ray reaches only after leaving the grid.
TEST(RayCaster, FindsObjectsReachingPastTheTerrain) {
  WorldSpec w = FlatWorld(20.0);  // x, y in [-10, 10]
  ObjectSpec shed;
  shed.name = "shed";
  shed.position = {9.0, 0.0, 0.0};
  shed.size = {6, 2, 3};  // x in [6, 12]
  w.objects.push_back(shed);
  const World world(w);
  std::vector<Ray> rays = {{{8.0f, 9.9f, 1.0f}, {11.5f, 0.0f, 1.0f}}};
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const auto u = [&rng](float lo, float hi) {
      return lo + (hi - lo) * static_cast<float>(rng() >> 40) * 0x1.0p-24f;
    };
    rays.push_back({{u(-9, 9), u(-9, 9), u(0.5, 3)}, {u(10, 14), u(-3, 3), u(0, 3)}});
  }
  std::vector<RayHit> reference, tiled;
  RayCaster caster(world, 2);
  caster.CastWithCollisionWorld(rays, reference);
  caster.Cast(rays, tiled, RayCaster::Mode::kTiled);
  ASSERT_EQ(reference[0].body, 1);  // the shed, beyond x = 10
  int shed_hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    ASSERT_EQ(tiled[i].body, reference[i].body) << "ray " << i;
    const double length = (rays[i].to - rays[i].from).norm();
    ASSERT_NEAR(tiled[i].fraction * length, reference[i].fraction * length, kPieceRangeTol);
    shed_hits += reference[i].body == 1;
  }
  EXPECT_GT(shed_hits, 100);
}

TEST(Lidar, RangesInsideABoxRoomAreAnalytic) {
  WorldSpec w = FlatWorld();
  ObjectSpec room;
  room.name = "room";
  room.size = {10, 8, 4};
  room.absolute_z = true;
  w.objects.push_back(room);
  const World world(w);
  Lidar lidar(world, Exact(Preset("pandar40p")), 2);
  const Eigen::Vector3d p(0.7, -0.4, 1.5);
  LidarScan scan;
  lidar.Sweep(At(p.x(), p.y(), p.z(), 0.3), 0.0, scan);
  const std::vector<std::pair<Eigen::Vector3d, double>> planes = {
      {Eigen::Vector3d::UnitX(), 5}, {-Eigen::Vector3d::UnitX(), 5},
      {Eigen::Vector3d::UnitY(), 4}, {-Eigen::Vector3d::UnitY(), 4},
      {Eigen::Vector3d::UnitZ(), 4}, {-Eigen::Vector3d::UnitZ(), 0}};
  ASSERT_EQ(scan.points.size(), scan.rays);  // closed room: every ray returns
  double worst = 0;
  for (const LidarPoint& pt : scan.points) {
    const Eigen::Vector3d u = (pt.p_W.cast<double>() - p).normalized();
    worst = std::max(worst, std::abs(pt.range - ExitDistance(p, u, planes)));
  }
  std::printf("box room: %zu returns, worst range error %.2e m\n", scan.points.size(), worst);
  EXPECT_LT(worst, kRangeTol);
}

TEST(Lidar, RangesInsideACylinderAreAnalytic) {
  WorldSpec w = FlatWorld();
  ObjectSpec tank;
  tank.type = ObjectSpec::Type::kCylinder;
  tank.radius = 3.0;
  tank.height = 4.0;
  tank.absolute_z = true;
  w.objects.push_back(tank);
  const World world(w);
  Lidar lidar(world, Exact(Preset("vlp16")), 2);
  const Eigen::Vector3d p(0.4, 0.2, 1.0);
  LidarScan scan;
  lidar.Sweep(At(p.x(), p.y(), p.z()), 0.0, scan);
  // The cylinder is a 24-sided prism (MakeCylinder's default): side k faces the mid-angle.
  const int n = 24;
  std::vector<std::pair<Eigen::Vector3d, double>> planes = {{Eigen::Vector3d::UnitZ(), 4},
                                                            {-Eigen::Vector3d::UnitZ(), 0}};
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.5) / n;
    planes.push_back(
        {Eigen::Vector3d(std::cos(a), std::sin(a), 0), 3.0 * std::cos(std::numbers::pi / n)});
  }
  ASSERT_EQ(scan.points.size(), scan.rays);
  double worst = 0;
  for (const LidarPoint& pt : scan.points) {
    const Eigen::Vector3d u = (pt.p_W.cast<double>() - p).normalized();
    worst = std::max(worst, std::abs(pt.range - ExitDistance(p, u, planes)));
  }
  std::printf("cylinder: %zu returns, worst range error %.2e m\n", scan.points.size(), worst);
  EXPECT_LT(worst, kRangeTol);
}

TEST(Lidar, DownwardBeamsHitFlatGroundAtHOverTan) {
  const World world(FlatWorld(100.0));
  const LidarSpec spec = Exact(Preset("pandar40p"));
  Lidar lidar(world, spec, 2);
  const double h = 1.0;
  LidarScan scan;
  lidar.Sweep(At(0, 0, h), 0.0, scan);
  std::vector<int> per_ring(spec.channels.size(), 0);
  for (const LidarPoint& pt : scan.points) {
    const double elevation = spec.channels[pt.ring].elevation;
    ASSERT_LT(elevation, 0.0) << "only downward beams reach the ground";
    const double expected = h / std::tan(-elevation);  // horizontal distance
    EXPECT_NEAR(std::hypot(pt.p_W.x(), pt.p_W.y()), expected, kRangeTol) << "ring " << pt.ring;
    per_ring[pt.ring]++;
  }
  for (std::size_t i = 0; i < spec.channels.size(); ++i) {
    // Beams that land inside the 50 m half-width all return, whole revolutions of them.
    if (spec.channels[i].elevation < 0 && h / std::tan(-spec.channels[i].elevation) < 45.0) {
      EXPECT_EQ(per_ring[i], spec.ColumnsPerRevolution()) << "ring " << i;
    }
  }
}

TEST(Lidar, NothingBeyondMaxRangeOrInsideMinRange) {
  WorldSpec w = FlatWorld();
  ObjectSpec room;
  room.size = {10, 8, 4};
  room.absolute_z = true;
  w.objects.push_back(room);
  const World world(w);
  LidarSpec spec = Exact(Preset("vlp16"));
  spec.min_range = 1.5;
  spec.max_range = 4.0;
  Lidar lidar(world, spec, 1);
  LidarScan scan;
  lidar.Sweep(At(4.0, 0.0, 1.0), 0.0, scan);  // 1 m from the east wall, 9 m from the west one
  ASSERT_FALSE(scan.points.empty());
  for (const LidarPoint& pt : scan.points) {
    EXPECT_GE(pt.range, 1.5);
    EXPECT_LE(pt.range, 4.0);
  }
  EXPECT_LT(scan.points.size(), scan.rays / 2);  // most of the room lies outside [1.5, 4] m
}

TEST(Lidar, NoiseAndDropoutFollowTheSpec) {
  const World world(FlatWorld(100.0));
  LidarSpec spec = Preset("pandar40p");
  spec.range_noise = 0.05;
  spec.dropout = spec.dropout_at_max_range = 0.3;
  Lidar noisy(world, spec, 2);
  Lidar exact(world, Exact(spec), 2);
  LidarScan a, b;
  noisy.Sweep(At(0, 0, 1.0), 0.0, a);
  exact.Sweep(At(0, 0, 1.0), 0.0, b);
  const double kept = static_cast<double>(a.points.size()) / static_cast<double>(b.points.size());
  // Match each noisy return to its exact twin by ray (ring and azimuth identify the ray).
  std::map<std::pair<int, float>, float> truth;
  for (const LidarPoint& p : b.points) truth[{p.ring, p.azimuth}] = p.range;
  double sum = 0, sum2 = 0, within_1 = 0, within_2 = 0;
  for (const LidarPoint& p : a.points) {
    const double e = p.range - truth.at({p.ring, p.azimuth});
    sum += e;
    sum2 += e * e;
    within_1 += std::abs(e) < 0.05;
    within_2 += std::abs(e) < 0.10;
  }
  const double n = static_cast<double>(a.points.size());
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  std::printf(
      "noise: sigma %.4f m (set 0.05) over %.0f returns, %.3f within 1 sigma, %.3f within 2, "
      "dropout %.4f (set 0.3)\n",
      sigma, n, within_1 / n, within_2 / n, 1 - kept);
  EXPECT_NEAR(sigma, 0.05, 0.005);  // within 10 % of sigma
  // Normal, not merely of the right spread: 68.3 % within one sigma, 95.4 % within two.
  EXPECT_NEAR(within_1 / n, 0.683, 0.01);
  EXPECT_NEAR(within_2 / n, 0.954, 0.005);
  EXPECT_NEAR(1 - kept, 0.3, 0.02);  // within 2 points of the probability
}

TEST(Lidar, SameSeedSameScanWhateverTheThreadCount) {
  const World world(LoadWorldSpec(test::SourcePath("worlds/valley.yaml")));
  auto scan = [&](int threads, std::uint64_t seed) {
    LidarSpec spec = Preset("pandar40p");
    spec.dropout = 0.1;
    spec.seed = seed;
    Lidar lidar(world, spec, threads);
    LidarScan s;
    lidar.Sweep(At(0, 0, 1.6), 0.0, s);
    return s;
  };
  const LidarScan one = scan(1, 5), two = scan(2, 5), three = scan(3, 5), other = scan(2, 6);
  ASSERT_EQ(one.points.size(), two.points.size());
  ASSERT_EQ(one.points.size(), three.points.size());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    ASSERT_EQ(one.points[i].p_W, two.points[i].p_W) << i;
    ASSERT_EQ(one.points[i].range, three.points[i].range) << i;
    ASSERT_EQ(one.points[i].label, three.points[i].label) << i;
  }
  EXPECT_NE(
      one.points.size() == other.points.size() && one.points[0].range == other.points[0].range,
      true);
}

TEST(Lidar, LabelsComeFromTheBodyHit) {
  const World world(LoadWorldSpec(test::SourcePath("worlds/valley.yaml")));
  Lidar lidar(world, Exact(Preset("pandar40p")), 2);
  LidarScan scan;
  lidar.Sweep(At(0, 0, 1.6), 0.0, scan);
  // objects[2], the workshop, is axis-aligned: its bounds are the building itself.
  const Bounds3 hall = ComputeBounds(world.bodies()[3].mesh_W);
  int on_hall = 0, ground = 0;
  for (const LidarPoint& p : scan.points) {
    const Eigen::Vector3d q = p.p_W.cast<double>();
    const bool on_building_faces = (q.array() > hall.min.array() - 0.02).all() &&
                                   (q.array() < hall.max.array() + 0.02).all() &&
                                   q.z() > *world.TerrainHeight(q.x(), q.y()) + 0.3;
    if (on_building_faces) {
      // On its faces, clear of the ground: only the building can be there.
      EXPECT_EQ(p.label, SemanticClass::kBuilding);
      ++on_hall;
    }
    if (p.label == SemanticClass::kGround) {
      ++ground;
      EXPECT_NEAR(q.z(), *world.TerrainHeight(q.x(), q.y()),
                  0.01);  // ground points lie on the terrain
    }
  }
  EXPECT_GT(on_hall, 100);
  EXPECT_GT(ground, 1000);
}

TEST(Lidar, SpinsThroughEveryRevolutionWhateverTheClockOffset) {
  // Regression: rounding between a column's due time and the step time once stalled Update().
  const World world(FlatWorld(40.0));
  LidarSpec spec = Exact(Preset("vlp16"));
  spec.horizontal_resolution = 2.0 * kDeg;  // 180 columns: quick
  for (const double start : {0.0, 0.2, 0.2041666666666667, 1.0 / 3.0, 7.123456789}) {
    Lidar lidar(world, spec, 1);
    const double dt = 1.0 / 240.0;
    int revolutions = 0;
    double t = start;
    for (int step = 0; step <= 240 * 20; ++step, t = start + step * dt) {
      revolutions += lidar.Update(At(0, 0, 1), t) ? 1 : 0;
    }
    EXPECT_EQ(revolutions, 200) << "start " << start;  // 20 s at 10 Hz
    EXPECT_EQ(lidar.revolution().rays, 180u * 16u);    // whole revolutions
  }
  // Steps landing a hair (0.8 ps) before a column's due time, inside the due-time tolerance:
  // the column must be cast, not looped over (this hung a drive before the fix).
  Lidar lidar(world, spec, 1);
  const double period = 1.0 / (spec.rotation_hz * spec.ColumnsPerRevolution());
  int revolutions = lidar.Update(At(0, 0, 1), 0.0) ? 1 : 0;  // starts the clock at 0
  for (int j = 1; j <= 400; ++j)
    revolutions += lidar.Update(At(0, 0, 1), j * 9 * period - 8e-13) ? 1 : 0;
  EXPECT_EQ(revolutions, 20);  // 400 steps of 9 columns = 20 revolutions of 180
}

TEST(Lidar, TheRobotNeverSeesItself) {
  Simulation sim(LoadWorldSpec(test::SourcePath("worlds/flat.yaml")));
  sim.Settle();
  const LidarSpec spec = Exact(Preset("pandar40p"));
  Lidar lidar(sim.world(), spec, 2);
  LidarScan scan;
  const Eigen::Isometry3d X_WL =
      sim.vehicle().state().X_WR * LidarMount(spec, sim.vehicle().model());
  lidar.Sweep(X_WL, sim.time(), scan);
  float nearest = 1e9f;
  for (const LidarPoint& p : scan.points) nearest = std::min(nearest, p.range);
  // From 0.77 m up, the steepest beam (-25 deg) meets the ground 1.8 m away; the chassis and
  // mast lie within 0.6 m of the sensor.
  EXPECT_GT(nearest, 1.5f);
  for (const LidarPoint& p : scan.points) EXPECT_EQ(p.label, SemanticClass::kGround);
}

// One revolution while driving at 1 m/s toward a wall 6 m ahead: seen from the pose at the
// revolution's start, as a naive consumer would, the wall smears along x by the distance driven.
double WallSmear(double speed) {
  WorldSpec w = LoadWorldSpec(test::SourcePath("worlds/flat.yaml"));
  ObjectSpec wall;
  wall.type = ObjectSpec::Type::kWall;
  wall.name = "wall";
  wall.semantic = SemanticClass::kWall;
  wall.position = {7.0, 0.0, 0.0};
  wall.rpy = {0, 0, std::numbers::pi / 2};
  wall.length = 30;
  wall.height = 3;
  wall.thickness = 0.2;
  w.objects.push_back(wall);
  Simulation sim(w);
  sim.Settle();
  const LidarSpec spec = Exact(Preset("vlp16"));
  const Eigen::Isometry3d X_RL = LidarMount(spec, sim.vehicle().model());
  sim.vehicle().SetCommand({speed, 0.0});
  while (sim.time() < 2.0) sim.Step();  // reach the speed
  Lidar lidar(sim.world(), spec, 2);
  lidar.Update(sim.vehicle().state().X_WR * X_RL, sim.time());
  const Eigen::Isometry3d X_WL_start = sim.vehicle().state().X_WR * X_RL;
  while (true) {
    sim.Step();
    if (lidar.Update(sim.vehicle().state().X_WR * X_RL, sim.time())) break;
  }
  float lo = 1e9f, hi = -1e9f;
  for (const LidarPoint& p : lidar.revolution().points) {
    if (p.label != SemanticClass::kWall || std::abs(p.p_W.y()) > 2.0f) continue;
    // Face of the wall toward the robot, in the start pose's sensor frame.
    const float x = (X_WL_start.cast<float>() * p.p_L).x();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi - lo;
}

TEST(Lidar, DrivingSmearsAWallByTheDistanceDrivenInARevolution) {
  const double moving = WallSmear(1.0);
  const double still = WallSmear(0.0);
  std::printf("wall smear in one revolution: %.4f m at 1 m/s, %.4f m standing\n", moving, still);
  EXPECT_NEAR(moving, 0.1, 0.02);  // 1 m/s for 0.1 s (10 Hz)
  EXPECT_LT(still, 0.005);
}

}  // namespace
}  // namespace autoscan::sim

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>

#include "autoscan/core/atomic_file.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"
#include "commands.h"

namespace autoscan::app {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A detailed tree (about 1,300 triangles): trunk and crown, subdivided.
sim::TriangleMesh DetailedTree() {
  sim::TriangleMesh tree = sim::MakeCylinder(0.2, 2.4, 24);
  sim::TransformMesh(tree, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.2)));
  sim::TriangleMesh crown = sim::MakeCone(2.0, 4.5, 40);
  sim::TransformMesh(crown, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.8)));
  sim::AppendMesh(tree, sim::Subdivide(crown, 2.0));
  return tree;
}

// The benchmark scene measured in DESIGN.md: 200 x 200 m heightfield (80k triangles), 60 box
// buildings and 40 detailed trees, placed from a fixed seed.
sim::WorldSpec BenchWorld(const std::string& tree_file) {
  sim::WorldSpec w;
  w.file = "bench lidar world";
  w.terrain.kind = sim::TerrainSpec::Kind::kHeightfield;
  w.terrain.heightfield = {200.0, 200.0, 1.0, 6.0, 40.0, 0.0, 3};
  std::mt19937_64 rng(11);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 100; ++i) {
    sim::ObjectSpec o;
    o.name = (i < 60 ? "building_" : "tree_") + std::to_string(i);
    // Keep the middle 10 m clear for the sensor.
    double x = 0, y = 0;
    while (std::hypot(x, y) < 10.0) {
      x = u(-90, 90);
      y = u(-90, 90);
    }
    o.position = {x, y, i < 60 ? -0.5 : 0.0};
    o.rpy = {0, 0, u(0, std::numbers::pi)};
    if (i < 60) {
      o.type = sim::ObjectSpec::Type::kBox;
      o.semantic = sim::SemanticClass::kBuilding;
      o.size = {u(6, 20), u(6, 20), u(4, 15)};
    } else {
      o.type = sim::ObjectSpec::Type::kMesh;
      o.semantic = sim::SemanticClass::kVegetation;
      o.mesh_path = tree_file;
    }
    w.objects.push_back(o);
  }
  return w;
}

}  // namespace

int RunBenchLidar(const BenchLidarOptions& o) {
  if (o.revolutions < 1) throw core::InputError("--revolutions must be >= 1");
  const sim::LidarSpec spec = sim::LoadLidarSpec(
      (std::filesystem::path(sim::DataDir()) / "robots/sensors/pandar40p.yaml").string());
  const int rays_per_revolution =
      spec.ColumnsPerRevolution() * static_cast<int>(spec.channels.size());
  std::unique_ptr<sim::World> loaded;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  if (o.world.empty()) {
    const std::string tree_file = (std::filesystem::temp_directory_path() /
                                   ("autoscan_bench_tree_" + std::to_string(::getpid()) + ".obj"))
                                      .string();
    const sim::TriangleMesh tree = DetailedTree();
    sim::WriteObj(tree, tree_file);
    loaded = std::make_unique<sim::World>(BenchWorld(tree_file));
    std::filesystem::remove(tree_file);
    std::printf(
        "bench lidar: %zu triangles (terrain %zu, trees %zu each), Pandar40P full revolutions of "
        "%d rays\n",
        loaded->TriangleCount(), loaded->bodies()[0].mesh_W.triangles.size(), tree.triangles.size(),
        rays_per_revolution);
  } else {
    const sim::WorldSpec world_spec = sim::LoadWorldSpec(o.world);
    loaded = std::make_unique<sim::World>(world_spec);
    at = {world_spec.robot.spawn.x, world_spec.robot.spawn.y};
    std::printf(
        "bench lidar: %s, %zu triangles, Pandar40P full revolutions of %d rays from the "
        "spawn point\n",
        o.world.c_str(), loaded->TriangleCount(), rays_per_revolution);
  }
  const sim::World& world = *loaded;
  const std::optional<double> ground = world.TerrainHeight(at.x(), at.y());
  if (!ground) {
    throw core::InputError(o.world +
                           ": robot.spawn lies off the terrain; move it onto the terrain");
  }

  // The rays of one revolution from 1 m above the terrain at the centre (or the spawn point).
  const Eigen::Vector3f origin(static_cast<float>(at.x()), static_cast<float>(at.y()),
                               static_cast<float>(*ground + 1.0));
  std::vector<sim::Ray> rays;
  for (int c = 0; c < spec.ColumnsPerRevolution(); ++c) {
    for (const sim::LidarChannel& ch : spec.channels) {
      const double az = c * spec.horizontal_resolution + ch.azimuth_offset;
      const Eigen::Vector3f d =
          Eigen::Vector3d(std::cos(ch.elevation) * std::cos(az),
                          std::cos(ch.elevation) * std::sin(az), std::sin(ch.elevation))
              .cast<float>();
      rays.push_back({origin, origin + d * static_cast<float>(spec.max_range)});
    }
  }
  std::vector<sim::RayHit> hits;
  auto time_it = [&](const std::function<void()>& cast) {
    std::vector<double> rates;
    cast();  // warm-up
    for (int r = 0; r < o.revolutions; ++r) {
      const auto start = std::chrono::steady_clock::now();
      cast();
      rates.push_back(
          static_cast<double>(rays.size()) /
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return Median(rates);
  };
  sim::RayCaster one(world, 1), two(world, 2);
  const double baseline = time_it([&] { one.CastWithCollisionWorld(rays, hits); });
  const double exact2 = time_it([&] { two.Cast(rays, hits, sim::RayCaster::Mode::kExact); });
  const double rate1 = time_it([&] { one.Cast(rays, hits); });
  const double rate2 = time_it([&] { two.Cast(rays, hits); });
  std::size_t returns = 0;
  for (const sim::RayHit& h : hits) returns += h.body >= 0;
  const double per_rev = static_cast<double>(rays.size());
  std::printf("  btCollisionWorld::rayTest, 1 thread: %.3f M rays/s (%.1f rev/s)\n", baseline / 1e6,
              baseline / per_rev);
  std::printf(
      "  autoscan caster, whole rays, 2 threads: %.3f M rays/s (%.1f rev/s, %.2fx baseline)\n",
      exact2 / 1e6, exact2 / per_rev, exact2 / baseline);
  std::printf("  autoscan caster, 1 thread:           %.3f M rays/s (%.1f rev/s, %.2fx baseline)\n",
              rate1 / 1e6, rate1 / per_rev, rate1 / baseline);
  std::printf("  autoscan caster, 2 threads:          %.3f M rays/s (%.1f rev/s, %.2fx baseline)\n",
              rate2 / 1e6, rate2 / per_rev, rate2 / baseline);
  std::printf("  %zu of %zu rays return; medians of %d revolutions\n", returns, rays.size(),
              o.revolutions);
  if (!o.json.empty()) {
    const nlohmann::json report = {{"benchmark", "lidar"},
                                   {"world", o.world.empty() ? "built-in" : o.world},
                                   {"triangles", world.TriangleCount()},
                                   {"rays_per_revolution", rays.size()},
                                   {"baseline_rays_per_s", baseline},
                                   {"rays_per_s_whole_2_threads", exact2},
                                   {"rays_per_s_1_thread", rate1},
                                   {"rays_per_s_2_threads", rate2},
                                   {"speedup_2_threads", rate2 / baseline}};
    core::WriteFileAtomically(o.json, report.dump(2) + "\n");
  }
  return 0;
}

}  // namespace autoscan::app

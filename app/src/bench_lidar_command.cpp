// `autoscan bench lidar`: the ray caster's rate against btCollisionWorld::rayTest.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <random>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/errors.h"
#include "autoscan/core/statistics.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/world.h"
#include "autoscan/sim/world_spec.h"
#include "bench_lidar_scenes.h"
#include "command.h"
#include "embree_reference.h"

namespace autoscan::app {
namespace {

struct BenchLidarOptions {
  int revolutions = 5;  // timed revolutions per configuration; the median is reported
  std::string json;     // optional JSON report file
  std::string world;    // a world file to cast in, from its spawn point; empty: a built-in scene
  std::string scene = "mixed";  // the built-in scene
};

// The world to cast in, and where from: the built-in scene (a terrain with detailed trees) at
// its centre, or a world file at its spawn.
struct Scene {
  std::unique_ptr<sim::World> world;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

Scene LoadScene(const BenchLidarOptions& o, int rays_per_revolution) {
  Scene scene;
  if (o.world.empty()) {
    scene.world = MakeBenchLidarScene(o.scene);
    std::printf("  Pandar40P full revolutions of %d rays from 1 m above the centre\n",
                rays_per_revolution);
    return scene;
  }
  const sim::WorldSpec world_spec = sim::LoadWorldSpec(o.world);
  scene.world = std::make_unique<sim::World>(world_spec);
  scene.at = {world_spec.robot.spawn.x, world_spec.robot.spawn.y};
  std::printf(
      "bench lidar: %s, %zu triangles, Pandar40P full revolutions of %d rays from the spawn "
      "point\n",
      o.world.c_str(), scene.world->TriangleCount(), rays_per_revolution);
  return scene;
}

// The rays of one revolution from `origin`.
std::vector<sim::Ray> RevolutionRays(const sim::LidarSpec& spec, const Eigen::Vector3f& origin) {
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
  return rays;
}

// Rays per second of each configuration: medians over the revolutions, after a warm-up.
struct Rates {
  double baseline = 0, exact2 = 0, rate1 = 0, rate2 = 0;
  double embree = 0;  // Embree 3, rtcIntersect1, 1 thread: the yardstick
  std::size_t returns = 0;
  std::size_t embree_disagree = 0;  // rays whose body differs from the caster's
};

Rates Measure(const sim::World& world, const std::vector<sim::Ray>& rays, int revolutions) {
  std::vector<sim::RayHit> hits;
  auto time_it = [&](const std::function<void()>& cast) {
    std::vector<double> rates;
    cast();  // warm-up
    for (int r = 0; r < revolutions; ++r) {
      const auto start = std::chrono::steady_clock::now();
      cast();
      rates.push_back(
          static_cast<double>(rays.size()) /
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return core::MedianOf(rates);
  };
  sim::RayCaster one(world, 1), two(world, 2);
  Rates r;
  r.baseline = time_it([&] { one.CastWithCollisionWorld(rays, hits); });
  r.exact2 = time_it([&] { two.Cast(rays, hits, sim::RayCaster::Mode::kExact); });
  r.rate1 = time_it([&] { one.Cast(rays, hits); });
  r.rate2 = time_it([&] { two.Cast(rays, hits); });
  for (const sim::RayHit& h : hits) r.returns += h.body >= 0;
  const EmbreeReference embree(world);
  std::vector<sim::RayHit> reference;
  r.embree = time_it([&] { embree.Cast(rays, reference); });
  for (std::size_t i = 0; i < rays.size(); ++i)
    r.embree_disagree += reference[i].body != hits[i].body;
  return r;
}

void Print(const Rates& r, std::size_t rays, int revolutions) {
  const double per_rev = static_cast<double>(rays);
  std::printf("  btCollisionWorld::rayTest, 1 thread: %.3f M rays/s (%.1f rev/s)\n",
              r.baseline / 1e6, r.baseline / per_rev);
  std::printf(
      "  autoscan caster, whole rays, 2 threads: %.3f M rays/s (%.1f rev/s, %.2fx baseline)\n",
      r.exact2 / 1e6, r.exact2 / per_rev, r.exact2 / r.baseline);
  std::printf("  autoscan caster, 1 thread:           %.3f M rays/s (%.1f rev/s, %.2fx baseline)\n",
              r.rate1 / 1e6, r.rate1 / per_rev, r.rate1 / r.baseline);
  std::printf("  autoscan caster, 2 threads:          %.3f M rays/s (%.1f rev/s, %.2fx baseline)\n",
              r.rate2 / 1e6, r.rate2 / per_rev, r.rate2 / r.baseline);
  std::printf(
      "  Embree 3 rtcIntersect1, 1 thread:    %.3f M rays/s (reference; caster at %.2fx of it, "
      "%zu rays hit another body)\n",
      r.embree / 1e6, r.rate1 / r.embree, r.embree_disagree);
  std::printf("  %zu of %zu rays return; medians of %d revolutions\n", r.returns, rays,
              revolutions);
}

int Run(const BenchLidarOptions& o) {
  if (o.revolutions < 1) throw core::InputError("--revolutions must be >= 1");
  const sim::LidarSpec spec = sim::LoadLidarSpec(
      (std::filesystem::path(sim::DataDir()) / "robots/sensors/pandar40p.yaml").string());
  const int rays_per_revolution =
      spec.ColumnsPerRevolution() * static_cast<int>(spec.channels.size());
  const Scene scene = LoadScene(o, rays_per_revolution);
  const sim::World& world = *scene.world;
  const std::optional<double> ground = world.TerrainHeight(scene.at.x(), scene.at.y());
  if (!ground) {
    throw core::InputError(o.world +
                           ": robot.spawn lies off the terrain; move it onto the terrain");
  }
  // One revolution from 1 m above the terrain at the centre (or the spawn point).
  const std::vector<sim::Ray> rays = RevolutionRays(
      spec, Eigen::Vector3f(static_cast<float>(scene.at.x()), static_cast<float>(scene.at.y()),
                            static_cast<float>(*ground + 1.0)));
  const Rates r = Measure(world, rays, o.revolutions);
  Print(r, rays.size(), o.revolutions);
  if (!o.json.empty()) {
    const nlohmann::json report = {{"benchmark", "lidar"},
                                   {"world", o.world.empty() ? "scene " + o.scene : o.world},
                                   {"triangles", world.TriangleCount()},
                                   {"rays_per_revolution", rays.size()},
                                   {"baseline_rays_per_s", r.baseline},
                                   {"rays_per_s_whole_2_threads", r.exact2},
                                   {"rays_per_s_1_thread", r.rate1},
                                   {"rays_per_s_2_threads", r.rate2},
                                   {"speedup_2_threads", r.rate2 / r.baseline},
                                   {"embree_rays_per_s_1_thread", r.embree},
                                   {"caster_to_embree_1_thread", r.rate1 / r.embree},
                                   {"embree_body_disagreements", r.embree_disagree}};
    core::WriteFileAtomically(o.json, report.dump(2) + "\n");
  }
  return kExitDone;
}

}  // namespace

void AddBenchLidarCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchLidarOptions>();
  CLI::App* cmd = Subcommand(
      bench, "lidar",
      "Ray-casting rate of full Pandar40P revolutions on a 200 x 200 m scene, 1 and 2 threads, "
      "vs rayTest");
  WithDefault(*cmd, "--revolutions", o->revolutions, "Timed revolutions per configuration");
  Optional(*cmd, "--world", o->world,
           "Cast in this world, from 1 m above its spawn point, instead of a built-in scene");
  std::string names;
  for (const std::string& n : BenchLidarSceneNames()) names += (names.empty() ? "" : ", ") + n;
  WithDefault(*cmd, "--scene", o->scene, "Built-in scene: " + names);
  Exclusive(*cmd, {"--world", "--scene"});
  Optional(*cmd, "--json", o->json, "Also write the figures to this JSON file");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app

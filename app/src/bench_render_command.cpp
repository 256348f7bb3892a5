// `autoscan bench render`: frame times of the off-screen renderer and the encoder's rate.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>

#include "autoscan/core/errors.h"
#include "autoscan/render/display_cloud.h"
#include "autoscan/render/renderer.h"
#include "autoscan/render/video_writer.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "autoscan/trial/scene.h"
#include "command.h"

namespace autoscan::app {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

struct BenchRenderOptions {
  int frames = 9;  // timed frames per case; the median is reported
  std::size_t display_points = render::DisplayCloudParams{}.budget;  // display cloud budget
};

int Run(const BenchRenderOptions& o) {
  if (o.frames < 1) throw core::InputError("--frames must be >= 1");
  if (o.display_points < 1) throw core::InputError("--display-points must be >= 1");
  render::Renderer renderer(1280, 720);  // EGL first
  const sim::WorldSpec spec =
      sim::LoadWorldSpec((std::filesystem::path(sim::DataDir()) / "worlds/valley.yaml").string());
  sim::Simulation simulation(spec);
  simulation.Settle();
  const render::Camera camera =
      trial::MakeCamera("chase", spec, simulation.vehicle().state().X_WR, 1280, 720);
  std::printf("bench render: 1280 x 720, %s, default world, %d frames per case\n",
              renderer.Description().c_str(), o.frames);
  std::mt19937_64 rng(5);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  // A scanned cloud stand-in: points on the terrain of the scan region.
  auto terrain_points = [&](int n) {
    std::vector<Eigen::Vector3f> cloud;
    cloud.reserve(static_cast<std::size_t>(n));
    while (static_cast<int>(cloud.size()) < n) {
      const double x = u(-28, 28), y = u(-28, 28);
      if (const auto z = simulation.world().TerrainHeight(x, y))
        cloud.emplace_back(x, y, *z + 0.02);
    }
    return cloud;
  };
  render::Image last;
  auto median_ms = [&](const render::Scene& scene) {
    std::vector<double> ms;
    renderer.Render(scene, camera);  // warm-up
    for (int f = 0; f < o.frames; ++f) {
      const auto start = std::chrono::steady_clock::now();
      last = renderer.Render(scene, camera);
      ms.push_back(1e3 * Seconds(start));
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
  };
  std::vector<Eigen::Vector3f> million;
  for (const int n : {0, 100000, 300000, 1000000}) {
    const std::vector<Eigen::Vector3f> cloud = terrain_points(n);
    render::Scene scene = trial::BuildScene(simulation.world(), simulation.vehicle());
    if (n > 0) scene.points.push_back(trial::HeightColoredCloud(cloud));
    const double ms = median_ms(scene);
    std::printf("  %7d points drawn raw: median %.1f ms per frame (%.1f frames/s)\n", n, ms,
                1e3 / ms);
    if (n == 1000000) million = cloud;
  }
  // What a trial draws: the same million scanned points through the display cloud at its budget,
  // with the driven path and the overlay.
  render::DisplayCloud display({.budget = o.display_points});
  const auto add_start = std::chrono::steady_clock::now();
  for (const Eigen::Vector3f& p : million) display.Add(p, {0.8f, 0.8f, 0.8f});
  const double add_s = Seconds(add_start);
  render::Scene scene = trial::BuildScene(simulation.world(), simulation.vehicle());
  scene.points.push_back(display.item());
  scene.lines.push_back({{{-10, 0, 1}, {0, 5, 1}, {10, 0, 1}}, {1.0f, 0.35f, 0.1f}, 3.0f});
  scene.overlay = {"T 1234.5 S   DIST 512.3 M   V 0.98 M/S", "POINTS 1000000   DRAWN 250000"};
  const double ms = median_ms(scene);
  std::printf(
      "  1000000 points through the display cloud (budget %zu): %zu drawn at a %.2f m voxel, "
      "median %.1f ms per frame (%.1f frames/s); adding them took %.0f ms (%.1f M points/s)\n",
      o.display_points, display.size(), display.voxel(), ms, 1e3 / ms, 1e3 * add_s,
      1e-6 * static_cast<double>(million.size()) / add_s);
  const std::string video = (std::filesystem::temp_directory_path() /
                             ("autoscan_bench_" + std::to_string(::getpid()) + ".mp4"))
                                .string();
  {
    render::VideoWriter writer(video, 1280, 720, 10);
    const auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < o.frames; ++f) writer.Write(last);
    writer.Close();
    std::printf("  H.264 encode (libx264 veryfast, 1280 x 720): %.1f frames/s\n",
                o.frames / Seconds(start));
  }
  std::filesystem::remove(video);
  return kExitDone;
}

}  // namespace

void AddBenchRenderCommand(CLI::App& bench, Commands& commands) {
  auto o = std::make_shared<BenchRenderOptions>();
  CLI::App* cmd = Subcommand(
      bench, "render",
      "ms per 1280x720 frame of the default world with 0, 100k, 300k and 1M points, and encode "
      "fps");
  WithDefault(*cmd, "--display-points", o->display_points,
              "Display cloud budget for the trial-like case");
  WithDefault(*cmd, "--frames", o->frames, "Timed frames per case");
  commands.push_back({cmd, [o](Interrupts&) { return Run(*o); }});
}

}  // namespace autoscan::app

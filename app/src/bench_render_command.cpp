#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "autoscan/render/renderer.h"
#include "autoscan/render/video_writer.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/simulation.h"
#include "commands.h"
#include "scene_builder.h"

namespace autoscan::app {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int RunBenchRender(const BenchRenderOptions& o) {
  if (o.frames < 1) throw sim::InputError("--frames must be >= 1");
  render::Renderer renderer(1280, 720);  // EGL first
  const sim::WorldSpec spec =
      sim::LoadWorldSpec((std::filesystem::path(sim::DataDir()) / "worlds/valley.yaml").string());
  sim::Simulation simulation(spec);
  simulation.Settle();
  const render::Camera camera =
      MakeCamera("chase", spec, simulation.vehicle().state().X_WR, 1280, 720);
  std::printf("bench render: 1280 x 720, %s, default world, %d frames per case\n",
              renderer.Description().c_str(), o.frames);
  std::mt19937_64 rng(5);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  render::Image last;
  for (const int n : {0, 100000, 300000, 1000000}) {
    // A scanned cloud stand-in: points on the terrain of the scan region.
    std::vector<Eigen::Vector3f> cloud;
    cloud.reserve(static_cast<std::size_t>(n));
    while (static_cast<int>(cloud.size()) < n) {
      const double x = u(-28, 28), y = u(-28, 28);
      if (const auto z = simulation.world().TerrainHeight(x, y))
        cloud.emplace_back(x, y, *z + 0.02);
    }
    render::Scene scene = BuildScene(simulation.world(), simulation.vehicle());
    if (n > 0) scene.points.push_back(HeightColoredCloud(cloud));
    std::vector<double> ms;
    renderer.Render(scene, camera);  // warm-up
    for (int f = 0; f < o.frames; ++f) {
      const auto start = std::chrono::steady_clock::now();
      last = renderer.Render(scene, camera);
      ms.push_back(1e3 * Seconds(start));
    }
    std::sort(ms.begin(), ms.end());
    std::printf("  %7d points: median %.1f ms per frame (%.1f frames/s)\n", n, ms[ms.size() / 2],
                1e3 / ms[ms.size() / 2]);
  }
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
  return 0;
}

}  // namespace autoscan::app

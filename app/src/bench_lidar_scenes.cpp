#include "bench_lidar_scenes.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <random>

#include "autoscan/core/did_you_mean.h"
#include "autoscan/core/errors.h"
#include "autoscan/sim/sample_meshes.h"

namespace autoscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kForestTrees = 300;
constexpr int kLeafCards = 470;  // with the trunk's 48 triangles: about 1,000 per tree

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Meshes written for one scene, removed when it is built.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("autoscan_bench_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string Write(const sim::TriangleMesh& m, const std::string& name) const {
    const std::string path = (dir / name).string();
    sim::WriteObj(m, path);
    return path;
  }
};

// A detailed tree (about 1,300 triangles): trunk and crown, subdivided.
sim::TriangleMesh DetailedTree() {
  sim::TriangleMesh tree = sim::MakeCylinder(0.2, 2.4, 24);
  sim::TransformMesh(tree, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.2)));
  sim::TriangleMesh crown = sim::MakeCone(2.0, 4.5, 40);
  sim::TransformMesh(crown, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.8)));
  sim::AppendMesh(tree, sim::Subdivide(crown, 2.0));
  return tree;
}

sim::WorldSpec Named(const std::string& name) {
  sim::WorldSpec w;
  w.file = "bench lidar scene " + name;
  w.name = name;
  return w;
}

// The benchmark scene measured in DESIGN.md: 200 x 200 m heightfield (80k triangles), 60 box
// buildings and 40 detailed trees, placed from a fixed seed.
sim::WorldSpec Mixed(const Scratch& scratch) {
  sim::WorldSpec w = Named("mixed");
  w.terrain.kind = sim::TerrainSpec::Kind::kHeightfield;
  w.terrain.heightfield = {200.0, 200.0, 1.0, 6.0, 40.0, 0.0, 3};
  const std::string tree_file = scratch.Write(DetailedTree(), "tree.obj");
  std::mt19937_64 rng(11);
  for (int i = 0; i < 100; ++i) {
    sim::ObjectSpec o;
    o.name = (i < 60 ? "building_" : "tree_") + std::to_string(i);
    // Keep the middle 10 m clear for the sensor.
    double x = 0, y = 0;
    while (std::hypot(x, y) < 10.0) {
      x = Uniform(rng, -90, 90);
      y = Uniform(rng, -90, 90);
    }
    o.position = {x, y, i < 60 ? -0.5 : 0.0};
    o.rpy = {0, 0, Uniform(rng, 0, std::numbers::pi)};
    if (i < 60) {
      o.type = sim::ObjectSpec::Type::kBox;
      o.semantic = sim::SemanticClass::kBuilding;
      o.size = {Uniform(rng, 6, 20), Uniform(rng, 6, 20), Uniform(rng, 4, 15)};
    } else {
      o.type = sim::ObjectSpec::Type::kMesh;
      o.semantic = sim::SemanticClass::kVegetation;
      o.mesh_path = tree_file;
    }
    w.objects.push_back(o);
  }
  return w;
}

sim::WorldSpec MeshTerrain(const std::string& name, const std::string& file) {
  sim::WorldSpec w = Named(name);
  w.terrain.kind = sim::TerrainSpec::Kind::kMesh;
  w.terrain.mesh_path = file;
  return w;
}

// 300 trees on a 120 x 120 m heightfield, 4 m apart or more, the middle 8 m clear: as leaf-card
// meshes (a few variants) or as the `tree` primitive of the same height, crown and trunk.
sim::WorldSpec Forest(const Scratch& scratch, bool meshes) {
  sim::WorldSpec w = Named(meshes ? "forest-meshes" : "forest-primitives");
  w.terrain.kind = sim::TerrainSpec::Kind::kHeightfield;
  w.terrain.heightfield = {120.0, 120.0, 0.5, 3.0, 30.0, 0.0, 5};
  constexpr int kVariants = 6;
  std::vector<std::string> files;
  std::vector<double> heights;
  for (int v = 0; v < kVariants; ++v) {
    heights.push_back(7.0 + 1.5 * v);
    if (meshes) {
      files.push_back(scratch.Write(
          sim::LeafCardTree(heights.back(), 2.2, 0.18, kLeafCards, 100 + static_cast<unsigned>(v)),
          "tree" + std::to_string(v) + ".obj"));
    }
  }
  std::mt19937_64 rng(17);
  std::vector<Eigen::Vector2d> placed;
  while (static_cast<int>(placed.size()) < kForestTrees) {
    const Eigen::Vector2d p(Uniform(rng, -56, 56), Uniform(rng, -56, 56));
    if (p.norm() < 8.0) continue;
    bool clear = true;
    for (const Eigen::Vector2d& q : placed) clear = clear && (p - q).norm() >= 4.0;
    if (!clear) continue;
    const int v = static_cast<int>(placed.size()) % kVariants;
    placed.push_back(p);
    sim::ObjectSpec o;
    o.name = "tree_" + std::to_string(placed.size());
    o.semantic = sim::SemanticClass::kVegetation;
    o.position = {p.x(), p.y(), 0.0};
    o.rpy = {0, 0, Uniform(rng, 0, 2 * std::numbers::pi)};
    if (meshes) {
      o.type = sim::ObjectSpec::Type::kMesh;
      o.mesh_path = files[static_cast<std::size_t>(v)];
    } else {
      o.type = sim::ObjectSpec::Type::kTree;
      o.height = heights[static_cast<std::size_t>(v)];
      o.radius = 2.2;
      o.trunk_radius = 0.18;
    }
    w.objects.push_back(o);
  }
  return w;
}

struct SceneMaker {
  std::string name;
  std::string what;
  std::function<sim::WorldSpec(const Scratch&)> make;
};

const std::vector<SceneMaker>& Makers() {
  static const std::vector<SceneMaker> makers = {
      {"mixed", "200 x 200 m heightfield, 60 box buildings, 40 subdivided trees (DESIGN.md)",
       Mixed},
      {"irregular", "an irregular terrain mesh, 60 x 60 m in 3,528 triangles (jittered vertices)",
       [](const Scratch& s) {
         return MeshTerrain("irregular", s.Write(sim::JitteredTerrain(60.0, 42, 6.0, 11), "t.obj"));
       }},
      {"float-grid",
       "a 200 x 200 m terrain grid in float, its last cells narrower (no exact grid): 80,000 "
       "triangles",
       [](const Scratch& s) {
         return MeshTerrain("float-grid", s.Write(sim::FloatNoiseGrid(200.0, 200, 6.0), "t.obj"));
       }},
      {"forest-meshes", "300 leaf-card tree meshes (about 1,000 triangles each) on hills",
       [](const Scratch& s) { return Forest(s, true); }},
      {"forest-primitives", "the same 300 trees as the `tree` primitive",
       [](const Scratch& s) { return Forest(s, false); }},
  };
  return makers;
}

}  // namespace

const std::vector<std::string>& BenchLidarSceneNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const SceneMaker& m : Makers()) n.push_back(m.name);
    return n;
  }();
  return names;
}

std::unique_ptr<sim::World> MakeBenchLidarScene(const std::string& name) {
  for (const SceneMaker& m : Makers()) {
    if (m.name != name) continue;
    const Scratch scratch;
    auto world = std::make_unique<sim::World>(m.make(scratch));
    std::printf("bench lidar: scene %s: %s; %zu triangles\n", name.c_str(), m.what.c_str(),
                world->TriangleCount());
    return world;
  }
  std::string list;
  for (const std::string& n : BenchLidarSceneNames()) list += (list.empty() ? "" : ", ") + n;
  const std::string guess = core::DidYouMean(name, BenchLidarSceneNames());
  throw core::InputError("--scene " + name + ": no such scene" +
                         (guess.empty() ? "" : "; did you mean " + guess + "?") + " (" + list +
                         ")");
}

}  // namespace autoscan::app

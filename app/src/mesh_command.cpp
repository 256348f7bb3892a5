// `autoscan mesh`: the tools that make the project's generated meshes.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "autoscan/core/errors.h"
#include "autoscan/sim/husky_meshes.h"
#include "autoscan/sim/mesh.h"
#include "autoscan/sim/world.h"
#include "command.h"

namespace autoscan::app {
namespace {

int Terrain(const std::string& world, const std::string& out) {
  const sim::WorldSpec spec = sim::LoadWorldSpec(world);
  const sim::World w(spec);
  const sim::TriangleMesh& terrain = w.bodies().front().mesh_W;
  sim::WriteObj(terrain, out, "terrain of " + spec.file + " written by autoscan mesh terrain");
  std::printf("wrote %s: %zu vertices, %zu triangles\n", out.c_str(), terrain.vertices.size(),
              terrain.triangles.size());
  return kExitDone;
}

int Husky(const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (!std::filesystem::is_directory(out_dir)) {
    throw core::InputError(out_dir + ": cannot create the folder");
  }
  for (const auto& [name, mesh] : sim::HuskyVisualMeshes()) {
    const std::string path = (std::filesystem::path(out_dir) / (name + ".obj")).string();
    sim::WriteObj(mesh, path, "autoscan Husky visual mesh '" + name + "' (autoscan mesh husky)");
    std::printf("wrote %s: %zu triangles\n", path.c_str(), mesh.triangles.size());
  }
  return kExitDone;
}

struct MeshOptions {
  std::string terrain_world, terrain_out, husky_out;
};

}  // namespace

void AddMeshCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<MeshOptions>();
  CLI::App* mesh = Subcommand(app, "mesh", "Mesh tools that make the project's generated meshes");
  NeedsSubcommand(*mesh);
  CLI::App* terrain =
      Subcommand(*mesh, "terrain", "Write a world's terrain as a Wavefront OBJ file");
  Required(*terrain, "world", o->terrain_world, "World YAML file");
  Required(*terrain, "--out", o->terrain_out, "OBJ file to write");
  commands.push_back(
      {terrain, [o](Interrupts&) { return Terrain(o->terrain_world, o->terrain_out); }});
  CLI::App* husky = Subcommand(*mesh, "husky", "Write the project's Husky visual meshes (OBJ)");
  Required(*husky, "--out", o->husky_out, "Folder for chassis.obj, wheel.obj, mast.obj, lidar.obj");
  commands.push_back({husky, [o](Interrupts&) { return Husky(o->husky_out); }});
}

}  // namespace autoscan::app

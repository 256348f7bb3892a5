#include <cstdio>
#include <filesystem>
#include <numbers>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/mesh.h"
#include "autoscan/sim/world.h"
#include "commands.h"
#include "husky_meshes.h"

namespace autoscan::app {

int RunMeshTerrain(const std::string& world, const std::string& out) {
  const sim::WorldSpec spec = sim::LoadWorldSpec(world);
  const sim::World w(spec);
  const sim::TriangleMesh& terrain = w.bodies().front().mesh_W;
  sim::WriteObj(terrain, out, "terrain of " + spec.file + " written by autoscan mesh terrain");
  std::printf("wrote %s: %zu vertices, %zu triangles\n", out.c_str(), terrain.vertices.size(),
              terrain.triangles.size());
  return 0;
}

int RunMeshHusky(const std::string& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (!std::filesystem::is_directory(out_dir))
    throw core::InputError(out_dir + ": cannot create the folder");
  for (const auto& [name, mesh] : HuskyVisualMeshes()) {
    const std::string path = (std::filesystem::path(out_dir) / (name + ".obj")).string();
    sim::WriteObj(mesh, path, "autoscan Husky visual mesh '" + name + "' (autoscan mesh husky)");
    std::printf("wrote %s: %zu triangles\n", path.c_str(), mesh.triangles.size());
  }
  return 0;
}

}  // namespace autoscan::app

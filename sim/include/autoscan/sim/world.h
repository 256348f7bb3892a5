#pragma once
/// The static world in Bullet: terrain and objects as triangle-mesh collision shapes.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autoscan/sim/mesh.h"
#include "autoscan/sim/world_spec.h"

namespace autoscan::sim {

/// One static body of the world, with its surface in the world frame.
struct WorldBody {
  std::string name;  // "terrain" or the object's name
  SemanticClass semantic = SemanticClass::kGround;
  TriangleMesh mesh_W;  // surface in world frame [m]
  double friction = 1.0;
  bool is_terrain = false;
};

/// The simulated world: a Bullet dynamics world holding the static terrain and objects.
/// Robots are added to it by Vehicle. Not copyable; one per simulation.
class World {
 public:
  /// Builds the world: loads or generates the terrain, places each object (z relative to the
  /// terrain under it unless absolute). Throws InputError for unreadable meshes and objects
  /// off the terrain.
  explicit World(const WorldSpec& spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSpec& spec() const;
  /// Terrain first, then the objects in file order.
  const std::vector<WorldBody>& bodies() const;
  /// Terrain height [m] at (x, y), or nothing when (x, y) is off the terrain.
  std::optional<double> TerrainHeight(double x, double y) const;
  Bounds3 TerrainBounds() const;
  std::size_t TriangleCount() const;

  /// Fixed physics step [s] (1 / spec().physics.step_hz).
  double step() const;
  /// Simulated time [s] since construction.
  double time() const;
  /// Advances the physics by one fixed step.
  void Step();

 private:
  struct BulletState;         // the Bullet world and the static bodies' shapes
  friend struct WorldAccess;  // the simulator's own code reaches it (sim/src/bullet_world.h)
  std::unique_ptr<BulletState> bullet_;
};

}  // namespace autoscan::sim

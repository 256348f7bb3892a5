// `autoscan world check`: a world's summary, so that a wrong unit or a floating object shows.

#include <cstdio>
#include <map>
#include <memory>
#include <numbers>

#include "autoscan/sim/ground_truth.h"
#include "autoscan/sim/lidar.h"
#include "autoscan/sim/ray_caster.h"
#include "autoscan/sim/simulation.h"
#include "command.h"

namespace autoscan::app {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kFloatingWarning = 0.05;  // [m] a gap under an object worth a warning

const char* TerrainKind(sim::TerrainSpec::Kind k) {
  switch (k) {
    case sim::TerrainSpec::Kind::kPlane:
      return "plane";
    case sim::TerrainSpec::Kind::kHeightfield:
      return "heightfield";
    case sim::TerrainSpec::Kind::kHeightmap:
      return "heightmap";
    case sim::TerrainSpec::Kind::kMesh:
      return "mesh";
  }
  return "?";
}

void PrintBounds(const char* label, const sim::Bounds3& b, const std::string& note = "") {
  const Eigen::Vector3d s = b.Size();
  std::printf("%s x [%.2f, %.2f]  y [%.2f, %.2f]  z [%.2f, %.2f] m  (%.2f x %.2f x %.2f m)%s\n",
              label, b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z(), s.x(), s.y(),
              s.z(), note.c_str());
}

// How the LiDAR's rays meet each body (sim::RayCaster::BodyPaths), and a warning for the slow one.
std::string CastNote(const std::vector<std::string>& paths, std::size_t body) {
  return ", cast: " + paths[body];
}

void WarnIfSlow(const std::vector<std::string>& paths, std::size_t body, const std::string& name) {
  if (paths[body].find("bullet") == std::string::npos) return;
  std::printf(
      "  warning: %s is cast by Bullet's own ray test, several times slower than the caster's "
      "own paths; a static triangle mesh in the world frame avoids it\n",
      name.c_str());
}

void PrintTerrain(const sim::WorldSpec& spec, const sim::World& world,
                  const std::vector<std::string>& paths) {
  const sim::TriangleMesh& terrain = world.bodies().front().mesh_W;
  std::printf("terrain: %s", TerrainKind(spec.terrain.kind));
  if (spec.terrain.kind == sim::TerrainSpec::Kind::kMesh) {
    std::printf(" %s", spec.terrain.mesh_path.c_str());
  }
  if (spec.terrain.kind == sim::TerrainSpec::Kind::kHeightmap) {
    std::printf(" %s", spec.terrain.heightmap.file.c_str());
  }
  std::printf(", %zu triangles, friction %.2f%s\n", terrain.triangles.size(), spec.terrain.friction,
              CastNote(paths, 0).c_str());
  WarnIfSlow(paths, 0, "the terrain");
  PrintBounds("  extent", world.TerrainBounds());
  const sim::SlopeStats slope = sim::ComputeSlopeStats(terrain);
  std::printf("  slope: mean %.1f, p90 %.1f, max %.1f deg\n", slope.mean * kRadToDeg,
              slope.p90 * kRadToDeg, slope.max * kRadToDeg);
}

void PrintObjects(const sim::World& world, const std::vector<std::string>& paths) {
  const auto& bodies = world.bodies();
  std::map<std::string, int> by_class;
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    by_class[sim::SemanticClassName(bodies[i].semantic)]++;
  }
  std::printf("objects: %zu", bodies.size() - 1);
  const char* sep = " (";
  for (const auto& [name, count] : by_class) {
    std::printf("%s%s %d", sep, name.c_str(), count);
    sep = ", ";
  }
  std::printf("%s\n", bodies.size() > 1 ? ")" : "");
  for (std::size_t i = 1; i < bodies.size(); ++i) {
    const std::string label =
        "  " + bodies[i].name + " [" + sim::SemanticClassName(bodies[i].semantic) + "]";
    PrintBounds(label.c_str(), sim::ComputeBounds(bodies[i].mesh_W), CastNote(paths, i));
    WarnIfSlow(paths, i, bodies[i].name);
    const double gap = sim::FloatingGap(world, bodies[i].mesh_W);
    if (gap > kFloatingWarning) {
      std::printf(
          "  warning: %s stands up to %.3f m above the terrain at its base; lower its "
          "position z by at least that (rays pass under it, the robot could too)\n",
          bodies[i].name.c_str(), gap);
    }
  }
  std::printf("triangles: %zu in all\n", world.TriangleCount());
}

void PrintRegion(const sim::WorldSpec& spec, const sim::World& world) {
  const sim::RegionSpec& r = spec.region;
  if (r.kind == sim::RegionSpec::Kind::kDisc) {
    std::printf("region: disc centre (%.2f, %.2f) radius %.2f m, area %.1f m^2\n", r.center.x(),
                r.center.y(), r.radius, r.Area());
  } else {
    std::printf("region: polygon of %zu corners, area %.1f m^2\n", r.polygon.size(), r.Area());
  }
  const std::size_t drivable = sim::DrivableCells(world).size();
  std::printf(
      "drivable: %.1f m^2 of the region (%.0f %%): 0.25 m cells outside object footprints "
      "(what stands below 0.8 m above the terrain)\n",
      0.0625 * static_cast<double>(drivable),
      100.0 * 0.0625 * static_cast<double>(drivable) / r.Area());
}

void PrintSensorAndRobot(const sim::WorldSpec& spec, const sim::RobotModel& robot) {
  const sim::LidarSpec lidar = sim::SensorFor(spec);
  std::printf("sensor: %s (%s): %zu channels, %d columns at %.1f Hz, %.2f-%.0f m, %.0f rays/s\n",
              lidar.name.c_str(), lidar.source.c_str(), lidar.channels.size(),
              lidar.ColumnsPerRevolution(), lidar.rotation_hz, lidar.min_range, lidar.max_range,
              lidar.RaysPerSecond());
  const Eigen::Vector3d p_RL = sim::LidarMount(lidar, robot).translation();
  std::printf("robot: %s (%s), %zu links, %zu wheels, %.3f kg\n", robot.name.c_str(),
              spec.robot.urdf.c_str(), robot.links.size(), robot.WheelJoints().size(),
              robot.TotalMass());
  for (const std::string& w : robot.warnings) std::printf("  warning: %s\n", w.c_str());
  std::printf("  sensor mount: (%.3f, %.3f, %.3f) m in %s\n", p_RL.x(), p_RL.y(), p_RL.z(),
              robot.root_link.c_str());
}

void PrintSpawn(const sim::WorldSpec& spec, const sim::World& world, const sim::RobotModel& robot,
                bool settle) {
  const std::optional<double> ground = world.TerrainHeight(spec.robot.spawn.x, spec.robot.spawn.y);
  char height[64] = "none (off the terrain)";
  if (ground) std::snprintf(height, sizeof height, "%.3f m", *ground);
  std::printf("spawn: (%.2f, %.2f) yaw %.1f deg, terrain height %s\n", spec.robot.spawn.x,
              spec.robot.spawn.y, spec.robot.spawn.yaw * kRadToDeg, height);
  if (!settle) return;
  sim::Simulation simulation(spec, robot);
  const double seconds = simulation.Settle();
  const Eigen::Vector3d p = simulation.vehicle().state().X_WR.translation();
  std::printf("  settled in %.2f s at z = %.3f m (base %.3f m above the terrain)\n", seconds, p.z(),
              ground ? p.z() - *ground : 0.0);
}

struct CheckOptions {
  std::string world;
  bool no_spawn = false;  // skip spawning and settling the robot
};

int Check(const CheckOptions& o) {
  const sim::WorldSpec spec = sim::LoadWorldSpec(o.world);
  const sim::World world(spec);
  std::printf("world: %s (%s)\n", spec.name.c_str(), spec.file.c_str());
  if (!spec.description.empty()) std::printf("  %s\n", spec.description.c_str());
  const std::vector<std::string> paths = sim::RayCaster(world, 1).BodyPaths();
  PrintTerrain(spec, world, paths);
  PrintObjects(world, paths);
  PrintRegion(spec, world);
  const sim::RobotModel robot = sim::LoadRobotFor(spec);
  PrintSensorAndRobot(spec, robot);
  PrintSpawn(spec, world, robot, !o.no_spawn);
  std::printf("ok\n");
  return kExitDone;
}

}  // namespace

void AddWorldCommand(CLI::App& app, Commands& commands) {
  CLI::App* world = Subcommand(app, "world", "Inspect world files");
  NeedsSubcommand(*world);
  auto o = std::make_shared<CheckOptions>();
  CLI::App* check = Subcommand(
      *world, "check",
      "Validate a world and print its summary (extent, triangles, objects, region, spawn)");
  Required(*check, "world", o->world, "World YAML file");
  Flag(*check, "--no-spawn", o->no_spawn, "Skip spawning and settling the robot");
  commands.push_back({check, [o](Interrupts&) { return Check(*o); }});
  AddWorldImportCommand(*world, commands);
}

}  // namespace autoscan::app

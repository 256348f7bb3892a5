// Writes the world file of `autoscan world import` (imported_world.h).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "autoscan/core/pose.h"
#include "autoscan/core/version.h"
#include "autoscan/sim/heightmap.h"
#include "autoscan/sim/mesh.h"
#include "imported_world.h"

namespace autoscan::sim::detail {
namespace {

namespace fs = std::filesystem;
using Kind = ImportedBody::Kind;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kRegionMargin = 5.0;       // [m] around the objects, inside the terrain's edge
constexpr double kAddedPlaneMargin = 20.0;  // [m] a plane added under everything reaches past it

std::string Number(double v) {
  if (std::abs(v) < 5e-10) v = 0.0;  // no -0 and no round-off residue in a file people read
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string List(std::initializer_list<double> values) {
  std::string s = "[";
  for (double v : values) s += (s.size() > 1 ? ", " : "") + Number(v);
  return s + "]";
}

std::string Vec(const Eigen::Vector3d& v) { return List({v.x(), v.y(), v.z()}); }

// A YAML double-quoted string.
std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::string RpyDeg(const Eigen::Matrix3d& R) { return Vec(core::RpyFromRotation(R) * kRadToDeg); }

// A file reference as the world file should hold it: a model:// URI as written (its folder goes
// into model_path), anything else relative to the world file's folder.
std::string Reference(const ImportedBody& b, const fs::path& out_dir) {
  if (b.uri.rfind("model://", 0) == 0 || b.uri.rfind("package://", 0) == 0) return b.uri;
  return fs::path(b.file).lexically_relative(out_dir).string();
}

std::string MeshFields(const ImportedBody& b, const fs::path& out_dir) {
  std::string s = "file: " + Quote(Reference(b, out_dir));
  if (!b.node.empty()) s += ", node: " + Quote(b.node);
  if (b.scale != Eigen::Vector3d::Ones()) s += ", scale: " + Vec(b.scale);
  if (b.y_up) s += ", up: y";
  return s;
}

std::string Placement(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  std::string s = "position: " + Vec(p);
  if (!R.isIdentity(1e-12)) s += ", rpy_deg: " + RpyDeg(R);
  return s;
}

// One `objects:` entry; the world format's base point is the bottom of boxes, cylinders and
// spheres (their SDF frames are at their centres).
std::string ObjectLine(const ImportedBody& b, const fs::path& out_dir) {
  const Eigen::Matrix3d R = b.X_W.linear();
  auto base = [&](double half_height) {
    return Eigen::Vector3d(b.X_W * Eigen::Vector3d(0, 0, -half_height));
  };
  std::string type, fields;
  Eigen::Vector3d p = b.X_W.translation();
  switch (b.kind) {
    case Kind::kBox:
      type = "box";
      fields = "size: " + Vec(b.size);
      p = base(0.5 * b.size.z());
      break;
    case Kind::kCylinder:
      type = "cylinder";
      fields = "radius: " + Number(b.radius) + ", height: " + Number(b.length);
      p = base(0.5 * b.length);
      break;
    case Kind::kSphere:
      type = "sphere";
      fields = "radius: " + Number(b.radius);
      p = base(b.radius);
      break;
    default:
      type = "mesh";
      fields = MeshFields(b, out_dir);
      break;
  }
  return "  - {name: " + Quote(b.name) + ", type: " + type + ", class: " + b.semantic + ", " +
         fields + ", " + Placement(p, R) + ", absolute: true}\n";
}

struct Terrain {
  std::string yaml;  // the terrain: block
  std::string line;  // for the report
  Bounds3 extent;    // x-y extent where known (empty otherwise)
};

Terrain TerrainOf(const ImportedBody* t, const Bounds3& objects, const fs::path& out_dir) {
  Terrain out;
  const auto placed = [&](const Eigen::Vector3d& size) {
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.5, 0.5}) {
        out.extent.Extend(
            Eigen::Vector3d(t->X_W * Eigen::Vector3d(sx * size.x(), sy * size.y(), 0)));
      }
    }
  };
  if (t == nullptr) {
    const Eigen::Vector3d c = objects.Empty() ? Eigen::Vector3d::Zero()
                                              : Eigen::Vector3d(0.5 * (objects.min + objects.max));
    const Eigen::Vector3d size =
        objects.Size() + Eigen::Vector3d::Constant(2.0 * kAddedPlaneMargin);
    out.yaml = "  plane: {size: " + List({size.x(), size.y()}) +
               ", position: " + List({c.x(), c.y(), objects.Empty() ? 0.0 : objects.min.z()}) +
               "}\n";
    out.line = "a plane added under everything (the SDF has no ground plane or heightmap)";
    out.extent.Extend(Eigen::Vector3d(c - 0.5 * size));
    out.extent.Extend(Eigen::Vector3d(c + 0.5 * size));
    return out;
  }
  const std::string placement = Placement(t->X_W.translation(), t->X_W.linear());
  switch (t->kind) {
    case Kind::kPlane: {
      out.yaml = "  plane: {size: " + List({t->size.x(), t->size.y()}) + ", " + placement + "}\n";
      out.line = "plane " + Number(t->size.x()) + " x " + Number(t->size.y()) + " m from '" +
                 t->name + "'";
      placed(t->size);
      break;
    }
    case Kind::kHeightmap: {
      HeightmapSpec spec;
      spec.file = t->file;
      std::string ext = fs::path(t->file).extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      const bool image = ext == ".png" || ext == ".jpg" || ext == ".jpeg";
      // Gazebo stretches an image over <size> x and y, its grey levels over 0..<size> z.
      if (image) {
        spec.size = Eigen::Vector2d(t->size.x(), t->size.y());
        spec.height_range = Eigen::Vector2d(0.0, t->size.z());
      }
      spec.position = t->X_W.translation();
      const HeightGrid g = LoadHeightmap(spec);
      out.yaml = "  heightmap: {file: " + Quote(Reference(*t, out_dir)) +
                 (image ? ", size: " + List({t->size.x(), t->size.y()}) +
                              ", height_range: " + List({0.0, t->size.z()})
                        : std::string()) +
                 ", position: " + Vec(spec.position) + "}\n";
      out.line = "heightmap " + std::to_string(g.nx) + " x " + std::to_string(g.ny) +
                 " nodes from '" + t->name + "'";
      out.extent.Extend(Eigen::Vector3d(g.x0, g.y0, 0));
      out.extent.Extend(Eigen::Vector3d(g.x0 + (g.nx - 1) * g.dx, g.y0 + (g.ny - 1) * g.dy, 0));
      break;
    }
    default: {
      out.yaml = "  mesh: {" + MeshFields(*t, out_dir) + ", " + placement + "}\n";
      out.line = "mesh " + Reference(*t, out_dir) + " from '" + t->name + "'";
      MeshImportOptions o;
      o.scale = t->scale;
      o.up = t->y_up ? UpAxis::kY : UpAxis::kZ;
      if (!t->node.empty()) o.nodes = {t->node};
      TriangleMesh m = LoadMesh(t->file, o);
      TransformMesh(m, t->X_W);
      out.extent = ComputeBounds(m);
      break;
    }
  }
  return out;
}

const ImportedBody* ChooseTerrain(const std::vector<ImportedBody>& bodies) {
  const auto first = [&](auto pred) -> const ImportedBody* {
    const auto it = std::find_if(bodies.begin(), bodies.end(), pred);
    return it == bodies.end() ? nullptr : &*it;
  };
  if (const auto* h = first([](const ImportedBody& b) { return b.kind == Kind::kHeightmap; })) {
    return h;
  }
  if (const auto* m = first(
          [](const ImportedBody& b) { return b.kind == Kind::kMesh && b.semantic == "ground"; })) {
    return m;
  }
  return first([](const ImportedBody& b) { return b.kind == Kind::kPlane; });
}

const char* KindName(Kind k) {
  switch (k) {
    case Kind::kBox:
      return "box";
    case Kind::kCylinder:
      return "cylinder";
    case Kind::kSphere:
      return "sphere";
    case Kind::kPlane:
      return "plane";
    case Kind::kMesh:
      return "mesh";
    case Kind::kHeightmap:
      return "heightmap";
  }
  return "?";
}

// The area to scan: the objects' footprint and a margin, inside the terrain.
std::string Region(const Bounds3& objects, const Bounds3& terrain) {
  Eigen::Vector2d lo = terrain.min.head<2>().array() + kRegionMargin;
  Eigen::Vector2d hi = terrain.max.head<2>().array() - kRegionMargin;
  if (!objects.Empty()) {
    lo = lo.cwiseMax(objects.min.head<2>() - Eigen::Vector2d::Constant(kRegionMargin));
    hi = hi.cwiseMin(objects.max.head<2>() + Eigen::Vector2d::Constant(kRegionMargin));
  }
  if ((hi - lo).minCoeff() <= 1.0) {  // a small terrain: all of it
    lo = terrain.min.head<2>();
    hi = terrain.max.head<2>();
  }
  return "  polygon: [" + List({lo.x(), lo.y()}) + ", " + List({hi.x(), lo.y()}) + ", " +
         List({hi.x(), hi.y()}) + ", " + List({lo.x(), hi.y()}) + "]\n";
}

}  // namespace

void ComposeWorldFile(const ImportedWorld& world, const std::string& out, WorldImport& report) {
  const fs::path out_dir = fs::absolute(fs::path(out)).parent_path().lexically_normal();
  const ImportedBody* terrain = ChooseTerrain(world.bodies);
  std::string objects;
  Bounds3 footprint;
  for (const ImportedBody& b : world.bodies) {
    if (&b == terrain) continue;
    if (b.kind == Kind::kPlane || b.kind == Kind::kHeightmap) {
      report.skipped[std::string(KindName(b.kind)) + "s after the terrain's"]++;
      continue;
    }
    objects += ObjectLine(b, out_dir);
    footprint.Extend(b.X_W.translation());
    report.imported[KindName(b.kind)]++;
    report.by_class[b.semantic]++;
  }
  const Terrain t = TerrainOf(terrain, footprint, out_dir);
  report.terrain = t.line;
  std::ostringstream y;
  y << "# World file imported from " << fs::path(world.source).filename().string()
    << " by `autoscan world import` (" << core::VersionString() << ").\n"
    << "# Objects are the SDF's static collisions at their world poses; format: docs/worlds.md.\n";
  for (const auto& [what, n] : report.skipped) {
    if (n > 0) y << "# left out: " << n << " " << what << "\n";
  }
  y << "name: " << Quote(world.name.empty() ? fs::path(out).stem().string() : world.name) << "\n"
    << "description: " << Quote("imported from " + fs::path(world.source).filename().string())
    << "\n";
  if (!world.model_path.empty()) {
    y << "model_path: [";
    for (std::size_t i = 0; i < world.model_path.size(); ++i) {
      y << (i ? ", " : "")
        << Quote(fs::path(world.model_path[i]).lexically_relative(out_dir).string());
    }
    y << "]\n";
  }
  y << "terrain:\n" << t.yaml << "region:\n" << Region(footprint, t.extent);
  if (!objects.empty()) y << "objects:\n" << objects;
  report.yaml = y.str();
}

}  // namespace autoscan::sim::detail

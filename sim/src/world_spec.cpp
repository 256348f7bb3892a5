#include "autoscan/sim/world_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "autoscan/core/paths.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/lidar_spec.h"
#include "autoscan/sim/yaml_fields.h"
#include "resource_uri.h"

namespace autoscan::sim {
namespace {

namespace fs = std::filesystem;
using detail::Fields;

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Where a world file's references resolve: its folder, and for package:// and model:// URIs its
// model_path folders, then GAZEBO_MODEL_PATH's.
struct PathBase {
  std::string dir;
  std::vector<std::string> model_path;
};

std::string ResolvePath(const Fields& f, const std::string& key, const PathBase& at) {
  const std::string raw = f.RequiredString(key);
  const std::vector<fs::path> candidates = detail::ResourceCandidates(raw, at.dir, at.model_path);
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c)) return core::TidyPath(c);
  }
  if (detail::IsPackageUri(raw)) {
    std::string looked;
    for (const fs::path& c : candidates) looked += (looked.empty() ? "" : ", ") + c.string();
    f.Fail(key, " = '" + raw + "': file not found (looked for " + looked +
                    "); add the folder that holds the model or package to the world's "
                    "model_path: list or to GAZEBO_MODEL_PATH");
  }
  f.Fail(key, " = '" + raw + "': file not found at " +
                  candidates.front().lexically_normal().string() +
                  " (paths are relative to the world file's folder)");
}

// A list of folders, each relative to `base` unless absolute.
std::vector<std::string> ReadFolders(const Fields& f, const std::string& key,
                                     const std::string& base) {
  std::vector<std::string> folders;
  if (!f.Has(key)) return folders;
  const YAML::Node list = f.Child(key);
  if (!list.IsSequence()) f.Fail(key, ": must be a list of folders, e.g. [models]");
  for (const auto& item : list) {
    const fs::path p(item.as<std::string>());
    folders.push_back(core::TidyPath(p.is_absolute() ? p : fs::path(base) / p));
  }
  return folders;
}

PathBase ReadModelPath(const Fields& f, const std::string& base) {
  PathBase at{base, ReadFolders(f, "model_path", base)};
  for (const std::string& dir : detail::EnvironmentSearchPath("GAZEBO_MODEL_PATH")) {
    at.model_path.push_back(dir);
  }
  return at;
}

Eigen::Vector3d ReadRpy(const Fields& f) {
  const std::vector<double> rpy = f.Numbers("rpy_deg", 3, {0.0, 0.0, 0.0});
  Eigen::Vector3d out(rpy[0], rpy[1], rpy[2]);
  if (f.Has("yaw_deg")) {
    if (f.Has("rpy_deg")) f.Fail("yaw_deg", ": give either yaw_deg or rpy_deg, not both");
    out.z() = f.RequiredNumber("yaw_deg");
  }
  return out * kDegToRad;
}

// `scale`: one number for every axis, or [x, y, z].
Eigen::Vector3d ReadScale(const Fields& f) {
  if (!f.Has("scale")) return Eigen::Vector3d::Ones();
  if (!f.Child("scale").IsSequence()) {
    return Eigen::Vector3d::Constant(f.RequiredNumber("scale", core::Range::Positive()));
  }
  const std::vector<double> s = f.Numbers("scale", 3, {});
  if (!(std::min({s[0], s[1], s[2]}) > 0.0)) {
    f.Fail("scale", ": every axis must be > 0 (one number for all three, or [x, y, z])");
  }
  return {s[0], s[1], s[2]};
}

// `node`: one node name of the mesh file, or a list of them.
std::vector<std::string> ReadNodes(const Fields& f) {
  if (!f.Has("node")) return {};
  const YAML::Node n = f.Child("node");
  std::vector<std::string> names;
  if (n.IsScalar()) {
    names.push_back(n.as<std::string>());
  } else if (n.IsSequence() && n.size() > 0) {
    for (const auto& item : n) {
      if (!item.IsScalar()) f.Fail("node", ": must be a node name or a list of node names");
      names.push_back(item.as<std::string>());
    }
  } else {
    f.Fail("node", ": must be a node name or a list of node names of the mesh file");
  }
  return names;
}

MeshImportOptions ReadImport(const Fields& f) {
  MeshImportOptions o;
  o.scale = ReadScale(f);
  o.nodes = ReadNodes(f);
  const std::string up = f.String("up", "z");
  if (up == "z") {
    o.up = UpAxis::kZ;
  } else if (up == "y") {
    o.up = UpAxis::kY;
  } else {
    f.Fail("up", " = '" + up + "': must be z or y (the mesh file's up axis)");
  }
  return o;
}

// The terrain's `position: [x, y, z]` [m] and `rpy_deg: [roll, pitch, yaw]`.
void ReadPlacement(const Fields& f, TerrainSpec& t) {
  const std::vector<double> pos = f.Numbers("position", 3, {0.0, 0.0, 0.0});
  t.position = {pos[0], pos[1], pos[2]};
  const std::vector<double> rpy = f.Numbers("rpy_deg", 3, {0.0, 0.0, 0.0});
  t.rpy = Eigen::Vector3d(rpy[0], rpy[1], rpy[2]) * kDegToRad;
}

HeightmapSpec ReadHeightmap(const Fields& f, const PathBase& base) {
  HeightmapSpec h;
  h.file = ResolvePath(f, "file", base);
  if (f.Has("size")) {
    const std::vector<double> size = f.Numbers("size", 2, {});
    if (size[0] <= 0 || size[1] <= 0) f.Fail("size", ": both sizes must be > 0");
    h.size = Eigen::Vector2d(size[0], size[1]);
  }
  if (f.Has("height_range")) {
    const std::vector<double> range = f.Numbers("height_range", 2, {});
    if (!(range[1] > range[0])) {
      f.Fail("height_range",
             ": must be [low, high] with high > low (the heights of black and "
             "white) [m]");
    }
    h.height_range = Eigen::Vector2d(range[0], range[1]);
  }
  const std::vector<double> pos = f.Numbers("position", 3, {0.0, 0.0, 0.0});
  h.position = {pos[0], pos[1], pos[2]};
  return h;
}

// A list of at least three finite [x, y] corners enclosing some area.
std::vector<Eigen::Vector2d> ReadPolygon(const Fields& f, const std::string& key) {
  const YAML::Node list = f.Child(key);
  if (!list.IsSequence() || list.size() < 3) {
    f.Fail(key, ": must be a list of at least 3 [x, y] corners");
  }
  std::vector<Eigen::Vector2d> polygon;
  for (const auto& corner : list) {
    const std::string at = detail::LocateNode(corner, f.file()) + ": " + f.where() + "." + key;
    if (!corner.IsSequence() || corner.size() != 2)
      throw InputError(at + ": each corner is [x, y]");
    const double x = corner[0].as<double>();
    const double y = corner[1].as<double>();
    if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(at + ": corners must be finite");
    polygon.emplace_back(x, y);
  }
  if (PolygonArea(polygon) <= 0.0) {
    f.Fail(key, ": encloses no area (corners repeat or lie on a line)");
  }
  return polygon;
}

FrictionZone ReadFrictionZone(const YAML::Node& node, const std::string& file, std::size_t index) {
  const Fields f(node, file, "terrain.zones[" + std::to_string(index) + "]",
                 {"name", "polygon", "material", "friction"});
  if (f.Has("material") == f.Has("friction")) {
    f.Fail("", ": give exactly one of material (a name: mud, gravel, ...) or friction (a number)");
  }
  FrictionZone z;
  if (f.Has("friction")) {
    z.friction = f.RequiredNumber("friction", core::Range::NonNegative());
    z.name = "zone " + std::to_string(index);
  } else {
    const std::string material = f.RequiredString("material");
    std::vector<std::string> names;
    for (const GroundMaterial& m : GroundMaterials()) {
      if (material == m.name) z.friction = m.friction;
      names.emplace_back(m.name);
    }
    if (std::find(names.begin(), names.end(), material) == names.end()) {
      const std::string guess = core::DidYouMean(material, names);
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      f.Fail("material", " = '" + material + "': unknown material" +
                             (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                             " (one of " + list + ", or give friction: a number)");
    }
    z.name = material;
  }
  z.name = f.String("name", z.name);
  z.polygon = ReadPolygon(f, "polygon");
  return z;
}

std::vector<FrictionZone> ReadFrictionZones(const Fields& f) {
  std::vector<FrictionZone> zones;
  if (!f.Has("zones")) return zones;
  const YAML::Node list = f.Child("zones");
  if (!list.IsSequence()) {
    f.Fail("zones", ": must be a list of {polygon: [[x, y], ...], material: NAME or friction: N}");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    zones.push_back(ReadFrictionZone(list[i], f.file(), i));
  }
  return zones;
}

TerrainSpec ReadTerrain(const YAML::Node& node, const std::string& file, const PathBase& base) {
  const Fields f(node, file, "terrain",
                 {"plane", "heightfield", "heightmap", "mesh", "friction", "zones"});
  TerrainSpec t;
  t.friction = f.Number("friction", 1.0, core::Range::NonNegative());
  t.zones = ReadFrictionZones(f);
  const int kinds = f.Has("plane") + f.Has("heightfield") + f.Has("heightmap") + f.Has("mesh");
  if (kinds != 1) {
    f.Fail("", ": give exactly one of plane, heightfield, heightmap or mesh (found " +
                   std::to_string(kinds) + ")");
  }
  if (f.Has("plane")) {
    const Fields p(f.Child("plane"), file, "terrain.plane", {"size", "position", "rpy_deg"});
    const std::vector<double> size = p.Numbers("size", 2, {100.0, 100.0});
    if (size[0] <= 0 || size[1] <= 0) p.Fail("size", ": both sizes must be > 0");
    t.kind = TerrainSpec::Kind::kPlane;
    t.plane_size = {size[0], size[1]};
    ReadPlacement(p, t);
  } else if (f.Has("heightfield")) {
    // The table's fields by their keys, but for the size, given as one pair [x, y].
    std::vector<std::string> keys = {"size"};
    for (const std::string& k : HeightfieldParamTable().Keys()) {
      if (k != "size_x" && k != "size_y") keys.push_back(k);
    }
    const Fields h(f.Child("heightfield"), file, "terrain.heightfield", keys);
    t.kind = TerrainSpec::Kind::kHeightfield;
    HeightfieldParams& hp = t.heightfield;
    const std::vector<double> size = h.Numbers("size", 2, {hp.size_x, hp.size_y});
    if (size[0] <= 0 || size[1] <= 0) h.Fail("size", ": both sizes must be > 0");
    hp.size_x = size[0];
    hp.size_y = size[1];
    ReadTableFields(h, HeightfieldParamTable(), hp);
    try {
      hp.Validate();
    } catch (const InputError& e) {
      h.Fail("", std::string(": ") + e.what());
    }
  } else if (f.Has("heightmap")) {
    t.kind = TerrainSpec::Kind::kHeightmap;
    t.heightmap = ReadHeightmap(Fields(f.Child("heightmap"), file, "terrain.heightmap",
                                       {"file", "size", "height_range", "position"}),
                                base);
  } else {
    const Fields m(f.Child("mesh"), file, "terrain.mesh",
                   {"file", "node", "scale", "up", "position", "rpy_deg"});
    t.kind = TerrainSpec::Kind::kMesh;
    t.mesh_path = ResolvePath(m, "file", base);
    t.mesh_import = ReadImport(m);
    ReadPlacement(m, t);
  }
  return t;
}

SemanticClass ParseClass(const Fields& f, SemanticClass fallback) {
  if (!f.Has("class")) return fallback;
  const std::string name = f.RequiredString("class");
  const auto& names = SemanticClassNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<SemanticClass>(i);
  }
  const std::string guess = core::DidYouMean(name, names);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  f.Fail("class", " = '" + name + "': unknown class" +
                      (guess.empty() ? "" : "; did you mean '" + guess + "'?") + " (one of " +
                      list + ")");
}

ObjectSpec ReadObject(const YAML::Node& node, const std::string& file, const PathBase& base,
                      std::size_t index) {
  const std::string where = "objects[" + std::to_string(index) + "]";
  if (!node.IsMap() || !node["type"]) {
    throw InputError(detail::LocateNode(node, file) + ": " + where +
                     " needs a type: box, cylinder, sphere, tree, wall, ramp or mesh");
  }
  const std::string type = node["type"].as<std::string>("");
  std::vector<std::string> allowed = {"name",    "type",    "class",    "position",
                                      "rpy_deg", "yaw_deg", "absolute", "friction"};
  ObjectSpec o;
  SemanticClass default_class = SemanticClass::kOther;
  if (type == "box") {
    o.type = ObjectSpec::Type::kBox;
    allowed.push_back("size");
    default_class = SemanticClass::kBuilding;
  } else if (type == "cylinder") {
    o.type = ObjectSpec::Type::kCylinder;
    allowed.insert(allowed.end(), {"radius", "height"});
    default_class = SemanticClass::kPole;
  } else if (type == "sphere") {
    o.type = ObjectSpec::Type::kSphere;
    allowed.push_back("radius");
    default_class = SemanticClass::kRock;
  } else if (type == "tree") {
    o.type = ObjectSpec::Type::kTree;
    allowed.insert(allowed.end(), {"height", "crown_radius", "trunk_radius"});
    default_class = SemanticClass::kVegetation;
  } else if (type == "wall") {
    o.type = ObjectSpec::Type::kWall;
    allowed.insert(allowed.end(), {"length", "height", "thickness"});
    default_class = SemanticClass::kWall;
  } else if (type == "ramp") {
    o.type = ObjectSpec::Type::kRamp;
    allowed.insert(allowed.end(), {"length", "width", "slope_deg", "top_length"});
    default_class = SemanticClass::kGround;
  } else if (type == "mesh") {
    o.type = ObjectSpec::Type::kMesh;
    allowed.insert(allowed.end(), {"file", "node", "scale", "up"});
  } else {
    const std::string guess =
        core::DidYouMean(type, {"box", "cylinder", "sphere", "tree", "wall", "ramp", "mesh"});
    throw InputError(detail::LocateNode(node["type"], file) + ": " + where + ".type = '" + type +
                     "': unknown object type" +
                     (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                     " (box, cylinder, sphere, tree, wall, ramp or mesh)");
  }
  const Fields f(node, file, where, allowed);
  o.name = f.String("name", type + "_" + std::to_string(index));
  o.semantic = ParseClass(f, default_class);
  const std::vector<double> pos = f.Numbers("position", 3, {0.0, 0.0, 0.0});
  o.position = {pos[0], pos[1], pos[2]};
  o.rpy = ReadRpy(f);
  o.absolute_z = f.Bool("absolute", false);
  o.friction = f.Number("friction", 1.0, core::Range::NonNegative());
  switch (o.type) {
    case ObjectSpec::Type::kBox: {
      const std::vector<double> size = f.Numbers("size", 3, {1.0, 1.0, 1.0});
      if (size[0] <= 0 || size[1] <= 0 || size[2] <= 0) f.Fail("size", ": every size must be > 0");
      o.size = {size[0], size[1], size[2]};
      break;
    }
    case ObjectSpec::Type::kCylinder:
      o.radius = f.Number("radius", 0.5, core::Range::Positive());
      o.height = f.Number("height", 2.0, core::Range::Positive());
      break;
    case ObjectSpec::Type::kSphere:
      o.radius = f.Number("radius", 0.5, core::Range::Positive());
      break;
    case ObjectSpec::Type::kTree:
      o.height = f.Number("height", 6.0, core::Range::Positive());
      o.radius = f.Number("crown_radius", 2.0, core::Range::Positive());
      o.trunk_radius = f.Number("trunk_radius", 0.15, core::Range::Positive());
      if (o.trunk_radius >= o.radius) f.Fail("trunk_radius", ": must be smaller than crown_radius");
      break;
    case ObjectSpec::Type::kWall:
      o.length = f.Number("length", 5.0, core::Range::Positive());
      o.height = f.Number("height", 2.0, core::Range::Positive());
      o.thickness = f.Number("thickness", 0.3, core::Range::Positive());
      break;
    case ObjectSpec::Type::kRamp:
      o.length = f.Number("length", 5.0, core::Range::Positive());
      o.width = f.Number("width", 3.0, core::Range::Positive());
      o.slope = f.Number("slope_deg", 10.0, core::Range::OpenClosed(0.0, 80.0)) * kDegToRad;
      o.top_length = f.Number("top_length", 2.0, core::Range::NonNegative());
      break;
    case ObjectSpec::Type::kMesh:
      o.mesh_path = ResolvePath(f, "file", base);
      o.mesh_import = ReadImport(f);
      break;
  }
  return o;
}

VehicleParams ReadDrive(const YAML::Node& node, const std::string& file) {
  VehicleParams p;
  if (!node) return p;
  const Fields f(node, file, "robot.drive", VehicleParamTable().Keys());
  ReadTableFields(f, VehicleParamTable(), p);
  return p;
}

RobotSpec ReadRobot(const YAML::Node& node, const std::string& file, const PathBase& at) {
  const std::string& base = at.dir;
  RobotSpec r;
  // The default robot: beside the world's folder (worlds/ and robots/ are siblings in the
  // source tree and in an installed share folder), else in the data folder.
  const fs::path sibling = fs::path(base) / "../robots/husky/husky.urdf";
  r.urdf = fs::is_regular_file(sibling)
               ? core::TidyPath(sibling)
               : (fs::path(DataDir()) / "robots/husky/husky.urdf").string();
  if (!node) return r;
  const Fields f(node, file, "robot", {"urdf", "package_path", "spawn", "drive"});
  if (f.Has("urdf")) r.urdf = ResolvePath(f, "urdf", at);
  r.package_path = ReadFolders(f, "package_path", base);
  if (f.Has("spawn")) {
    const Fields s(f.Child("spawn"), file, "robot.spawn", {"x", "y", "yaw_deg"});
    r.spawn.x = s.Number("x", 0.0);
    r.spawn.y = s.Number("y", 0.0);
    r.spawn.yaw = s.Number("yaw_deg", 0.0, core::Range::Closed(-360.0, 360.0)) * kDegToRad;
  }
  r.drive = ReadDrive(f.Child("drive"), file);
  return r;
}

RegionSpec ReadRegion(const YAML::Node& node, const std::string& file) {
  RegionSpec r;
  if (!node) return r;
  const Fields f(node, file, "region", {"disc", "polygon"});
  if (f.Has("disc") == f.Has("polygon")) f.Fail("", ": give exactly one of disc or polygon");
  if (f.Has("disc")) {
    const Fields d(f.Child("disc"), file, "region.disc", {"center", "radius"});
    const std::vector<double> c = d.Numbers("center", 2, {0.0, 0.0});
    r.kind = RegionSpec::Kind::kDisc;
    r.center = {c[0], c[1]};
    r.radius = d.RequiredNumber("radius", core::Range::Positive());
    return r;
  }
  r.kind = RegionSpec::Kind::kPolygon;
  r.polygon = ReadPolygon(f, "polygon");
  return r;
}

}  // namespace

const std::vector<std::string>& SemanticClassNames() {
  static const std::vector<std::string> names = {"ground",  "building", "wall", "vegetation",
                                                 "vehicle", "rock",     "pole", "other"};
  return names;
}

const char* SemanticClassName(SemanticClass c) {
  return SemanticClassNames()[static_cast<std::size_t>(c)].c_str();
}

double PolygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

double RegionSpec::Area() const {
  if (kind == Kind::kDisc) return std::numbers::pi * radius * radius;
  return PolygonArea(polygon);
}

bool RegionSpec::Contains(const Eigen::Vector2d& p) const {
  if (kind == Kind::kDisc) return (p - center).squaredNorm() <= radius * radius;
  return PolygonContains(polygon, p);
}

const std::vector<GroundMaterial>& GroundMaterials() {
  // Peak tyre-road adhesion coefficients from J. Y. Wong, Theory of Ground Vehicles (Wiley), the
  // table of average coefficients of road adhesion in Ch. 1; wet grass is ours.
  static const std::vector<GroundMaterial> materials = {
      {"dry-asphalt", 0.85, "Wong, asphalt and concrete (dry): 0.8-0.9"},
      {"wet-asphalt", 0.6, "Wong, asphalt (wet): 0.5-0.7"},
      {"gravel", 0.6, "Wong, gravel: 0.6"},
      {"dry-earth", 0.68, "Wong, earth road (dry): 0.68"},
      {"mud", 0.55, "Wong, earth road (wet): 0.55; a soft mud that sinks is not modelled"},
      {"wet-grass", 0.35,
       "ours: no published figure found; between packed snow and wet earth, an assumption"},
      {"packed-snow", 0.2, "Wong, snow (hard-packed): 0.2"},
      {"ice", 0.1, "Wong, ice: 0.1"},
  };
  return materials;
}

static WorldSpec LoadWorldSpecUnguarded(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".world" || ext == ".sdf") {
    throw InputError(path +
                     ": a Gazebo world (SDF), not an autoscan world file; convert it with "
                     "autoscan world import " +
                     path + " --out " + fs::path(path).stem().string() + ".yaml");
  }
  const YAML::Node root = detail::LoadYamlFile(path);
  const std::string base = fs::path(path).parent_path().string();
  const Fields f(root, path, "world",
                 {"name", "description", "model_path", "terrain", "objects", "robot", "sensor",
                  "region", "physics", "camera"});
  const PathBase files = ReadModelPath(f, base);
  WorldSpec w;
  w.file = path;
  w.name = f.String("name", fs::path(path).stem().string());
  w.description = f.String("description", "");
  if (!f.Has("terrain"))
    f.Fail("terrain",
           " is missing: add terrain: {plane: {size: [100, 100]}} or a heightfield or mesh");
  w.terrain = ReadTerrain(f.Child("terrain"), path, files);
  if (f.Has("objects")) {
    const YAML::Node list = f.Child("objects");
    if (!list.IsSequence()) f.Fail("objects", ": must be a list of objects");
    for (std::size_t i = 0; i < list.size(); ++i)
      w.objects.push_back(ReadObject(list[i], path, files, i));
  }
  w.robot = ReadRobot(f.Child("robot"), path, files);
  // The sensor spec file, resolved now so that a bad name fails here with its line.
  try {
    w.sensor = ResolveLidarSpec(f.String("sensor", w.sensor), base);
  } catch (const InputError& e) {
    f.Fail("sensor", std::string(": ") + e.what());
  }
  if (!fs::is_regular_file(w.sensor)) f.Fail("sensor", ": file not found at " + w.sensor);
  w.region = ReadRegion(f.Child("region"), path);
  if (f.Has("camera")) {
    const Fields c(f.Child("camera"), path, "camera", {"position", "target"});
    const std::vector<double> eye = c.Numbers("position", 3, {-20.0, -20.0, 15.0});
    const std::vector<double> at = c.Numbers("target", 3, {0.0, 0.0, 0.0});
    w.camera = {true, {eye[0], eye[1], eye[2]}, {at[0], at[1], at[2]}};
    if ((w.camera.position - w.camera.target).norm() < 1e-6)
      c.Fail("target", ": must differ from position");
  }
  if (f.Has("physics")) {
    const Fields p(f.Child("physics"), path, "physics", {"step_hz", "gravity"});
    w.physics.step_hz = p.Number("step_hz", w.physics.step_hz, core::Range::Closed(30.0, 10000.0));
    w.physics.gravity = p.Number("gravity", w.physics.gravity, core::Range::Closed(0.0, 100.0));
  }
  return w;
}

WorldSpec LoadWorldSpec(const std::string& path) {
  return detail::ReadingYaml(path, [&] { return LoadWorldSpecUnguarded(path); });
}

}  // namespace autoscan::sim

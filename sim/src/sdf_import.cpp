// Gazebo worlds (SDF, through libsdformat) into the plain data of an autoscan world file; the
// file itself is written by world_writer.cpp.

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sdf/sdf.hh>
#include <set>

#include "autoscan/core/pose.h"
#include "autoscan/sim/errors.h"
#include "autoscan/sim/world_import.h"
#include "console_capture.h"
#include "imported_world.h"
#include "resource_uri.h"

namespace autoscan::sim {
namespace {

namespace fs = std::filesystem;
using detail::ImportedBody;
using detail::ImportedWorld;

Eigen::Isometry3d ToEigen(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const auto& q = p.Rot();
  X.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
  return X;
}

Eigen::Vector3d ToEigen(const ignition::math::Vector3d& v) { return {v.X(), v.Y(), v.Z()}; }

template <class T>
Eigen::Isometry3d Resolved(const T& element) {
  ignition::math::Pose3d p;
  element.SemanticPose().Resolve(p);  // relative to its parent: world, model or link
  return ToEigen(p);
}

// Where this import's model:// files resolve, and which of those folders it used.
struct Resolver {
  std::vector<std::string> search;
  std::set<std::string> used;

  // The file `uri` names, as written in `sdf_file`; fails naming both.
  std::string Find(const std::string& uri, const std::string& sdf_file) {
    const std::string base = fs::path(sdf_file).parent_path().string();
    for (const fs::path& c : detail::ResourceCandidates(uri, base, search)) {
      if (!fs::is_regular_file(c)) continue;
      for (const std::string& dir : search) {
        if (detail::IsPackageUri(uri) && c.lexically_normal().string().rfind(dir, 0) == 0) {
          used.insert(dir);
          break;
        }
      }
      return fs::absolute(c).lexically_normal().string();
    }
    throw InputError(sdf_file + ": '" + uri +
                     "' not found; give the folder that holds its model with --model-path DIR "
                     "(or add it to GAZEBO_MODEL_PATH)");
  }
};

// A Collada file's own up axis: Gazebo honours <up_axis>, so the import does too.
bool ColladaIsYUp(const std::string& path) {
  if (fs::path(path).extension() != ".dae") return false;
  std::ifstream in(path);
  std::string head(8192, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  return head.find("<up_axis>Y_UP</up_axis>") != std::string::npos;
}

class Walker {
 public:
  Walker(const WorldImportOptions& options, Resolver& resolver, WorldImport& report)
      : options_(options), resolver_(resolver), report_(report) {}

  void Model(const sdf::Model& m, const Eigen::Isometry3d& X_WM, std::vector<std::string> names,
             bool parent_static) {
    names.insert(names.begin(), m.Name());
    const bool is_static = parent_static || m.Static();
    if (!is_static) {
      report_.skipped["non-static models (the world holds static bodies only)"]++;
      return;
    }
    const bool several =
        m.LinkCount() > 1 || (m.LinkCount() == 1 && m.LinkByIndex(0)->CollisionCount() > 1);
    for (uint64_t l = 0; l < m.LinkCount(); ++l) Link(*m.LinkByIndex(l), X_WM, names, several);
    for (uint64_t n = 0; n < m.ModelCount(); ++n) {
      const sdf::Model& nested = *m.ModelByIndex(n);
      Model(nested, X_WM * Resolved(nested), names, is_static);
    }
  }

  ImportedWorld world;

 private:
  void Link(const sdf::Link& link, const Eigen::Isometry3d& X_WM,
            const std::vector<std::string>& names, bool several) {
    if (link.CollisionCount() == 0 && link.VisualCount() > 0) {
      report_.skipped["links with visuals but no collision"]++;
    }
    report_.skipped["lights"] += static_cast<int>(link.LightCount());
    report_.skipped["sensors"] += static_cast<int>(link.SensorCount());
    const Eigen::Isometry3d X_WL = X_WM * Resolved(link);
    // Bodies are named by their model, outermost first; by link and collision too where the
    // model has more than one.
    std::string scoped;
    for (auto it = names.rbegin(); it != names.rend(); ++it) {
      if (!scoped.empty()) scoped.append("/");
      scoped.append(*it);
    }
    for (uint64_t c = 0; c < link.CollisionCount(); ++c) {
      const sdf::Collision& col = *link.CollisionByIndex(c);
      ImportedBody b;
      b.name = scoped;
      if (several) b.name.append("/").append(link.Name()).append("/").append(col.Name());
      b.semantic = ClassifyModel(options_.classes, names);
      b.X_W = X_WL * Resolved(col);
      if (!Geometry(*col.Geom(), col.Element(), b)) continue;
      // A model included under a name of its own: its mesh's URI still names what it is.
      if (b.semantic == "other" && !b.uri.empty())
        b.semantic = ClassifyModel(options_.classes, {b.uri});
      world.bodies.push_back(std::move(b));
    }
  }

  bool Geometry(const sdf::Geometry& g, const sdf::ElementPtr& element, ImportedBody& b) {
    const std::string file = element ? element->FilePath() : std::string();
    switch (g.Type()) {
      case sdf::GeometryType::BOX:
        b.kind = ImportedBody::Kind::kBox;
        b.size = ToEigen(g.BoxShape()->Size());
        return true;
      case sdf::GeometryType::CYLINDER:
        b.kind = ImportedBody::Kind::kCylinder;
        b.radius = g.CylinderShape()->Radius();
        b.length = g.CylinderShape()->Length();
        return true;
      case sdf::GeometryType::SPHERE:
        b.kind = ImportedBody::Kind::kSphere;
        b.radius = g.SphereShape()->Radius();
        return true;
      case sdf::GeometryType::PLANE: {
        b.kind = ImportedBody::Kind::kPlane;
        const sdf::Plane& p = *g.PlaneShape();
        b.size = {p.Size().X(), p.Size().Y(), 0.0};
        // The plane's own normal turns its z axis.
        b.X_W = b.X_W * Eigen::Isometry3d(Eigen::Quaterniond::FromTwoVectors(
                            Eigen::Vector3d::UnitZ(), ToEigen(p.Normal()).normalized()));
        return true;
      }
      case sdf::GeometryType::MESH: {
        const sdf::Mesh& m = *g.MeshShape();
        b.kind = ImportedBody::Kind::kMesh;
        b.uri = m.Uri();
        b.file = resolver_.Find(m.Uri(), m.FilePath().empty() ? file : m.FilePath());
        b.scale = ToEigen(m.Scale());
        b.y_up = ColladaIsYUp(b.file);
        if (!m.Submesh().empty()) {
          b.node = m.Submesh();
          if (m.CenterSubmesh()) report_.skipped["submeshes to centre (placed as in the file)"]++;
        }
        return true;
      }
      case sdf::GeometryType::HEIGHTMAP: {
        const sdf::Heightmap& h = *g.HeightmapShape();
        b.kind = ImportedBody::Kind::kHeightmap;
        b.uri = h.Uri();
        b.file = resolver_.Find(h.Uri(), h.FilePath().empty() ? file : h.FilePath());
        b.size = ToEigen(h.Size());
        b.X_W = b.X_W * Eigen::Translation3d(ToEigen(h.Position()));
        return true;
      }
      default:
        report_.skipped["collisions of other shapes (capsule, ellipsoid, polyline)"]++;
        return false;
    }
  }

  const WorldImportOptions& options_;
  Resolver& resolver_;
  WorldImport& report_;
};

// Model poses of the world's <state> block (a saved Gazebo world), by model name.
std::map<std::string, Eigen::Isometry3d> StatePoses(const sdf::World& w) {
  std::map<std::string, Eigen::Isometry3d> poses;
  const sdf::ElementPtr world = w.Element();
  if (!world || !world->HasElement("state")) return poses;
  const sdf::ElementPtr state = world->GetElement("state");
  for (sdf::ElementPtr m = state->HasElement("model") ? state->GetElement("model") : nullptr; m;
       m = m->GetNextElement("model")) {
    if (m->HasElement("pose")) {
      poses[m->Get<std::string>("name")] = ToEigen(m->Get<ignition::math::Pose3d>("pose"));
    }
  }
  return poses;
}

int CountElements(const sdf::ElementPtr& e, const std::string& name) {
  int n = 0;
  for (sdf::ElementPtr c = e ? e->GetFirstElement() : nullptr; c; c = c->GetNextElement()) {
    n += (c->GetName() == name) + CountElements(c, name);
  }
  return n;
}

// Fails on what libsdformat refuses; lists includes it could not find as skipped.
void CheckErrors(const sdf::Errors& errors, const std::string& path, WorldImport& report) {
  for (const sdf::Error& e : errors) {
    switch (e.Code()) {
      case sdf::ErrorCode::URI_LOOKUP:
      case sdf::ErrorCode::FILE_READ:
        if (e.FilePath() && *e.FilePath() != path) break;
        report.skipped["includes not found (give their folder with --model-path)"]++;
        continue;
      case sdf::ErrorCode::ELEMENT_DEPRECATED:
      case sdf::ErrorCode::ATTRIBUTE_DEPRECATED:
      case sdf::ErrorCode::VERSION_DEPRECATED:
      case sdf::ErrorCode::LINK_INERTIA_INVALID:
        continue;
      default:
        break;
    }
    std::string where = e.FilePath().value_or(path);
    if (e.LineNumber()) where.append(":").append(std::to_string(*e.LineNumber()));
    std::string message = e.Message();
    while (!message.empty() && (message.back() == '\n' || message.back() == '.')) {
      message.pop_back();
    }
    throw InputError(where + ": " + message + " (libsdformat)");
  }
}

}  // namespace

WorldImport ImportSdfWorld(const std::string& path, const WorldImportOptions& options) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": SDF file not found");
  sdf::Console::Instance()->SetQuiet(true);
  Resolver resolver;
  for (const std::string& dir : options.model_path) {
    resolver.search.push_back(fs::absolute(dir).lexically_normal().string());
  }
  for (const std::string& dir : detail::EnvironmentSearchPath("GAZEBO_MODEL_PATH")) {
    resolver.search.push_back(fs::absolute(dir).lexically_normal().string());
  }
  sdf::ParserConfig config;
  config.SetFindCallback([&](const std::string& uri) {
    for (const fs::path& c : detail::ResourceCandidates(uri, ".", resolver.search)) {
      if (fs::exists(c)) return fs::absolute(c).lexically_normal().string();
    }
    return std::string();
  });
  sdf::Root root;
  WorldImport report;
  sdf::Errors errors;
  {
    const detail::ConsoleCapture quiet;  // libsdformat tries urdfdom on what it cannot read
    errors = root.Load(path, config);
  }
  CheckErrors(errors, path, report);
  if (root.WorldCount() == 0) {
    throw InputError(path + ": holds no <world>; world import takes a Gazebo world file");
  }
  const sdf::World& w = *root.WorldByIndex(0);
  Walker walker(options, resolver, report);
  walker.world.name = w.Name();
  walker.world.source = path;
  const auto state = StatePoses(w);
  for (uint64_t i = 0; i < w.ModelCount(); ++i) {
    const sdf::Model& m = *w.ModelByIndex(i);
    const auto it = state.find(m.Name());
    walker.Model(m, it != state.end() ? it->second : Resolved(m), {}, false);
  }
  report.skipped["actors"] += static_cast<int>(w.ActorCount());
  report.skipped["lights"] += static_cast<int>(w.LightCount());
  report.skipped["plugins"] += CountElements(w.Element(), "plugin");
  if (root.WorldCount() > 1) report.skipped["worlds after the first"] += root.WorldCount() - 1;
  walker.world.model_path.assign(resolver.used.begin(), resolver.used.end());
  detail::ComposeWorldFile(walker.world, options.out, report);
  return report;
}

}  // namespace autoscan::sim

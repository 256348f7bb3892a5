#include "autoscan/trial/scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "autoscan/render/colormap.h"
#include "autoscan/render/render_errors.h"
#include "autoscan/sim/errors.h"

namespace autoscan::trial {
namespace {

render::MeshItem ToItem(const sim::TriangleMesh& mesh, const Eigen::Vector3f& rgb,
                        const Eigen::Isometry3d& X_WM) {
  render::MeshItem item;
  item.vertices.reserve(mesh.vertices.size());
  for (const Eigen::Vector3d& v : mesh.vertices) item.vertices.push_back(v.cast<float>());
  item.triangles = mesh.triangles;
  item.rgb = rgb;
  item.X_WM = X_WM.cast<float>();
  return item;
}

// A drawable mesh for a URDF visual: its loaded mesh, or the primitive.
std::optional<sim::TriangleMesh> VisualMesh(const sim::Geometry& g) {
  switch (g.type) {
    case sim::Geometry::Type::kMesh:
      return g.mesh;
    case sim::Geometry::Type::kBox:
      return sim::MakeBox(g.size);
    case sim::Geometry::Type::kCylinder:
      return sim::MakeCylinder(g.radius, g.length, 24);
    case sim::Geometry::Type::kSphere:
      return sim::MakeCylinder(g.radius, 2 * g.radius, 16);  // a drum is close enough to draw
  }
  return std::nullopt;
}

}  // namespace

Eigen::Vector3f ClassColor(sim::SemanticClass c) {
  switch (c) {
    case sim::SemanticClass::kGround:
      return {0.46f, 0.56f, 0.34f};
    case sim::SemanticClass::kBuilding:
      return {0.80f, 0.74f, 0.66f};
    case sim::SemanticClass::kWall:
      return {0.62f, 0.52f, 0.46f};
    case sim::SemanticClass::kVegetation:
      return {0.18f, 0.45f, 0.20f};
    case sim::SemanticClass::kVehicle:
      return {0.30f, 0.34f, 0.70f};
    case sim::SemanticClass::kRock:
      return {0.50f, 0.50f, 0.52f};
    case sim::SemanticClass::kPole:
      return {0.40f, 0.40f, 0.42f};
    case sim::SemanticClass::kOther:
      return {0.62f, 0.64f, 0.78f};
  }
  return {1, 0, 1};
}

std::vector<render::MeshItem> WorldItems(const sim::World& world) {
  std::vector<render::MeshItem> items;
  for (const sim::WorldBody& body : world.bodies()) {
    items.push_back(ToItem(body.mesh_W, ClassColor(body.semantic), Eigen::Isometry3d::Identity()));
  }
  return items;
}

Eigen::Isometry3d DrawnLinkPose(const sim::Vehicle& vehicle, const std::string& link) {
  const Eigen::Isometry3d X_RL = vehicle.model().LinkPoseInRoot(link);
  const std::vector<sim::WheelInfo>& wheels = vehicle.wheels();
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    if (wheels[i].link != link) continue;
    // Rolling forward (+x) turns the wheel about +y of the root frame, around its centre.
    const Eigen::Vector3d& c = wheels[i].p_RC;
    const Eigen::Isometry3d roll =
        Eigen::Translation3d(c) *
        Eigen::AngleAxisd(vehicle.state().wheel_angle[i], Eigen::Vector3d::UnitY()) *
        Eigen::Translation3d(-c);
    return vehicle.state().X_WR * roll * X_RL;
  }
  return vehicle.state().X_WR * X_RL;
}

void AppendRobot(const sim::Vehicle& vehicle, render::Scene& scene) {
  const sim::RobotModel& model = vehicle.model();
  for (const sim::Link& link : model.links) {
    const Eigen::Isometry3d X_WL = DrawnLinkPose(vehicle, link.name);
    for (const sim::LinkElement& visual : link.visuals) {
      const std::optional<sim::TriangleMesh> mesh = VisualMesh(visual.geometry);
      if (!mesh) continue;
      scene.meshes.push_back(
          ToItem(*mesh, visual.rgba.head<3>().cast<float>(), X_WL * visual.X_LE));
    }
  }
}

render::Scene BuildScene(const sim::World& world, const sim::Vehicle& vehicle) {
  render::Scene scene;
  scene.meshes = WorldItems(world);
  AppendRobot(vehicle, scene);
  return scene;
}

render::PointItem HeightColoredCloud(const std::vector<Eigen::Vector3f>& points_W, float size_px) {
  float lo = 1e30f, hi = -1e30f;
  std::vector<float> z;
  z.reserve(points_W.size());
  for (const Eigen::Vector3f& p : points_W) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
    z.push_back(p.z());
  }
  return render::ColorByValue(points_W, z, lo, hi, size_px);
}

render::PointItem LabelColoredCloud(const std::vector<Eigen::Vector3f>& points_W,
                                    const std::vector<sim::SemanticClass>& labels, float size_px) {
  render::PointItem item;
  item.size_px = size_px;
  item.positions = points_W;
  for (const sim::SemanticClass label : labels) {
    item.colors.push_back((ClassColor(label) * 1.25f).cwiseMin(1.0f));
  }
  return item;
}

void CheckCameraName(const std::string& name) {
  if (name != "chase" && name != "top" && name != "orbit" && name != "fixed") {
    throw render::RenderInputError("--camera '" + name +
                                   "': unknown camera; use chase, top, orbit or fixed");
  }
}

render::Camera TopCamera(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, float z, int width,
                         int height) {
  render::Camera c;
  c.width = width;
  c.height = height;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  c.orthographic = true;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  c.ortho_height = 1.1f * std::max(static_cast<float>(hi.y() - lo.y()),
                                   static_cast<float>(hi.x() - lo.x()) / aspect);
  c.eye = {static_cast<float>(mid.x()), static_cast<float>(mid.y()), z + 200.0f};
  c.target = {static_cast<float>(mid.x()), static_cast<float>(mid.y()), z};
  c.up = Eigen::Vector3f::UnitY();
  c.far_plane = 1000.0f;
  return c;
}

render::Camera MakeCamera(const std::string& name, const sim::WorldSpec& spec,
                          const Eigen::Isometry3d& X_WR, int width, int height) {
  render::Camera c;
  c.width = width;
  c.height = height;
  const Eigen::Vector3f p = X_WR.translation().cast<float>();
  const Eigen::Vector3f forward =
      Eigen::Vector3f(X_WR.linear()(0, 0), X_WR.linear()(1, 0), 0.0f).normalized();
  if (name == "chase") {
    c.eye = p - 6.0f * forward + Eigen::Vector3f(0, 0, 3.5f);
    c.target = p + 2.0f * forward;
  } else if (name == "orbit") {
    const Eigen::Vector3f side(-forward.y(), forward.x(), 0.0f);
    c.eye = p + 8.5f * (-forward + side).normalized() + Eigen::Vector3f(0, 0, 6.0f);
    c.target = p;
  } else if (name == "top") {
    const sim::RegionSpec& r = spec.region;
    Eigen::Vector2d lo = r.center.array() - r.radius, hi = r.center.array() + r.radius;
    if (r.kind == sim::RegionSpec::Kind::kPolygon) {
      lo = hi = r.polygon.front();
      for (const Eigen::Vector2d& q : r.polygon) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
    }
    return TopCamera(lo, hi, p.z(), width, height);
  } else if (name == "fixed") {
    if (!spec.camera.given) {
      throw render::RenderInputError(
          "--camera fixed: " + spec.file +
          " has no camera: add camera: {position: [x, y, z], target: [x, y, z]}");
    }
    c.eye = spec.camera.position.cast<float>();
    c.target = spec.camera.target.cast<float>();
  } else {
    CheckCameraName(name);  // throws: every known name is handled above
  }
  return c;
}

Eigen::Vector3f SiteColor(const std::string& kind) {
  if (kind == "BE") return {1.0f, 0.62f, 0.05f};        // branch entry: orange
  if (kind == "OA") return {0.15f, 0.55f, 1.0f};        // open area: blue
  if (kind == "FR") return {0.9f, 0.2f, 0.85f};         // frontier: magenta
  if (kind == "RW") return {0.2f, 0.85f, 0.3f};         // a random walk's goal: green
  if (kind == "NV") return {0.95f, 0.85f, 0.1f};        // a next-best-view candidate: yellow
  if (kind == "EX") return {0.1f, 0.85f, 0.9f};         // an octree frontier's goal: cyan
  if (kind == "FS") return {1.0f, 0.35f, 0.3f};         // a Fermat-spiral leg's end: coral
  if (kind == "visited") return {0.55f, 0.55f, 0.55f};  // retired: grey
  return {1.0f, 1.0f, 1.0f};
}

void AppendTrail(const std::vector<Eigen::Vector3f>& root_positions_W, render::Scene& scene) {
  if (root_positions_W.size() < 2) return;
  std::vector<Eigen::Vector3f> line = root_positions_W;
  for (Eigen::Vector3f& p : line) p.z() += 0.05f;  // above the ground the robot stood on
  scene.lines.push_back({std::move(line), {1.0f, 0.35f, 0.1f}, 3.0f});
}

void AppendPlan(const std::vector<Eigen::Vector3f>& path_W,
                const std::vector<std::pair<Eigen::Vector3f, std::string>>& sites_W,
                render::Scene& scene) {
  if (path_W.size() >= 2) scene.lines.push_back({path_W, {0.1f, 0.95f, 1.0f}, 3.0f});
  for (const auto& [p, kind] : sites_W) {
    scene.markers.push_back({p + Eigen::Vector3f(0, 0, 0.8f), SiteColor(kind), 0.6f});
  }
}

}  // namespace autoscan::trial

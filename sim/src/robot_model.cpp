#include "autoscan/sim/robot_model.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "autoscan/core/paths.h"
#include "autoscan/sim/errors.h"
#include "console_capture.h"
#include "resource_uri.h"

namespace autoscan::sim {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

// Name of the nearest enclosing <link> or <joint>, e.g. "joint 'imu_joint'".
std::string OwnerOf(const TiXmlElement* element) {
  for (const TiXmlNode* n = element; n != nullptr; n = n->Parent()) {
    const TiXmlElement* e = n->ToElement();
    if (e == nullptr) continue;
    const std::string tag = e->ValueStr();
    if (tag == "link" || tag == "joint" || tag == "transmission" || tag == "gazebo") {
      const char* name = e->Attribute("name");
      return tag + " '" + (name ? name : "?") + "'";
    }
  }
  return "robot";
}

// Where `text` stops being UTF-8 without NUL bytes (npos: it does not). TinyXML trusts a UTF-8
// lead byte for the length of its character: one at the end of the file made it read past the
// buffer (found by fuzzing).
std::size_t FirstNonUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead == 0             ? 0
                               : lead < 0x80         ? 1
                               : (lead >> 5) == 0x6  ? 2
                               : (lead >> 4) == 0xe  ? 3
                               : (lead >> 3) == 0x1e ? 4
                                                     : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return i;
    }
    i += length;
  }
  return std::string::npos;
}

struct DocumentOrder {
  std::vector<std::string> links;
  std::vector<std::string> joints;
};

// Checks what urdfdom would reject with a vague message: XML syntax and unexpanded xacro
// substitutions. Returns the order of links and joints in the file.
DocumentOrder PreScan(const std::string& xml, const std::string& source) {
  const std::size_t odd = FirstNonUtf8(xml);
  if (odd != std::string::npos) {
    throw InputError(source + ": byte " + std::to_string(odd) +
                     " is not UTF-8 text (a URDF is UTF-8 XML); re-save the file as UTF-8");
  }
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw InputError(source + ":" + std::to_string(doc.ErrorRow()) +
                     ": malformed XML: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw InputError(source + ": not a URDF: the root element must be <robot>");
  }
  DocumentOrder order;
  std::vector<const TiXmlElement*> stack = {robot};
  while (!stack.empty()) {
    const TiXmlElement* e = stack.back();
    stack.pop_back();
    for (const TiXmlAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string value = a->ValueStr();
      if (value.find("$(") != std::string::npos || value.find("${") != std::string::npos) {
        throw InputError(source + ":" + std::to_string(e->Row()) + ": " + OwnerOf(e) + ": <" +
                         e->ValueStr() + " " + a->Name() + "=\"" + value +
                         "\"> is unexpanded xacro text; expand the xacro first (xacro "
                         "model.urdf.xacro > model.urdf) or write the values in");
      }
    }
    std::vector<const TiXmlElement*> children;
    for (const TiXmlElement* c = e->FirstChildElement(); c != nullptr;
         c = c->NextSiblingElement()) {
      children.push_back(c);
    }
    if (e == robot) {
      for (const TiXmlElement* c : children) {
        const char* name = c->Attribute("name");
        if (name == nullptr) continue;
        if (c->ValueStr() == "link") order.links.emplace_back(name);
        if (c->ValueStr() == "joint") order.joints.emplace_back(name);
      }
    }
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  return order;
}

std::vector<fs::path> MeshCandidates(const std::string& uri, const std::string& base_dir,
                                     const UrdfOptions& options) {
  return detail::ResourceCandidates(uri, base_dir, options.package_path);
}

std::string Join(const std::vector<fs::path>& paths) {
  std::string s;
  for (const fs::path& p : paths) s += (s.empty() ? "" : ", ") + p.string();
  return s;
}

Geometry ConvertGeometry(const urdf::Geometry& g) {
  Geometry out;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(g);
      out.type = Geometry::Type::kBox;
      out.size = {box.dim.x, box.dim.y, box.dim.z};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(g);
      out.type = Geometry::Type::kCylinder;
      out.radius = cyl.radius;
      out.length = cyl.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      out.type = Geometry::Type::kSphere;
      out.radius = static_cast<const urdf::Sphere&>(g).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(g);
      out.type = Geometry::Type::kMesh;
      out.mesh_uri = mesh.filename;
      out.mesh_scale = {mesh.scale.x, mesh.scale.y, mesh.scale.z};
      break;
    }
  }
  return out;
}

// Finds and loads the mesh of an element. A collision mesh must exist; a visual one may be
// missing, which becomes a warning.
void ResolveMesh(Geometry& geometry, const std::string& link, bool is_visual,
                 const std::string& source, const std::string& base_dir, const UrdfOptions& options,
                 std::vector<std::string>& warnings) {
  if (geometry.type != Geometry::Type::kMesh) return;
  const std::vector<fs::path> candidates = MeshCandidates(geometry.mesh_uri, base_dir, options);
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c)) {
      geometry.mesh_path = core::TidyPath(c);
      break;
    }
  }
  const std::string what =
      std::string(is_visual ? "visual" : "collision") + " mesh '" + geometry.mesh_uri + "'";
  if (geometry.mesh_path.empty()) {
    const std::string message = source + ": link '" + link + "': " + what +
                                " not found (looked for " + Join(candidates) + ")";
    if (!is_visual) {
      throw InputError(message + "; add the file or set the package path (--package-path)");
    }
    warnings.push_back(message + "; the link is drawn without it");
    return;
  }
  if (!options.load_meshes) return;
  try {
    TriangleMesh mesh = LoadMesh(geometry.mesh_path);
    for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(geometry.mesh_scale);
    geometry.mesh = std::move(mesh);
  } catch (const InputError& e) {
    if (!is_visual) throw InputError(source + ": link '" + link + "': " + e.what());
    warnings.push_back(source + ": link '" + link + "': " + e.what() + "; drawn without it");
  }
}

Joint::Type ConvertJointType(int type) {
  switch (type) {
    case urdf::Joint::FIXED:
      return Joint::Type::kFixed;
    case urdf::Joint::CONTINUOUS:
      return Joint::Type::kContinuous;
    case urdf::Joint::REVOLUTE:
      return Joint::Type::kRevolute;
    case urdf::Joint::PRISMATIC:
      return Joint::Type::kPrismatic;
    case urdf::Joint::FLOATING:
      return Joint::Type::kFloating;
    case urdf::Joint::PLANAR:
      return Joint::Type::kPlanar;
    default:
      return Joint::Type::kUnknown;
  }
}

}  // namespace

const Link* RobotModel::FindLink(const std::string& link_name) const {
  for (const Link& l : links) {
    if (l.name == link_name) return &l;
  }
  return nullptr;
}

const Joint* RobotModel::FindJoint(const std::string& joint_name) const {
  for (const Joint& j : joints) {
    if (j.name == joint_name) return &j;
  }
  return nullptr;
}

std::vector<const Joint*> RobotModel::WheelJoints() const {
  std::vector<const Joint*> wheels;
  for (const Joint& j : joints) {
    if (j.type == Joint::Type::kContinuous) wheels.push_back(&j);
  }
  return wheels;
}

double RobotModel::TotalMass() const {
  double m = 0.0;
  for (const Link& l : links) m += l.inertial ? l.inertial->mass : 0.0;
  return m;
}

Eigen::Isometry3d RobotModel::LinkPoseInRoot(const std::string& link_name) const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  std::string current = link_name;
  for (std::size_t guard = 0; current != root_link && guard <= joints.size(); ++guard) {
    const Joint* parent_joint = nullptr;
    for (const Joint& j : joints) {
      if (j.child == current) parent_joint = &j;
    }
    if (parent_joint == nullptr) break;
    X = parent_joint->X_PJ * X;
    current = parent_joint->parent;
  }
  return X;
}

RobotModel ParseUrdf(const std::string& xml, const std::string& source_name,
                     const std::string& base_dir, const UrdfOptions& options) {
  const DocumentOrder order = PreScan(xml, source_name);

  urdf::ModelInterfaceSharedPtr parsed;
  std::vector<std::string> parser_messages;
  {
    const detail::ConsoleCapture capture;
    parsed = urdf::parseURDF(xml);
    parser_messages = capture.messages();
  }
  if (!parsed) {
    std::string detail = parser_messages.empty() ? "no reason given" : parser_messages.back();
    throw InputError(source_name + ": urdfdom rejected the URDF: " + detail +
                     "; fix that element and retry");
  }

  RobotModel model;
  model.name = parsed->getName();
  model.source_file = source_name;
  model.root_link = parsed->getRoot() ? parsed->getRoot()->name : "";
  for (const std::string& name : order.links) {
    urdf::LinkConstSharedPtr l = parsed->getLink(name);
    if (!l) continue;
    Link link;
    link.name = name;
    if (l->inertial) {
      Inertial in;
      in.mass = l->inertial->mass;
      in.X_LI = ToIsometry(l->inertial->origin);
      const auto& i = *l->inertial;
      in.inertia << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
      link.inertial = in;
    }
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      LinkElement e;
      e.X_LE = ToIsometry(c->origin);
      e.geometry = ConvertGeometry(*c->geometry);
      ResolveMesh(e.geometry, name, false, source_name, base_dir, options, model.warnings);
      link.collisions.push_back(std::move(e));
    }
    for (const auto& v : l->visual_array) {
      if (!v || !v->geometry) continue;
      LinkElement e;
      e.X_LE = ToIsometry(v->origin);
      e.geometry = ConvertGeometry(*v->geometry);
      e.material = v->material_name;
      if (v->material) {
        const urdf::Color& c = v->material->color;
        e.rgba = {c.r, c.g, c.b, c.a};
      }
      ResolveMesh(e.geometry, name, true, source_name, base_dir, options, model.warnings);
      link.visuals.push_back(std::move(e));
    }
    model.links.push_back(std::move(link));
  }
  for (const std::string& name : order.joints) {
    urdf::JointConstSharedPtr j = parsed->getJoint(name);
    if (!j) continue;
    Joint joint;
    joint.name = name;
    joint.type = ConvertJointType(j->type);
    joint.parent = j->parent_link_name;
    joint.child = j->child_link_name;
    joint.X_PJ = ToIsometry(j->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    joint.axis = axis.norm() > 0 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitX();
    model.joints.push_back(joint);
  }
  return model;
}

RobotModel LoadUrdf(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path);
  if (!fs::is_regular_file(path) || !in) {
    throw InputError(path + ": URDF file not found (check the path, or the world's robot.urdf)");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseUrdf(buffer.str(), path, fs::path(path).parent_path().string(), options);
}

}  // namespace autoscan::sim

#pragma once
/// Robot descriptions loaded from URDF (through urdfdom) as plain data.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "autoscan/sim/mesh.h"

namespace autoscan::sim {

/// Shape of a collision or visual element, in its element frame.
struct Geometry {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box full sizes [m]
  double radius = 0.0;                             // cylinder, sphere [m]
  double length = 0.0;                             // cylinder length along z [m]
  std::string mesh_uri;                            // as written in the URDF
  std::string mesh_path;                           // resolved file; empty when not found
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  std::optional<TriangleMesh> mesh;  // loaded mesh (scaled), when found
};

/// A collision or visual element of a link.
struct LinkElement {
  Eigen::Isometry3d X_LE = Eigen::Isometry3d::Identity();  // element pose in the link frame
  Geometry geometry;
  Eigen::Vector4d rgba = {0.7, 0.7, 0.7, 1.0};  // colour for drawing, visuals only
  std::string material;                         // material name, visuals only
};

/// Mass properties of a link.
struct Inertial {
  double mass = 0.0;                                       // [kg]
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();  // inertial frame in link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();       // about the COM in frame I [kg m^2]
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<LinkElement> collisions;
  std::vector<LinkElement> visuals;
};

struct Joint {
  enum class Type { kFixed, kContinuous, kRevolute, kPrismatic, kFloating, kPlanar, kUnknown };
  std::string name;
  Type type = Type::kFixed;
  std::string parent;                                      // parent link name
  std::string child;                                       // child link name
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  // joint frame in parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();         // in joint frame, unit
};

/// A robot as its URDF describes it.
struct RobotModel {
  std::string name;
  std::string source_file;
  std::string root_link;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<std::string> warnings;  // non-fatal problems (e.g. a missing visual mesh)

  const Link* FindLink(const std::string& link_name) const;
  const Joint* FindJoint(const std::string& joint_name) const;
  /// Joints of type continuous: the wheels. In URDF order.
  std::vector<const Joint*> WheelJoints() const;
  /// Sum of all link masses [kg].
  double TotalMass() const;
  /// Pose of every link in the root link frame (fixed and moving joints at zero position).
  Eigen::Isometry3d LinkPoseInRoot(const std::string& link_name) const;
};

/// Where `package://NAME/...` URIs are looked up: each directory D is tried as D/NAME/...
/// and, when D itself is the package, D/.... Relative mesh paths resolve against the URDF's
/// folder first.
struct UrdfOptions {
  std::vector<std::string> package_path;
  bool load_meshes = true;  // read collision and visual meshes through assimp
};

/// Loads a URDF file. Throws InputError naming the file, line and element when it cannot
/// be used (malformed XML, unexpanded xacro text, urdfdom's rejection, a missing collision
/// mesh). A missing visual mesh is only a warning in RobotModel::warnings.
RobotModel LoadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Same as LoadUrdf for XML held in memory; `source_name` stands for the file in messages and
/// `base_dir` resolves relative mesh paths.
RobotModel ParseUrdf(const std::string& xml, const std::string& source_name,
                     const std::string& base_dir, const UrdfOptions& options = {});

}  // namespace autoscan::sim

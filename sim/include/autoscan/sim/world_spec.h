#pragma once
/// World descriptions: the YAML files under worlds/ as plain data (format: worlds/README.md).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "autoscan/core/pose.h"
#include "autoscan/sim/heightfield.h"
#include "autoscan/sim/heightmap.h"
#include "autoscan/sim/mesh.h"
#include "autoscan/sim/vehicle_params.h"

namespace autoscan::sim {

/// Semantic class of a surface, carried by LiDAR points for ground truth.
enum class SemanticClass { kGround, kBuilding, kWall, kVegetation, kVehicle, kRock, kPole, kOther };

/// Lower-case name ("ground", "building", ...).
const char* SemanticClassName(SemanticClass c);
/// All class names, in enum order.
const std::vector<std::string>& SemanticClassNames();

/// Area of a polygon given by its corners, either winding [m^2].
double PolygonArea(const std::vector<Eigen::Vector2d>& polygon);
/// Whether p lies inside the polygon (even-odd rule).
bool PolygonContains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

/// A ground surface with its tyre friction coefficient and where the figure comes from.
struct GroundMaterial {
  const char* name;
  double friction;
  const char* source;
};
/// The materials a friction zone may name (docs/worlds.md lists them with their sources).
const std::vector<GroundMaterial>& GroundMaterials();

/// A patch of the terrain with its own friction (mud, wet grass, gravel): inside the polygon,
/// seen from above, a wheel's contact with the terrain gets wheel_friction x `friction` in place
/// of wheel_friction x terrain.friction. Zones apply to the terrain only, the first that holds a
/// contact point winning.
struct FrictionZone {
  std::string name;                      // the file's name, else its material's
  std::vector<Eigen::Vector2d> polygon;  // corners in the world's x-y plane [m], >= 3
  double friction = 1.0;                 // >= 0
};

struct TerrainSpec {
  enum class Kind { kPlane, kHeightfield, kHeightmap, kMesh };
  Kind kind = Kind::kPlane;
  Eigen::Vector2d plane_size = {100.0, 100.0};         // plane extent along x, y [m]
  HeightfieldParams heightfield;                       // when kind == kHeightfield
  HeightmapSpec heightmap;                             // when kind == kHeightmap
  std::string mesh_path;                               // resolved mesh file, when kind == kMesh
  MeshImportOptions mesh_import;                       // scale and up axis of the mesh
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // plane or mesh offset [m]
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       // plane or mesh rotation [rad]
  double friction = 1.0;                               // >= 0
  std::vector<FrictionZone> zones;                     // patches with their own friction
};

struct ObjectSpec {
  enum class Type { kBox, kCylinder, kSphere, kTree, kWall, kRamp, kMesh };
  std::string name;
  Type type = Type::kBox;
  SemanticClass semantic = SemanticClass::kOther;
  Eigen::Vector3d position =
      Eigen::Vector3d::Zero();                    // base point [m]; z above terrain unless absolute
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // [rad]
  bool absolute_z = false;                        // z is a world height, not above terrain
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // box: full sizes [m]
  double radius = 0.5;         // cylinder and sphere radius; tree crown radius [m]
  double height = 1.0;         // cylinder, tree, wall height [m]
  double trunk_radius = 0.15;  // tree trunk radius [m]
  double length = 5.0;         // wall, ramp length [m]
  double thickness = 0.3;      // wall thickness [m]
  double width = 3.0;          // ramp width [m]
  double slope = 0.0;          // ramp slope [rad]
  double top_length = 2.0;     // ramp flat top length [m]
  std::string mesh_path;       // resolved mesh file
  MeshImportOptions mesh_import;
  double friction = 1.0;  // >= 0
};

struct RobotSpec {
  std::string urdf;                       // resolved URDF file
  std::vector<std::string> package_path;  // where package:// URIs resolve
  core::Pose2 spawn;                      // x, y [m], yaw [rad]
  VehicleParams drive;
};

struct RegionSpec {
  enum class Kind { kDisc, kPolygon };
  Kind kind = Kind::kDisc;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // disc centre [m]
  double radius = 50.0;                              // disc radius [m] (paper: 50 m)
  std::vector<Eigen::Vector2d> polygon;  // polygon corners [m], counter-clockwise or not
  double Area() const;                   // [m^2]
  bool Contains(const Eigen::Vector2d& p) const;
};

/// A fixed viewpoint for drawing (the `fixed` camera).
struct CameraSpec {
  bool given = false;                                // the world file has a camera
  Eigen::Vector3d position = {-20.0, -20.0, 15.0};   // eye [m]
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // looked-at point [m]
};

struct PhysicsSpec {
  double step_hz = 240.0;  // fixed physics rate [Hz] (DESIGN.md: 1/240 s)
  double gravity = 9.81;   // [m/s^2]
};

struct WorldSpec {
  std::string file;  // the YAML file it came from
  std::string name;
  std::string description;
  TerrainSpec terrain;
  std::vector<ObjectSpec> objects;
  RobotSpec robot;
  std::string sensor = "pandar40p";  // sensor spec file (LoadWorldSpec resolves preset names)
  RegionSpec region;
  PhysicsSpec physics;
  CameraSpec camera;
};

/// Loads and validates a world file. Paths inside it resolve against its folder. Throws
/// InputError "file:line: key: problem; fix" for malformed YAML, unknown keys (with a
/// did-you-mean), missing files, NaN or out-of-range values.
WorldSpec LoadWorldSpec(const std::string& path);

/// Folder holding autoscan's shipped data (worlds/, robots/): $AUTOSCAN_DATA_DIR when set, else
/// the share folder beside the installed library (found from the library's own place, so an
/// installed tree may be moved), else, for a library still in its build tree, the source tree.
std::string DataDir();

}  // namespace autoscan::sim

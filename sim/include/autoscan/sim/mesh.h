#pragma once
/// Triangle meshes: loading through assimp, simple primitives, OBJ export.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace autoscan::sim {

/// An indexed triangle mesh in one frame.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;                // positions [m], size num_vertices
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertex indices, counter-clockwise
};

/// Axis-aligned bounds [m]; empty when min > max.
struct Bounds3 {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
  bool Empty() const { return (min.array() > max.array()).any(); }
  Eigen::Vector3d Size() const {
    return Empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min);
  }
  void Extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Extend(const Bounds3& b) {
    if (!b.Empty()) {
      Extend(b.min);
      Extend(b.max);
    }
  }
};

/// Which axis of a mesh file points up. Collada files say so themselves (`file`); assimp would
/// rotate them to +Y, so autoscan tells it not to and applies this choice instead.
enum class UpAxis { kZ, kY };

/// How to turn a mesh file into metres in autoscan's Z-up frame.
struct MeshImportOptions {
  // File units to metres along x, y and z of autoscan's frame, after the up axis is applied
  // (e.g. 0.0254 on each for inches; Gazebo's <scale>2 2 1</scale> is (2, 2, 1)); each > 0.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  UpAxis up = UpAxis::kZ;  // the file's up axis
  // Names of the file's nodes to take, each with its subtree and in its place in the file's
  // scene (its parents' transforms applied); empty: the whole file.
  std::vector<std::string> nodes;
};

/// Loads every mesh of a file (any format assimp reads), or those under the chosen nodes,
/// applying node transforms, the up axis and the scale. Throws InputError when the file is
/// missing, unreadable or has no triangles, or a chosen node is not in it (naming the nodes that
/// are).
TriangleMesh LoadMesh(const std::string& path, const MeshImportOptions& options = {});

/// Bounds of the mesh's vertices.
Bounds3 ComputeBounds(const TriangleMesh& mesh);

/// Applies a rigid transform (and nothing else) to every vertex.
void TransformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X);

/// Appends `other` to `mesh` (indices shifted).
void AppendMesh(TriangleMesh& mesh, const TriangleMesh& other);

/// Box centred at the origin with the given full sizes [m].
TriangleMesh MakeBox(const Eigen::Vector3d& size);

/// Cylinder along z centred at the origin: radius [m], height [m], `segments` >= 3 around.
TriangleMesh MakeCylinder(double radius, double height, int segments = 24);

/// Sphere centred at the origin: `segments` >= 3 around z, half as many rings from pole to pole.
TriangleMesh MakeSphere(double radius, int segments = 24);

/// Cone along z with its base at z = 0 and apex at z = height.
TriangleMesh MakeCone(double radius, double height, int segments = 24);

/// Wedge (ramp) with its low edge along x = 0, rising along +x at `slope` [rad] over
/// `length` [m] to height length * tan(slope), then a flat top of `top_length` [m] and a
/// vertical back face; `width` [m] across y, centred on y = 0; bottom at z = 0.
TriangleMesh MakeRamp(double length, double width, double slope, double top_length);

/// Splits every triangle into four (edge midpoints shared between neighbours) until no edge is
/// longer than `max_edge` [m]. Long thin triangles make Bullet's contacts rough.
TriangleMesh Subdivide(const TriangleMesh& mesh, double max_edge);

/// Writes a Wavefront OBJ file atomically (temp file, then rename).
void WriteObj(const TriangleMesh& mesh, const std::string& path, const std::string& comment = "");

/// Area-weighted slope statistics of the triangles whose normal points up [rad].
struct SlopeStats {
  double mean = 0.0;
  double p90 = 0.0;
  double max = 0.0;
};
SlopeStats ComputeSlopeStats(const TriangleMesh& mesh);

}  // namespace autoscan::sim

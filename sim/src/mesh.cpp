#include "autoscan/sim/mesh.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "autoscan/core/atomic_file.h"
#include "autoscan/core/did_you_mean.h"
#include "autoscan/sim/errors.h"

namespace autoscan::sim {
namespace {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) out(r, c) = m[r][c];
  }
  return out;
}

// Walks the node tree so that every node's offset and scale reach its meshes; takes the meshes
// of the chosen nodes' subtrees (of every node when none is chosen) and notes which it found.
struct NodeWalk {
  const aiScene& scene;
  const std::vector<std::string>& chosen;
  std::vector<bool> found;
  TriangleMesh out;

  void Visit(const aiNode& node, const Eigen::Matrix4d& parent, bool take) {
    const Eigen::Matrix4d X = parent * ToEigen(node.mTransformation);
    const auto it = std::find(chosen.begin(), chosen.end(), node.mName.C_Str());
    if (it != chosen.end()) {
      found[static_cast<std::size_t>(it - chosen.begin())] = true;
      take = true;
    }
    if (take) {
      for (unsigned i = 0; i < node.mNumMeshes; ++i) Append(*scene.mMeshes[node.mMeshes[i]], X);
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) Visit(*node.mChildren[c], X, take);
  }

  void Append(const aiMesh& mesh, const Eigen::Matrix4d& X) {
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.vertices.push_back((X * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
};

void ListNodes(const aiNode& node, std::vector<std::string>& names) {
  if (node.mNumMeshes > 0 || node.mNumChildren > 0) names.emplace_back(node.mName.C_Str());
  for (unsigned c = 0; c < node.mNumChildren; ++c) ListNodes(*node.mChildren[c], names);
}

[[noreturn]] void FailMissingNode(const std::string& path, const aiScene& scene,
                                  const std::string& missing) {
  std::vector<std::string> names;
  ListNodes(*scene.mRootNode, names);
  const std::string guess = core::DidYouMean(missing, names);
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < 12; ++i) {
    list += (i ? ", " : "") + names[i];
  }
  if (names.size() > 12) list += ", ... (" + std::to_string(names.size()) + " in all)";
  throw InputError(path + ": node '" + missing + "' is not in the file" +
                   (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                   " (its nodes: " + list + "); fix the world file's node:");
}

}  // namespace

TriangleMesh LoadMesh(const std::string& path, const MeshImportOptions& options) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": mesh file not found (check the path and its folder)");
  }
  if (!(options.scale.minCoeff() > 0.0) || !options.scale.allFinite()) {
    throw InputError(path + ": mesh scale must be finite and > 0 on every axis");
  }
  Assimp::Importer importer;
  // Keep Collada data in its own axes: the up axis is applied below from the options.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(path + ": cannot read mesh: " + importer.GetErrorString());
  }
  NodeWalk walk{*scene, options.nodes, std::vector<bool>(options.nodes.size(), false), {}};
  walk.Visit(*scene->mRootNode, Eigen::Matrix4d::Identity(), options.nodes.empty());
  for (std::size_t i = 0; i < options.nodes.size(); ++i) {
    if (!walk.found[i]) FailMissingNode(path, *scene, options.nodes[i]);
  }
  TriangleMesh mesh = std::move(walk.out);
  if (mesh.triangles.empty()) {
    throw InputError(
        path + ": mesh has no triangles" +
        (options.nodes.empty() ? " (is it a point cloud or empty?)" : " under the chosen nodes"));
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (options.up == UpAxis::kY) {
    // Y-up to Z-up: +90 degrees about x maps +y to +z.
    R = Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }
  for (Eigen::Vector3d& v : mesh.vertices) v = (R * v).cwiseProduct(options.scale);
  return mesh;
}

Bounds3 ComputeBounds(const TriangleMesh& mesh) {
  Bounds3 b;
  for (const Eigen::Vector3d& v : mesh.vertices) b.Extend(v);
  return b;
}

void TransformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  for (Eigen::Vector3d& v : mesh.vertices) v = X * v;
}

void AppendMesh(TriangleMesh& mesh, const TriangleMesh& other) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

TriangleMesh MakeBox(const Eigen::Vector3d& size) {
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh MakeCylinder(double radius, double height, int segments) {
  TriangleMesh m;
  const int n = std::max(3, segments);
  const double h = 0.5 * height;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const auto bottom = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -h);
  m.vertices.emplace_back(0.0, 0.0, h);
  const std::uint32_t top = bottom + 1;
  for (int i = 0; i < n; ++i) {
    const auto b0 = static_cast<std::uint32_t>(2 * i);
    const auto b1 = static_cast<std::uint32_t>(2 * ((i + 1) % n));
    m.triangles.push_back({b0, b1, b0 + 1});
    m.triangles.push_back({b1, b1 + 1, b0 + 1});
    m.triangles.push_back({bottom, b1, b0});
    m.triangles.push_back({top, b0 + 1, b1 + 1});
  }
  return m;
}

TriangleMesh MakeSphere(double radius, int segments) {
  TriangleMesh m;
  const int around = std::max(3, segments);
  const int rings = std::max(2, around / 2);
  m.vertices.emplace_back(0.0, 0.0, -radius);  // south pole: 0
  for (int r = 1; r < rings; ++r) {
    const double polar = std::numbers::pi * (1.0 - static_cast<double>(r) / rings);
    for (int i = 0; i < around; ++i) {
      const double a = 2.0 * std::numbers::pi * i / around;
      m.vertices.emplace_back(radius * std::sin(polar) * std::cos(a),
                              radius * std::sin(polar) * std::sin(a), radius * std::cos(polar));
    }
  }
  const auto north = static_cast<std::uint32_t>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, radius);
  const auto at = [&](int ring, int i) {  // ring 1 .. rings - 1
    return static_cast<std::uint32_t>(1 + (ring - 1) * around + (i % around));
  };
  for (int i = 0; i < around; ++i) {
    m.triangles.push_back({0, at(1, i + 1), at(1, i)});
    m.triangles.push_back({north, at(rings - 1, i), at(rings - 1, i + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      m.triangles.push_back({at(r, i), at(r, i + 1), at(r + 1, i + 1)});
      m.triangles.push_back({at(r, i), at(r + 1, i + 1), at(r + 1, i)});
    }
  }
  return m;
}

TriangleMesh MakeCone(double radius, double height, int segments) {
  TriangleMesh m;
  const int n = std::max(3, segments);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
  }
  const auto center = static_cast<std::uint32_t>(n);
  m.vertices.emplace_back(0.0, 0.0, 0.0);
  m.vertices.emplace_back(0.0, 0.0, height);
  const std::uint32_t apex = center + 1;
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(i);
    const auto b = static_cast<std::uint32_t>((i + 1) % n);
    m.triangles.push_back({a, b, apex});
    m.triangles.push_back({center, b, a});
  }
  return m;
}

TriangleMesh MakeRamp(double length, double width, double slope, double top_length) {
  const double height = length * std::tan(slope);
  const double w = 0.5 * width;
  const double end = length + top_length;
  TriangleMesh m;
  // Profile in x-z: low edge, top of slope, end of top, end at ground; at y = -w and y = +w.
  const std::array<Eigen::Vector2d, 4> profile = {
      Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(length, height), Eigen::Vector2d(end, height),
      Eigen::Vector2d(end, 0.0)};
  for (const auto& p : profile) m.vertices.emplace_back(p.x(), -w, p.y());
  for (const auto& p : profile) m.vertices.emplace_back(p.x(), w, p.y());
  m.triangles = {
      {0, 1, 5}, {0, 5, 4},  // slope
      {1, 2, 6}, {1, 6, 5},  // top
      {2, 3, 7}, {2, 7, 6},  // back face
      {0, 4, 7}, {0, 7, 3},  // bottom
      {0, 3, 2}, {0, 2, 1},  // side y = -w
      {4, 5, 6}, {4, 6, 7},  // side y = +w
  };
  return m;
}

TriangleMesh Subdivide(const TriangleMesh& mesh, double max_edge) {
  TriangleMesh out = mesh;
  auto longest = [](const TriangleMesh& m) {
    double l = 0;
    for (const auto& t : m.triangles) {
      for (int k = 0; k < 3; ++k)
        l = std::max(l, (m.vertices[t[k]] - m.vertices[t[(k + 1) % 3]]).norm());
    }
    return l;
  };
  while (max_edge > 0 && longest(out) > max_edge) {
    TriangleMesh next;
    next.vertices = out.vertices;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto [it, inserted] = midpoints.try_emplace({key.first, key.second}, 0);
      if (inserted) {
        it->second = static_cast<std::uint32_t>(next.vertices.size());
        next.vertices.push_back(0.5 * (out.vertices[a] + out.vertices[b]));
      }
      return it->second;
    };
    for (const auto& t : out.triangles) {
      const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                          ca = midpoint(t[2], t[0]);
      next.triangles.push_back({t[0], ab, ca});
      next.triangles.push_back({ab, t[1], bc});
      next.triangles.push_back({ca, bc, t[2]});
      next.triangles.push_back({ab, bc, ca});
    }
    out = std::move(next);
  }
  return out;
}

void WriteObj(const TriangleMesh& mesh, const std::string& path, const std::string& comment) {
  std::ostringstream out;
  out.precision(9);
  if (!comment.empty()) out << "# " << comment << "\n";
  out << "# " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
      << " triangles, metres, Z up\n";
  for (const Eigen::Vector3d& v : mesh.vertices)
    out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles)
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  core::WriteFileAtomically(path, out.str());
}

SlopeStats ComputeSlopeStats(const TriangleMesh& mesh) {
  std::vector<std::pair<double, double>> slope_area;
  double total = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double area = 0.5 * n.norm();
    if (area <= 0.0 || n.z() <= 0.0) continue;
    slope_area.emplace_back(std::acos(std::clamp(n.z() / n.norm(), -1.0, 1.0)), area);
    total += area;
  }
  SlopeStats s;
  if (slope_area.empty()) return s;
  std::sort(slope_area.begin(), slope_area.end());
  double acc = 0.0;
  bool p90_set = false;
  for (const auto& [slope, area] : slope_area) {
    s.mean += slope * area / total;
    acc += area;
    if (!p90_set && acc >= 0.9 * total) {
      s.p90 = slope;
      p90_set = true;
    }
  }
  s.max = slope_area.back().first;
  return s;
}

}  // namespace autoscan::sim

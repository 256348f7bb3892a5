#include "autoscan/sim/sample_meshes.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

namespace autoscan::sim {
namespace {

// Uniform in [lo, hi) from the top 53 bits: the same on every standard library.
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double Hills(double x, double y, double relief) {
  return 0.25 * relief * (std::sin(0.21 * x) + std::cos(0.17 * y)) +
         0.05 * relief * std::sin(0.9 * x + 0.7 * y);
}

}  // namespace

TriangleMesh JitteredTerrain(double size, int cells, double relief, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double cell = size / cells;
  TriangleMesh mesh;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const bool inner = i > 0 && j > 0 && i < cells && j < cells;
      const double x = -0.5 * size + cell * (i + (inner ? Uniform(rng, -0.4, 0.4) : 0.0));
      const double y = -0.5 * size + cell * (j + (inner ? Uniform(rng, -0.4, 0.4) : 0.0));
      mesh.vertices.emplace_back(x, y, Hills(x, y, relief));
    }
  }
  const auto at = [cells](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (rng() & 1) {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      } else {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({b, c, d});
      }
    }
  }
  return mesh;
}

TriangleMesh FloatNoiseGrid(double size, int cells, double relief) {
  const double cell = size / cells;
  const auto coordinate = [&](int i) {
    const double c = i < cells ? i * cell : (cells - 0.01) * cell;  // the last cell narrower
    return static_cast<double>(static_cast<float>(-0.5 * size + c));
  };
  TriangleMesh mesh;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const double x = coordinate(i), y = coordinate(j);
      mesh.vertices.emplace_back(x, y, static_cast<float>(Hills(x, y, relief)));
    }
  }
  const auto at = [cells](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return mesh;
}

TriangleMesh LeafCardTree(double height, double crown_radius, double trunk_radius, int cards,
                          std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double trunk_height = 0.45 * height;
  TriangleMesh tree = MakeCylinder(trunk_radius, trunk_height, 12);
  TransformMesh(tree, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5 * trunk_height)));
  const double crown_lo = 0.35 * height, crown_half = 0.5 * (height - crown_lo);
  for (int c = 0; c < cards; ++c) {
    // A point in the crown's ellipsoid, then a card of 0.4-0.6 m turned at random about it.
    Eigen::Vector3d p;
    do {
      p = {Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1)};
    } while (p.squaredNorm() > 1.0);
    const Eigen::Vector3d centre(crown_radius * p.x(), crown_radius * p.y(),
                                 crown_lo + crown_half * (1.0 + p.z()));
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(Uniform(rng, 0, 2 * std::numbers::pi), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(Uniform(rng, -1.2, 1.2), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const double half = 0.5 * Uniform(rng, 0.4, 0.6);
    const auto base = static_cast<std::uint32_t>(tree.vertices.size());
    for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      tree.vertices.push_back(centre + R * Eigen::Vector3d(u * half, 0.0, v * half));
    }
    tree.triangles.push_back({base, base + 1, base + 2});
    tree.triangles.push_back({base, base + 2, base + 3});
  }
  return tree;
}

}  // namespace autoscan::sim

#include "ray_tiles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "grid_walk.h"

namespace autoscan::sim::detail {

/// How far [m] a piece of a ray reaches past the tile or box it is cut for.
constexpr double kPieceSlack = 0.01;

/// Bodies of more separate pieces than this are listed as their convex pieces and the rest
/// (AddBody).
constexpr std::size_t kMaxPieces = 8;

/// The fewest triangles of a closed convex solid (a tetrahedron).
constexpr std::size_t kMinSolid = 4;

/// Meshes of at most this many triangles that close no convex solid (those are cast as planes)
/// are tested triangle by triangle: a BVH walk over so few costs more than the tests it saves
/// (measured, before the convex solids: 16 and 40 both faster than the BVH on boxes, 40 faster
/// than 16 on trees).
constexpr int kSmallMesh = 40;

namespace {

// Collects a mesh's triangles, 3 corners each, in its frame.
struct CornerCollector : btTriangleCallback {
  void processTriangle(btVector3* triangle, int, int) override {
    corners.insert(corners.end(), triangle, triangle + 3);
  }
  std::vector<btVector3> corners;
};

}  // namespace

void CastPiece(const RaySegment& g, const FloatSlabs& slabs, double s0, double s1,
               const btCollisionObject& object, const TriangleBvh& bvh,
               btCollisionWorld::RayResultCallback& result) {
  if (std::min(1.0, s1) <= std::max(0.0, s0)) return;
  NearestTriangle nearest(result.m_closestHitFraction);
  if (s0 >= nearest.s) return;
  bvh.Cast(g, slabs, s0, s1, nearest);
  bvh.Report(nearest, g, object, result);
}

void CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
               const btCollisionObject& object, const TriangleBvh& bvh,
               btCollisionWorld::RayResultCallback& result) {
  const RaySegment g(from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
  CastPiece(g, FloatSlabs(g), s0, s1, object, bvh, result);
}

void CastTriangles(const RaySegment& g, const btCollisionObject& object,
                   const RayTriangles& triangles, btCollisionWorld::RayResultCallback& result) {
  NearestTriangle nearest(result.m_closestHitFraction);
  for (std::size_t t = 0; t < triangles.size(); ++t) triangles.Test(t, g, nearest);
  triangles.Report(nearest, g, static_cast<int>(nearest.triangle), object, result);
}

void CastTriangles(const btVector3& from, const btVector3& to, const btCollisionObject& object,
                   const RayTriangles& triangles, btCollisionWorld::RayResultCallback& result) {
  CastTriangles(RaySegment(from.x(), from.y(), from.z(), to.x(), to.y(), to.z()), object, triangles,
                result);
}

struct RayTiles::Tile {
  std::vector<Listed> objects;
  float z_lo = std::numeric_limits<float>::max(), z_hi = -std::numeric_limits<float>::max();
};

RayTiles::~RayTiles() = default;

RayTiles::RayTiles(const TriangleMesh& mesh_W, int user_index, double tile)
    : size_(tile), inv_size_(1.0 / tile) {
  if (mesh_W.triangles.empty()) return;
  double x1 = -1e300, y1 = -1e300;
  x0_ = y0_ = 1e300;
  for (const Eigen::Vector3d& v : mesh_W.vertices) {
    x0_ = std::min(x0_, v.x());
    y0_ = std::min(y0_, v.y());
    x1 = std::max(x1, v.x());
    y1 = std::max(y1, v.y());
  }
  nx_ = std::max(1L, static_cast<long>(std::ceil((x1 - x0_) / size_)));
  ny_ = std::max(1L, static_cast<long>(std::ceil((y1 - y0_) / size_)));
  tiles_.resize(static_cast<std::size_t>(nx_ * ny_));
  const auto cell = [&](double v, double origin, long n) {
    return std::clamp(static_cast<long>(std::floor((v - origin) / size_)), 0L, n - 1);
  };
  // The last tile a triangle reaches into: one whose edge it only touches is not reached.
  const auto last = [&](double v, double origin, long n) {
    return std::clamp(static_cast<long>(std::ceil((v - origin) / size_)) - 1, 0L, n - 1);
  };
  // The tiles keep only the terrain's height ranges, for the walk over the grid or the cells.
  grid_ = RayGrid::Of(mesh_W);
  if (!grid_) terrain_cells_ = std::make_unique<RayCells>(mesh_W);
  for (const auto& t : mesh_W.triangles) {
    const Eigen::Vector3d &a = mesh_W.vertices[t[0]], &b = mesh_W.vertices[t[1]],
                          &c = mesh_W.vertices[t[2]];
    const long ix0 = cell(std::min({a.x(), b.x(), c.x()}), x0_, nx_);
    const long ix1 = std::max(ix0, last(std::max({a.x(), b.x(), c.x()}), x0_, nx_));
    const long iy0 = cell(std::min({a.y(), b.y(), c.y()}), y0_, ny_);
    const long iy1 = std::max(iy0, last(std::max({a.y(), b.y(), c.y()}), y0_, ny_));
    for (long ix = ix0; ix <= ix1; ++ix) {
      for (long iy = iy0; iy <= iy1; ++iy) {
        Tile& p = Make(ix, iy);
        for (const Eigen::Vector3d* v : {&a, &b, &c}) {
          p.z_lo = std::min(p.z_lo, static_cast<float>(v->z()));
          p.z_hi = std::max(p.z_hi, static_cast<float>(v->z()));
        }
      }
    }
  }
  cells_.resize(tiles_.size());
  terrain_object_.setUserIndex(user_index);
  terrain_object_.setCollisionFlags(terrain_object_.getCollisionFlags() |
                                    btCollisionObject::CF_STATIC_OBJECT);
  for (std::size_t k = 0; k < tiles_.size(); ++k) {
    const std::unique_ptr<Tile>& p = tiles_[k];
    if (!p || p->z_lo > p->z_hi) continue;  // no triangle reaches into it
    cells_[k].z_lo = p->z_lo;
    cells_[k].z_hi = p->z_hi;
  }
}

RayTiles::Tile& RayTiles::Make(long ix, long iy) {
  std::unique_ptr<Tile>& tile = tiles_[static_cast<std::size_t>(iy * nx_ + ix)];
  if (!tile) tile = std::make_unique<Tile>();
  return *tile;
}

void RayTiles::AddObject(const btCollisionObject* object, const btVector3& lo,
                         const btVector3& hi) {
  const btCollisionShape* shape = object->getCollisionShape();
  const btTransform& X = object->getWorldTransform();
  const bool identity = X.getOrigin().isZero() && X.getBasis() == btMatrix3x3::getIdentity();
  const auto* mesh = identity && shape->getShapeType() == TRIANGLE_MESH_SHAPE_PROXYTYPE
                         ? static_cast<const btBvhTriangleMeshShape*>(shape)
                         : nullptr;
  if (mesh == nullptr || mesh->getMeshInterface()->getNumSubParts() != 1) {
    objects_.push_back({object, lo, hi, nullptr, nullptr, nullptr});
    return List(static_cast<int>(objects_.size()) - 1, lo, hi);
  }
  CornerCollector collector;
  const btVector3 big(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
  mesh->processAllTriangles(&collector, -big, big);
  // Triangle t of the collected list is triangle t of the mesh, as Bullet reports it.
  AddTriangles(object, collector.corners, lo, hi);
}

void RayTiles::AddTriangles(const btCollisionObject* object, const std::vector<btVector3>& corners,
                            const btVector3& lo, const btVector3& hi,
                            std::unique_ptr<ConvexSolid> convex) {
  Object o{object, lo, hi, convex ? std::move(convex) : ConvexSolid::Of(corners), nullptr, nullptr};
  if (!o.convex) {
    if (static_cast<int>(corners.size() / 3) <= kSmallMesh) {
      o.small = std::make_unique<RayTriangles>(corners);
    } else {
      o.bvh = std::make_unique<TriangleBvh>(corners);
    }
  }
  objects_.push_back(std::move(o));
  List(static_cast<int>(objects_.size()) - 1, lo, hi);
}

std::vector<std::string> RayTiles::BodyPaths(std::size_t bodies) const {
  std::vector<std::string> paths(bodies);
  const auto note = [&](int body, const std::string& way) {
    if (body < 0 || static_cast<std::size_t>(body) >= bodies) return;
    std::string& p = paths[static_cast<std::size_t>(body)];
    if (("+" + p + "+").find("+" + way + "+") != std::string::npos) return;
    p += (p.empty() ? "" : "+") + way;
  };
  note(terrain_object_.getUserIndex(), grid_ ? "grid" : "cells");
  for (const Object& o : objects_) {
    note(o.object->getUserIndex(), o.convex  ? "faces"
                                   : o.small ? "triangles"
                                   : o.bvh   ? "bvh"
                                             : "bullet");
  }
  return paths;
}

void RayTiles::List(int index, const btVector3& lo, const btVector3& hi) {
  const auto cell = [&](double v, double origin, long n) {
    return std::clamp(static_cast<long>(std::floor((v - origin) / size_)), 0L, n - 1);
  };
  if (lo.x() < x0_ || lo.y() < y0_ || hi.x() > x0_ + static_cast<double>(nx_) * size_ ||
      hi.y() > y0_ + static_cast<double>(ny_) * size_) {
    overhanging_.push_back(index);
  }
  for (long ix = cell(lo.x(), x0_, nx_); ix <= cell(hi.x(), x0_, nx_); ++ix) {
    for (long iy = cell(lo.y(), y0_, ny_); iy <= cell(hi.y(), y0_, ny_); ++iy) {
      std::vector<Listed>& listed = Make(ix, iy).objects;
      listed.push_back({index, lo.z(), hi.z()});
      Cell& slot = cells_[static_cast<std::size_t>(iy * nx_ + ix)];
      slot.objects = listed.data();
      slot.n_objects = static_cast<int>(listed.size());
      slot.objects_z_lo = std::min(slot.objects_z_lo, static_cast<float>(lo.z()));
      slot.objects_z_hi = std::max(slot.objects_z_hi, static_cast<float>(hi.z()));
    }
  }
}

namespace {

// Each triangle's connected piece (vertices joined by the triangles' edges, union-find),
// numbered in the order of the pieces' first triangles.
std::vector<std::uint32_t> PieceOfEachTriangle(const TriangleMesh& mesh) {
  std::vector<std::uint32_t> root(mesh.vertices.size());
  for (std::uint32_t v = 0; v < root.size(); ++v) root[v] = v;
  const auto find = [&](std::uint32_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (const auto& t : mesh.triangles) {
    root[find(t[1])] = find(t[0]);
    root[find(t[2])] = find(t[0]);
  }
  constexpr std::uint32_t kUnnumbered = ~std::uint32_t{0};
  std::vector<std::uint32_t> number(root.size(), kUnnumbered), piece;
  piece.reserve(mesh.triangles.size());
  std::uint32_t pieces = 0;
  for (const auto& t : mesh.triangles) {
    std::uint32_t& n = number[find(t[0])];
    if (n == kUnnumbered) n = pieces++;
    piece.push_back(n);
  }
  return piece;
}

}  // namespace

void RayTiles::AddBody(const TriangleMesh& mesh_W, const btCollisionObject* object, int user_index,
                       const btVector3& lo, const btVector3& hi, double margin) {
  const std::vector<std::uint32_t> piece_of = PieceOfEachTriangle(mesh_W);
  const std::size_t pieces =
      piece_of.empty() ? 0 : *std::max_element(piece_of.begin(), piece_of.end()) + 1;
  if (pieces < 2) return AddObject(object, lo, hi);
  const std::vector<btVector3> all = TriangleCorners(mesh_W);
  std::vector<std::vector<btVector3>> corners(pieces);
  for (std::size_t t = 0; t < piece_of.size(); ++t) {
    corners[piece_of[t]].insert(corners[piece_of[t]].end(), all.begin() + 3L * t,
                                all.begin() + 3L * t + 3);
  }
  // Lists triangles as an object of their own, reporting the body, its box grown by `margin`.
  const auto list = [&](const std::vector<btVector3>& piece,
                        std::unique_ptr<ConvexSolid> convex = nullptr) {
    btVector3 piece_lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), piece_hi = -piece_lo;
    for (const btVector3& p : piece) {
      piece_lo.setMin(p);
      piece_hi.setMax(p);
    }
    const btVector3 grow(static_cast<btScalar>(margin), static_cast<btScalar>(margin),
                         static_cast<btScalar>(margin));
    pieces_.push_back(std::make_unique<btCollisionObject>());
    pieces_.back()->setUserIndex(user_index);
    pieces_.back()->setCollisionFlags(pieces_.back()->getCollisionFlags() |
                                      btCollisionObject::CF_STATIC_OBJECT);
    AddTriangles(pieces_.back().get(), piece, piece_lo - grow, piece_hi + grow, std::move(convex));
  };
  if (pieces <= kMaxPieces) {
    for (const std::vector<btVector3>& piece : corners) list(piece);
    return;
  }
  // Many pieces (leaf cards around a trunk, a mesh file whose triangles share no vertices): the
  // pieces that close convex solids (the trunk, rocks), up to kMaxPieces, on their own, as planes
  // in boxes of their own; all the others together. A ray passing under a crown of cards then
  // skips the cards' box, and one hitting the trunk meets its faces.
  std::vector<btVector3> rest;
  std::size_t solids = 0;
  for (const std::vector<btVector3>& piece : corners) {
    std::unique_ptr<ConvexSolid> solid =
        solids < kMaxPieces && piece.size() >= 3 * kMinSolid ? ConvexSolid::Of(piece) : nullptr;
    if (solid) {
      list(piece, std::move(solid));
      ++solids;
    } else {
      rest.insert(rest.end(), piece.begin(), piece.end());
    }
  }
  if (!rest.empty()) list(rest);
}

void RayTiles::Cast(const btVector3& from, const btVector3& to,
                    btCollisionWorld::RayResultCallback& result, Asked& asked) const {
  if (tiles_.empty()) return;
  if (asked.by_ray.size() != objects_.size() || ++asked.ray == 0) {
    asked.by_ray.assign(objects_.size(), 0);
    asked.ray = 1;
  }
  const RaySegment segment(from.x(), from.y(), from.z(), to.x(), to.y(), to.z());
  const double dz = segment.d[2];
  // Pieces reach this far (as a fraction of the segment) past the tile or box they are cut for:
  // Bullet's margins and float rounding.
  const double slack =
      kPieceSlack / std::max(1e-9, std::sqrt(segment.d[0] * segment.d[0] +
                                             segment.d[1] * segment.d[1] + dz * dz));
  // The tiles under the segment, parameter s in [0, 1].
  GridWalk walk(segment, 0.0, x0_, y0_, size_, size_, inv_size_, inv_size_);
  double s_in = 0.0;
  const SegmentSlabs<btVector3, double> slabs(from, segment.inv);
  std::optional<FloatSlabs> float_slabs;  // for the BVH walks, worked out at the first
  // Each object once per ray: asked again, its box would still be where it was, and the closest
  // hit only nearer.
  const auto ask = [&](int o) {
    std::uint32_t& last = asked.by_ray[static_cast<std::size_t>(o)];
    if (last == asked.ray) return;
    last = asked.ray;
    const Object& object = objects_[static_cast<std::size_t>(o)];
    double enter = 0.0, exit = 1.0;
    if (!slabs.Clip(object.lo, object.hi, enter, exit) || enter >= result.m_closestHitFraction) {
      return;
    }
    if (object.convex) {
      object.convex->Cast(from, to, *object.object, result);
      return;
    }
    if (object.small) {
      CastTriangles(segment, *object.object, *object.small, result);
      return;
    }
    if (object.bvh) {
      if (!float_slabs) float_slabs.emplace(segment);
      CastPiece(segment, *float_slabs, enter - slack, exit + slack, *object.object, *object.bvh,
                result);
      return;
    }
    btCollisionWorld::rayTestSingle(
        btTransform(btQuaternion::getIdentity(), from),
        btTransform(btQuaternion::getIdentity(), to), const_cast<btCollisionObject*>(object.object),
        object.object->getCollisionShape(), object.object->getWorldTransform(), result);
  };
  // Leaving the grid: the parts of objects reaching past it are still ahead.
  const auto leave = [&] {
    for (const int o : overhanging_) ask(o);
  };
  // Slack on the height test and on the stop: Bullet's margins and float rounding.
  constexpr double kSlack = 0.05;
  while (s_in <= 1.0) {
    const double s_out = walk.Exit();
    if (walk.Inside(nx_, ny_)) {
      const Cell& cell = cells_[static_cast<std::size_t>(walk.j * nx_ + walk.i)];
      const double za = segment.p[2] + dz * s_in, zb = segment.p[2] + dz * s_out;
      if (std::max(za, zb) >= cell.z_lo - kSlack && std::min(za, zb) <= cell.z_hi + kSlack) {
        if (grid_) {
          grid_->CastPiece(segment, s_in - slack, s_out + slack, terrain_object_, result, cell.z_lo,
                           cell.z_hi);
        } else {
          terrain_cells_->CastPiece(segment, s_in - slack, s_out + slack, terrain_object_, result,
                                    cell.z_lo, cell.z_hi);
        }
      }
      const double ray_lo = std::min(za, zb) - kSlack, ray_hi = std::max(za, zb) + kSlack;
      if (ray_hi >= cell.objects_z_lo && ray_lo <= cell.objects_z_hi) {
        for (int j = 0; j < cell.n_objects; ++j) {
          const Listed& listed = cell.objects[j];
          if (ray_hi >= listed.z_lo && ray_lo <= listed.z_hi) ask(listed.object);
        }
      }
    }
    // Everything in later tiles lies beyond this one's exit.
    if (result.hasHit() && result.m_closestHitFraction <= s_out) return;
    if (s_out >= 1.0) return leave();
    walk.Step();
    s_in = s_out;
    // Outside the grid in the direction of travel: nothing more to find.
    if (walk.Gone(nx_, ny_)) return leave();
  }
}

}  // namespace autoscan::sim::detail

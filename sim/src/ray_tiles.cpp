#include "ray_tiles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "grid_walk.h"

namespace autoscan::sim::detail {

/// How far [m] a piece of a ray reaches past the tile or box it is cut for.
constexpr double kPieceSlack = 0.01;

/// Bodies of more separate pieces than this are listed whole (AddBody).
constexpr std::size_t kMaxPieces = 8;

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

PieceCallback::PieceCallback(const btVector3& a, const btVector3& b, double first, double last,
                             const btCollisionObject& body,
                             btCollisionWorld::RayResultCallback& closest)
    : btTriangleRaycastCallback(a, b, closest.m_flags),
      s0(first),
      s1(last),
      object(body),
      result(closest) {
  m_hitFraction =
      static_cast<btScalar>(std::min(1.0, (result.m_closestHitFraction - s0) / (s1 - s0)));
}

btScalar PieceCallback::reportHit(const btVector3& normal, btScalar fraction, int part,
                                  int triangle) {
  btCollisionWorld::LocalShapeInfo shape_info{part, triangle};
  const auto s = static_cast<btScalar>(s0 + static_cast<double>(fraction) * (s1 - s0));
  if (s >= result.m_closestHitFraction) return m_hitFraction;
  btCollisionWorld::LocalRayResult hit(&object, &shape_info, normal, s);
  // The identity transform: the mesh's frame is the world frame.
  result.addSingleResult(hit, true);
  return fraction;
}

std::optional<PieceCallback> PieceCallback::Of(const btVector3& from, const btVector3& to,
                                               double s0, double s1,
                                               const btCollisionObject& object,
                                               btCollisionWorld::RayResultCallback& result) {
  s0 = std::max(0.0, s0);
  s1 = std::min(1.0, s1);
  if (s1 <= s0 || s0 >= result.m_closestHitFraction) return std::nullopt;
  return std::optional<PieceCallback>(std::in_place, from.lerp(to, static_cast<btScalar>(s0)),
                                      from.lerp(to, static_cast<btScalar>(s1)), s0, s1, object,
                                      result);
}

void CastPiece(const btVector3& from, const btVector3& to, double s0, double s1,
               const btCollisionObject& object, const TriangleBvh& bvh,
               btCollisionWorld::RayResultCallback& result) {
  std::optional<PieceCallback> piece = PieceCallback::Of(from, to, s0, s1, object, result);
  if (piece) bvh.Cast(*piece);
}

SmallMesh::SmallMesh(std::vector<btVector3> triangle_corners)
    : corners(std::move(triangle_corners)) {
  for (std::size_t t = 0; 3 * t + 2 < corners.size(); ++t) {
    const btVector3* c = &corners[3 * t];
    const Eigen::Vector3d a(c[0].x(), c[0].y(), c[0].z()), b(c[1].x(), c[1].y(), c[1].z()),
        e(c[2].x(), c[2].y(), c[2].z());
    Eigen::Vector3d n = (b - a).cross(e - a);
    // A degenerate triangle has no plane to reject by: every piece goes to Bullet's test.
    n = n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    planes.push_back({n.x(), n.y(), n.z(), n.dot(a)});
  }
}

void CastTriangles(const btVector3& from, const btVector3& to, double s0, double s1,
                   const btCollisionObject& object, const SmallMesh& mesh,
                   btCollisionWorld::RayResultCallback& result) {
  std::optional<PieceCallback> piece = PieceCallback::Of(from, to, s0, s1, object, result);
  if (!piece) return;
  // Far beyond the rounding of the piece's ends and of Bullet's own plane test [m].
  constexpr double kPlaneSlack = 1e-4;
  const btVector3 &a = piece->m_from, &b = piece->m_to;
  std::array<btVector3, 3> triangle;
  for (std::size_t t = 0; t < mesh.planes.size(); ++t) {
    const SmallMesh::Plane& q = mesh.planes[t];
    const double da = q.nx * a.x() + q.ny * a.y() + q.nz * a.z() - q.d;
    const double db = q.nx * b.x() + q.ny * b.y() + q.nz * b.z() - q.d;
    if ((da > kPlaneSlack && db > kPlaneSlack) || (da < -kPlaneSlack && db < -kPlaneSlack)) {
      continue;
    }
    std::copy_n(mesh.corners.begin() + static_cast<long>(3 * t), 3, triangle.begin());
    piece->processTriangle(triangle.data(), 0, static_cast<int>(t));
  }
}

RayMesh::RayMesh(const std::vector<btVector3>& corners, int user_index) : bvh(corners) {
  object.setUserIndex(user_index);
  object.setCollisionFlags(object.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
}

struct RayTiles::Tile {
  std::vector<Listed> objects;
  std::vector<btVector3> corners;  // 3 per triangle, world frame, while building (none on a grid)
  std::unique_ptr<RayMesh> mesh;   // the tile's triangles (none on a grid)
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
  // On a height grid the tiles keep only their height ranges; else each its triangles' corners.
  grid_ = RayGrid::Of(mesh_W);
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
          if (!grid_) {
            p.corners.emplace_back(static_cast<btScalar>(v->x()), static_cast<btScalar>(v->y()),
                                   static_cast<btScalar>(v->z()));
          }
          p.z_lo = std::min(p.z_lo, static_cast<float>(v->z()));
          p.z_hi = std::max(p.z_hi, static_cast<float>(v->z()));
        }
      }
    }
  }
  cells_.resize(tiles_.size());
  grid_object_.setUserIndex(user_index);
  grid_object_.setCollisionFlags(grid_object_.getCollisionFlags() |
                                 btCollisionObject::CF_STATIC_OBJECT);
  for (std::size_t k = 0; k < tiles_.size(); ++k) {
    const std::unique_ptr<Tile>& p = tiles_[k];
    if (!p || p->z_lo > p->z_hi) continue;  // no triangle reaches into it
    cells_[k].z_lo = p->z_lo;
    cells_[k].z_hi = p->z_hi;
    if (grid_) {  // the tile is only a height range and a list of objects
      cells_[k].object = &grid_object_;
      continue;
    }
    p->mesh = std::make_unique<RayMesh>(p->corners, user_index);
    p->corners = {};
    cells_[k].object = &p->mesh->object;
    cells_[k].bvh = &p->mesh->bvh;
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
  AddTriangles(object, std::move(collector.corners), lo, hi);
}

void RayTiles::AddTriangles(const btCollisionObject* object, std::vector<btVector3> corners,
                            const btVector3& lo, const btVector3& hi) {
  Object o{object, lo, hi, ConvexSolid::Of(corners), nullptr, nullptr};
  if (!o.convex) {
    if (static_cast<int>(corners.size() / 3) <= kSmallMesh) {
      o.small = std::make_unique<SmallMesh>(std::move(corners));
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
  note(grid_object_.getUserIndex(), grid_ ? "grid" : "bvh");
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

void RayTiles::AddBody(const TriangleMesh& mesh_W, const btCollisionObject* object, int user_index,
                       const btVector3& lo, const btVector3& hi, double margin) {
  // Connected pieces: vertices joined by the triangles' edges (union-find).
  std::vector<std::uint32_t> root(mesh_W.vertices.size());
  for (std::uint32_t v = 0; v < root.size(); ++v) root[v] = v;
  const auto find = [&](std::uint32_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (const auto& t : mesh_W.triangles) {
    root[find(t[1])] = find(t[0]);
    root[find(t[2])] = find(t[0]);
  }
  std::vector<std::uint32_t> pieces;  // the pieces' roots, in the order of their first triangle
  for (const auto& t : mesh_W.triangles) {
    if (std::find(pieces.begin(), pieces.end(), find(t[0])) == pieces.end()) {
      pieces.push_back(find(t[0]));
      // Many pieces (a mesh file whose triangles share no vertices): one box for the body.
      if (pieces.size() > kMaxPieces) return AddObject(object, lo, hi);
    }
  }
  if (pieces.size() < 2) return AddObject(object, lo, hi);
  for (const std::uint32_t piece : pieces) {
    std::vector<btVector3> corners;
    btVector3 piece_lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), piece_hi = -piece_lo;
    for (const auto& t : mesh_W.triangles) {
      if (find(t[0]) != piece) continue;
      for (const std::uint32_t v : t) {
        const btVector3 p(static_cast<btScalar>(mesh_W.vertices[v].x()),
                          static_cast<btScalar>(mesh_W.vertices[v].y()),
                          static_cast<btScalar>(mesh_W.vertices[v].z()));
        corners.push_back(p);
        piece_lo.setMin(p);
        piece_hi.setMax(p);
      }
    }
    const btVector3 grow(static_cast<btScalar>(margin), static_cast<btScalar>(margin),
                         static_cast<btScalar>(margin));
    pieces_.push_back(std::make_unique<btCollisionObject>());
    pieces_.back()->setUserIndex(user_index);
    pieces_.back()->setCollisionFlags(pieces_.back()->getCollisionFlags() |
                                      btCollisionObject::CF_STATIC_OBJECT);
    AddTriangles(pieces_.back().get(), std::move(corners), piece_lo - grow, piece_hi + grow);
  }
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
      CastTriangles(from, to, enter - slack, exit + slack, *object.object, *object.small, result);
      return;
    }
    if (object.bvh) {
      CastPiece(from, to, enter - slack, exit + slack, *object.object, *object.bvh, result);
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
        if (cell.bvh != nullptr) {
          CastPiece(from, to, s_in - slack, s_out + slack, *cell.object, *cell.bvh, result);
        } else if (grid_) {
          grid_->CastPiece(segment, s_in - slack, s_out + slack, *cell.object, result, cell.z_lo,
                           cell.z_hi);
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

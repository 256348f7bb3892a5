#include "autoscan/sim/ray_caster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

#include "autoscan/core/thread_pool.h"
#include "autoscan/sim/world.h"
#include "bullet_world.h"
#include "ray_tiles.h"

namespace autoscan::sim {
namespace {

/// Rays per task: large enough that scheduling costs little, small enough to balance.
constexpr int kRaysPerTask = 256;

/// How far [m] the boxes that decide which bodies a ray asks reach past the bodies: beyond
/// Bullet's collision margins.
constexpr double kBoxMargin = 0.05;

/// How far from 1 the squared length of a hit's normal may be for it to count as unit: a few
/// float roundings.
constexpr btScalar kUnitSlack = 1e-6f;

btVector3 Bt(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

// Closest static hit; the same filter in both casting paths, so both see the same bodies.
struct ClosestStatic : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return static_cast<const btCollisionObject*>(proxy->m_clientObject)->isStaticObject() &&
           ClosestRayResultCallback::needsCollision(proxy);
  }
};

RayHit ToHit(const ClosestStatic& c, const BulletWorld& w) {
  RayHit hit;
  if (!c.hasHit()) return hit;
  hit.fraction = c.m_closestHitFraction;
  hit.body = w.StaticIndex(c.m_collisionObject);
  // The caster's own tests report unit normals (to float rounding); Bullet's triangle test, on
  // the exact path and the slow fallback, its edges' cross product. Only a normal that is not
  // unit yet pays for a square root and a division.
  const btVector3& n = c.m_hitNormalWorld;
  const btScalar length2 = n.length2();
  const btVector3 unit = std::abs(length2 - btScalar(1)) <= kUnitSlack ? n : n / std::sqrt(length2);
  hit.normal = {unit.x(), unit.y(), unit.z()};
  return hit;
}

// Visits the leaves of the broadphase trees that a ray's box overlaps and casts against each
// accepted body, keeping the closest hit. Mirrors btCollisionWorld::rayTest's single-ray path.
struct LeafCaster : btDbvt::ICollide {
  LeafCaster(const btVector3& from, const btVector3& to, ClosestStatic& result)
      : from_(btTransform(btQuaternion::getIdentity(), from)),
        to_(btTransform(btQuaternion::getIdentity(), to)),
        result_(result) {}
  void Process(const btDbvtNode* leaf) override {
    if (result_.m_closestHitFraction == btScalar(0)) return;
    auto* proxy = static_cast<btBroadphaseProxy*>(leaf->data);
    if (!result_.needsCollision(proxy)) return;
    auto* object = static_cast<btCollisionObject*>(proxy->m_clientObject);
    btCollisionWorld::rayTestSingle(from_, to_, object, object->getCollisionShape(),
                                    object->getWorldTransform(), result_);
  }
  btTransform from_, to_;
  ClosestStatic& result_;
};

}  // namespace

struct RayCaster::Traversal {
  Traversal(const World& w, int threads)
      : world(WorldAccess::Of(w)),
        pool(threads),
        stacks(static_cast<std::size_t>(threads)),
        asked_per_thread(static_cast<std::size_t>(threads)) {
    for (std::size_t b = 0; b < world.statics.size(); ++b) {
      const StaticBullet& body = world.statics[b];
      btVector3 min, max;
      body.object->getCollisionShape()->getAabb(body.object->getWorldTransform(), min, max);
      const Eigen::Vector3f margin = Eigen::Vector3f::Constant(static_cast<float>(kBoxMargin));
      const Box box{Eigen::Vector3f(min.x(), min.y(), min.z()) - margin,
                    Eigen::Vector3f(max.x(), max.y(), max.z()) + margin, body.object.get()};
      lo = lo.cwiseMin(box.lo);
      hi = hi.cwiseMax(box.hi);
      if (world.bodies[b].is_terrain) {
        terrain = std::make_unique<detail::RayTiles>(world.bodies[b].mesh_W, static_cast<int>(b));
      } else {
        boxes.push_back(box);
      }
    }
    // With a terrain, its tiles list the objects standing on them.
    if (terrain) {
      for (const Box& box : boxes) {
        const int b = world.StaticIndex(box.object);
        terrain->AddBody(world.bodies[static_cast<std::size_t>(b)].mesh_W, box.object, b,
                         Bt(box.lo), Bt(box.hi), kBoxMargin);
      }
      boxes.clear();
    }
  }

  // The terrain tile by tile, front to back, then each object whose box the ray crosses before
  // the closest hit so far, all within the world's bounds.
  void CastTiled(const Ray& ray, detail::RayTiles::Asked& asked, RayHit& out) const {
    float enter = 0.0f, exit = 1.0f;
    // No static body lies outside the world's bounds, so nothing beyond them can be hit.
    if (!detail::SegmentSlabs<Eigen::Vector3f, float>(ray.from, ray.to).Clip(lo, hi, enter, exit)) {
      out = RayHit{};
      return;
    }
    const Eigen::Vector3f span = ray.to - ray.from;
    const Ray piece{ray.from + span * enter, ray.from + span * exit};
    const btVector3 from = Bt(piece.from), to = Bt(piece.to);
    ClosestStatic result(from, to);
    if (terrain) terrain->Cast(from, to, result, asked);
    if (!boxes.empty()) CastBoxes(piece, result);
    out = ToHit(result, world);
    if (out.body >= 0) out.fraction = enter + out.fraction * (exit - enter);
  }

  // Without a terrain: each object whose box the piece crosses before the closest hit so far.
  void CastBoxes(const Ray& piece, ClosestStatic& result) const {
    const btVector3 from = Bt(piece.from), to = Bt(piece.to);
    const btTransform from_X(btQuaternion::getIdentity(), from);
    const btTransform to_X(btQuaternion::getIdentity(), to);
    const detail::SegmentSlabs<Eigen::Vector3f, float> slabs(piece.from, piece.to);
    for (const Box& box : boxes) {
      float box_enter = 0.0f, box_exit = 1.0f;
      if (!slabs.Clip(box.lo, box.hi, box_enter, box_exit) ||
          box_enter >= result.m_closestHitFraction) {
        continue;
      }
      btCollisionWorld::rayTestSingle(from_X, to_X, const_cast<btCollisionObject*>(box.object),
                                      box.object->getCollisionShape(),
                                      box.object->getWorldTransform(), result);
    }
  }

  void CastOne(const Ray& ray, btAlignedObjectArray<const btDbvtNode*>& stack, RayHit& out) const {
    const btVector3 from = Bt(ray.from), to = Bt(ray.to);
    ClosestStatic result(from, to);
    btVector3 direction = to - from;
    direction.normalize();
    btVector3 inverse;
    unsigned signs[3];
    for (int k = 0; k < 3; ++k) {
      inverse[k] =
          direction[k] == btScalar(0) ? btScalar(BT_LARGE_FLOAT) : btScalar(1) / direction[k];
      signs[k] = inverse[k] < 0.0 ? 1u : 0u;
    }
    const btScalar lambda_max = direction.dot(to - from);
    LeafCaster caster(from, to, result);
    const btVector3 zero(0, 0, 0);
    for (const btDbvt& tree : world.broadphase->m_sets) {
      if (tree.m_root != nullptr) {
        tree.rayTestInternal(tree.m_root, from, to, inverse, signs, lambda_max, zero, zero, stack,
                             caster);
      }
    }
    out = ToHit(result, world);
  }

  const BulletWorld& world;
  struct Box {
    Eigen::Vector3f lo, hi;
    const btCollisionObject* object;
  };
  std::vector<Box> boxes;                     // the objects' world boxes
  std::unique_ptr<detail::RayTiles> terrain;  // the terrain, tiled for rays
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  core::ThreadPool pool;
  std::vector<btAlignedObjectArray<const btDbvtNode*>> stacks;  // one traversal stack per thread
  std::vector<detail::RayTiles::Asked> asked_per_thread;        // which objects each ray asked
};

RayCaster::RayCaster(const World& world, int threads) {
  traversal_ = std::make_unique<Traversal>(world, core::ResolveThreads(threads));
}

RayCaster::~RayCaster() = default;

int RayCaster::threads() const { return traversal_->pool.size(); }

std::vector<std::string> RayCaster::BodyPaths() const {
  const std::size_t n = traversal_->world.bodies.size();
  if (traversal_->terrain) return traversal_->terrain->BodyPaths(n);
  return std::vector<std::string>(n, "bullet");  // no terrain: each body by its box, then Bullet
}

void RayCaster::Cast(const std::vector<Ray>& rays, std::vector<RayHit>& hits, Mode mode) {
  hits.resize(rays.size());
  Cast(
      static_cast<int>(rays.size()),
      [&](int begin, int end, Ray* block) {
        std::copy(rays.begin() + begin, rays.begin() + end, block);
      },
      [&](int begin, int end, const RayHit* block) {
        std::copy(block, block + (end - begin), hits.begin() + begin);
      },
      mode);
}

void RayCaster::Cast(int n, const MakeRays& make, const TakeHits& take, Mode mode) {
  const int tasks = (n + kRaysPerTask - 1) / kRaysPerTask;
  traversal_->pool.Run(tasks, [&](int task, int thread) {
    auto& stack = traversal_->stacks[static_cast<std::size_t>(thread)];
    const int begin = task * kRaysPerTask, end = std::min(n, begin + kRaysPerTask);
    std::array<Ray, kRaysPerTask> rays;
    std::array<RayHit, kRaysPerTask> hits;
    make(begin, end, rays.data());
    for (int i = 0; i < end - begin; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (mode == Mode::kExact) {
        traversal_->CastOne(rays[k], stack, hits[k]);
      } else {
        traversal_->CastTiled(
            rays[k], traversal_->asked_per_thread[static_cast<std::size_t>(thread)], hits[k]);
      }
    }
    take(begin, end, hits.data());
  });
}

void RayCaster::CastWithCollisionWorld(const std::vector<Ray>& rays,
                                       std::vector<RayHit>& hits) const {
  hits.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const btVector3 from = Bt(rays[i].from), to = Bt(rays[i].to);
    ClosestStatic result(from, to);
    traversal_->world.dynamics->rayTest(from, to, result);
    hits[i] = ToHit(result, traversal_->world);
  }
}

}  // namespace autoscan::sim

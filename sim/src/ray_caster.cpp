#include "autoscan/sim/ray_caster.h"

#include <algorithm>
#include <array>
#include <thread>

#include "autoscan/sim/world.h"
#include "bullet_world.h"
#include "thread_pool.h"

namespace autoscan::sim {
namespace {

/// Rays per task: large enough that scheduling costs little, small enough to balance.
constexpr int kRaysPerTask = 256;
/// Ends of the pieces a segmented ray is cast in [m] (DESIGN.md: 0-12, 12-40, 40-200 m measured
/// 1.35 M rays/s on 2 threads against 0.97 M whole).
constexpr std::array<float, 3> kSegmentEnds = {12.0f, 40.0f, 1e30f};

btVector3 Bt(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

// Closest static hit; the same filter in both casting paths, so both see the same bodies.
struct ClosestStatic : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    return static_cast<const btCollisionObject*>(proxy->m_clientObject)->isStaticObject() &&
           ClosestRayResultCallback::needsCollision(proxy);
  }
};

RayHit ToHit(const ClosestStatic& c, const World::Impl& w) {
  RayHit hit;
  if (!c.hasHit()) return hit;
  hit.fraction = c.m_closestHitFraction;
  hit.body = w.StaticIndex(c.m_collisionObject);
  const btVector3 n = c.m_hitNormalWorld.normalized();
  hit.normal = {n.x(), n.y(), n.z()};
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

struct RayCaster::Impl {
  Impl(const World& w, int threads)
      : world(w.impl()), pool(threads), stacks(static_cast<std::size_t>(threads)) {
    for (const WorldBody& body : w.bodies()) {
      for (const Eigen::Vector3d& v : body.mesh_W.vertices) {
        lo = lo.cwiseMin(v.cast<float>());
        hi = hi.cwiseMax(v.cast<float>());
      }
    }
    lo.array() -= 0.05f;  // beyond Bullet's collision margins
    hi.array() += 0.05f;
  }

  // The part [enter, exit] (as fractions) of a ray inside the static world's bounds (slab test);
  // false when it misses them. No static body lies outside, so nothing beyond can be hit.
  bool ClipToWorld(const Ray& ray, float& enter, float& exit) const {
    enter = 0.0f;
    exit = 1.0f;
    for (int k = 0; k < 3; ++k) {
      const float d = ray.to[k] - ray.from[k];
      if (d == 0.0f) {
        if (ray.from[k] < lo[k] || ray.from[k] > hi[k]) return false;
        continue;
      }
      float a = (lo[k] - ray.from[k]) / d, b = (hi[k] - ray.from[k]) / d;
      if (a > b) std::swap(a, b);
      enter = std::max(enter, a);
      exit = std::min(exit, b);
    }
    return enter <= exit;
  }

  void CastSegmented(const Ray& ray, btAlignedObjectArray<const btDbvtNode*>& stack,
                     RayHit& out) const {
    const Eigen::Vector3f span = ray.to - ray.from;
    const float length = span.norm();
    float enter = 0.0f, exit = 1.0f;
    if (!ClipToWorld(ray, enter, exit)) {
      out = RayHit{};
      return;
    }
    float start = enter * length;
    const float last = exit * length;
    for (const float end : kSegmentEnds) {
      const float stop = std::min(end, last);
      if (stop <= start) continue;
      const Ray piece{ray.from + span * (start / length), ray.from + span * (stop / length)};
      CastOne(piece, stack, out);
      if (out.body >= 0 || stop >= last) {
        if (out.body >= 0) out.fraction = (start + out.fraction * (stop - start)) / length;
        return;
      }
      start = stop;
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

  const World::Impl& world;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  detail::ThreadPool pool;
  std::vector<btAlignedObjectArray<const btDbvtNode*>> stacks;  // one traversal stack per thread
};

RayCaster::RayCaster(const World& world, int threads) {
  const int n =
      threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  impl_ = std::make_unique<Impl>(world, n);
}

RayCaster::~RayCaster() = default;

int RayCaster::threads() const { return impl_->pool.size(); }

void RayCaster::Cast(const std::vector<Ray>& rays, std::vector<RayHit>& hits, Mode mode) {
  hits.resize(rays.size());
  const int n = static_cast<int>(rays.size());
  const int tasks = (n + kRaysPerTask - 1) / kRaysPerTask;
  impl_->pool.Run(tasks, [&](int task, int thread) {
    auto& stack = impl_->stacks[static_cast<std::size_t>(thread)];
    const int end = std::min(n, (task + 1) * kRaysPerTask);
    for (int i = task * kRaysPerTask; i < end; ++i) {
      if (mode == Mode::kExact) {
        impl_->CastOne(rays[i], stack, hits[i]);
      } else {
        impl_->CastSegmented(rays[i], stack, hits[i]);
      }
    }
  });
}

void RayCaster::CastWithCollisionWorld(const std::vector<Ray>& rays,
                                       std::vector<RayHit>& hits) const {
  hits.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const btVector3 from = Bt(rays[i].from), to = Bt(rays[i].to);
    ClosestStatic result(from, to);
    impl_->world.dynamics->rayTest(from, to, result);
    hits[i] = ToHit(result, impl_->world);
  }
}

}  // namespace autoscan::sim

#pragma once
/// Parallel ray casts against a World's static bodies (terrain and objects; robots excluded).

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace autoscan::sim {

class World;

/// A segment to cast, world frame [m].
struct Ray {
  Eigen::Vector3f from = Eigen::Vector3f::Zero();
  Eigen::Vector3f to = Eigen::Vector3f::Zero();
};

/// The closest hit of a ray; `body` < 0 when it hit nothing.
struct RayHit {
  float fraction = 1.0f;                             // along from -> to, in [0, 1]
  int body = -1;                                     // index into World::bodies()
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // surface normal at the hit, unit
};

/// Casts batches of rays over the threads of a pool. Debian's Bullet is built without
/// BT_THREADSAFE, so btCollisionWorld::rayTest shares one traversal stack between callers and
/// returns wrong hits from two threads. This caster walks the broadphase's two trees with its
/// own stack per thread (btDbvt::rayTestInternal, as btDbvtBroadphase does) and asks each
/// candidate body with btCollisionWorld::rayTestSingle, which keeps all its state on the caller's
/// stack. The result is identical to btCollisionWorld::rayTest, whatever the thread count.
class RayCaster {
 public:
  /// `threads` <= 0 uses every core of the machine.
  RayCaster(const World& world, int threads);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  int threads() const;
  /// How the tiled mode casts each body, by index into World::bodies(): "grid", "faces",
  /// "triangles" or "bvh" (the fast paths; docs/worlds.md), "bullet" (Bullet's own ray test on
  /// the body, the slow path), pieces joined by "+".
  std::vector<std::string> BodyPaths() const;
  /// How rays are walked.
  enum class Mode {
    /// Each ray whole: bit-identical to btCollisionWorld::rayTest.
    kExact,
    /// The terrain cut into 5 m tiles visited front to back under the ray and skipped when the
    /// ray passes above or below them, the terrain walked cell by cell inside them, stopping
    /// after the first tile that hits; objects by their boxes, skipped when they start beyond
    /// the closest hit; all clipped to the world's bounds (docs/sensors.md). Bullet's tree walks
    /// do not shorten a ray as hits are found, so this visits far fewer nodes. The same body is
    /// hit; the range differs from kExact only by float rounding (below 0.1 mm at 200 m), but
    /// for rays grazing an edge within Bullet's edge tolerance.
    kTiled,
  };

  /// hits[i] = closest static hit of rays[i]; `hits` is resized to match (reuse it to avoid
  /// allocations). The world must not be stepped meanwhile. The result does not depend on the
  /// thread count, bit for bit.
  void Cast(const std::vector<Ray>& rays, std::vector<RayHit>& hits, Mode mode = Mode::kTiled);
  /// Fills rays[0 .. end - begin) with rays begin .. end - 1.
  using MakeRays = std::function<void(int begin, int end, Ray* rays)>;
  /// Receives hits[0 .. end - begin), the hits of rays begin .. end - 1.
  using TakeHits = std::function<void(int begin, int end, const RayHit* hits)>;
  /// Casts rays 0 .. n-1 over the pool in blocks: each block's rays are made by `make` and its
  /// hits handed to `take`, both on the thread that casts it, so that per-ray work before and
  /// after the cast runs in parallel too (one call per block, not per ray, keeps that work
  /// inlined). Calls for different blocks run concurrently: each may write only what belongs to
  /// its own rays. The same results whatever the thread count.
  void Cast(int n, const MakeRays& make, const TakeHits& take, Mode mode = Mode::kTiled);
  /// The same through btCollisionWorld::rayTest on one thread: the reference and the baseline.
  void CastWithCollisionWorld(const std::vector<Ray>& rays, std::vector<RayHit>& hits) const;

 private:
  struct Traversal;  // the trees, tiles and per-thread stacks
  std::unique_ptr<Traversal> traversal_;
};

}  // namespace autoscan::sim

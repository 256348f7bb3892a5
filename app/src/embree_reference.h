#pragma once
// Embree 3 as the yardstick of `autoscan bench lidar`: what one core can do on the same
// triangles, one ray at a time (rtcIntersect1). Only the benchmark uses it; the simulator casts
// against its Bullet shapes.

#include <memory>
#include <vector>

#include "autoscan/sim/ray_caster.h"
#include "autoscan/sim/world.h"

namespace autoscan::app {

class EmbreeReference {
 public:
  /// Every static body's triangles, one Embree geometry each, built on one thread.
  explicit EmbreeReference(const sim::World& world);
  ~EmbreeReference();
  EmbreeReference(const EmbreeReference&) = delete;
  EmbreeReference& operator=(const EmbreeReference&) = delete;

  /// hits[i] = the closest hit of rays[i] (fraction along it and the body), on this thread.
  void Cast(const std::vector<sim::Ray>& rays, std::vector<sim::RayHit>& hits) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace autoscan::app

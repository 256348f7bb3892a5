#pragma once
// Bullet state of a World, shared inside autoscan::sim (Vehicle adds its bodies here).

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "autoscan/sim/world.h"

namespace autoscan::sim {

/// Bullet objects of one static world body. The mesh arrays stay alive as long as the shape.
struct StaticBullet {
  std::vector<int> indices;         // 3 per triangle
  std::vector<btScalar> positions;  // 3 per vertex, world frame
  std::unique_ptr<btTriangleIndexVertexArray> arrays;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  std::unique_ptr<struct btTriangleInfoMap> edge_info;
  std::unique_ptr<btCollisionObject> object;
};

struct World::BulletState {
  WorldSpec spec;
  std::vector<WorldBody> bodies;
  std::vector<StaticBullet> statics;  // parallel to bodies
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics;
  Bounds3 terrain_bounds;  // of bodies[0]
  double step = 1.0 / 240.0;
  double time = 0.0;

  /// First hit of a ray on the static bodies (all when `only` is null, else that one).
  std::optional<btVector3> CastStatic(const btVector3& from, const btVector3& to,
                                      const btCollisionObject* only = nullptr) const;
  /// Index of the static body an object belongs to, or -1 for robot bodies.
  int StaticIndex(const btCollisionObject* object) const;
};

/// The simulator's own code reaches a World's Bullet state through this friend of World.
struct WorldAccess {
  using State = World::BulletState;
  static State& Of(World& world) { return *world.bullet_; }
  static const State& Of(const World& world) { return *world.bullet_; }
};
using BulletWorld = WorldAccess::State;

inline btVector3 ToBt(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
inline Eigen::Vector3d ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btTransform ToBt(const Eigen::Isometry3d& X);
Eigen::Isometry3d ToEigen(const btTransform& X);

}  // namespace autoscan::sim

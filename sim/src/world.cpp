#include "autoscan/sim/world.h"

#include <BulletCollision/CollisionDispatch/btInternalEdgeUtility.h>

#include <sstream>

#include "autoscan/core/pose.h"
#include "autoscan/sim/errors.h"
#include "bullet_world.h"
#include "tyre_contact.h"

namespace autoscan::sim {
namespace {

/// Longest triangle edge on surfaces the robot drives over [m]: wheels crossing the long
/// diagonal of a big two-triangle quad get a sideways kick from Bullet's contact.
constexpr double kMaxDriveableEdge = 1.0;

/// Sequential-impulse iterations per step: Bullet's default of 10 lets a parked robot creep on
/// side slopes; 15 holds it (see kCrossInertiaGain in vehicle.cpp) and keeps 150x real time.
constexpr int kSolverIterations = 15;

// The terrain's friction zones, when it has some, hang from its collision object (a wheel's
// body points at its tyre instead: tyre_contact.h).
const std::vector<FrictionZone>* ZonesOf(const btCollisionObject* object) {
  if (!object->isStaticObject()) return nullptr;
  return static_cast<const std::vector<FrictionZone>*>(object->getUserPointer());
}

// Inside a friction zone the contact's friction is the other body's times the zone's, as Bullet
// combines two bodies' frictions (btManifoldResult::calculateCombinedFriction) everywhere else.
void ApplyFrictionZones(btManifoldPoint& cp, const btCollisionObject* a,
                        const btCollisionObject* b) {
  const std::vector<FrictionZone>* zones = ZonesOf(a);
  const btCollisionObject* other = b;
  if (zones == nullptr) {
    zones = ZonesOf(b);
    other = a;
  }
  if (zones == nullptr) return;
  const btVector3& p = cp.getPositionWorldOnB();
  for (const FrictionZone& zone : *zones) {
    if (PolygonContains(zone.polygon, {p.x(), p.y()})) {
      cp.m_combinedFriction = other->getFriction() * static_cast<btScalar>(zone.friction);
      return;
    }
  }
}

// Bullet calls this for every contact point it adds or refreshes on a static body. It smooths
// contacts on the internal edges of triangle meshes, so that wheels rolling across a shared edge
// do not get a kick from the neighbouring triangle's edge normal, and applies friction zones.
bool OnContactPoint(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int part0, int index0,
                    const btCollisionObjectWrapper* w1, int part1, int index1) {
  if (w1->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE) {
    btAdjustInternalEdgeContacts(cp, w1, w0, part1, index1);
  } else if (w0->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE) {
    btAdjustInternalEdgeContacts(cp, w0, w1, part0, index0);
  }
  ApplyFrictionZones(cp, w0->getCollisionObject(), w1->getCollisionObject());
  return true;
}

TriangleMesh TerrainMesh(const TerrainSpec& t) {
  switch (t.kind) {
    case TerrainSpec::Kind::kPlane: {
      // Tiled so that no triangle edge is long (see kMaxDriveableEdge).
      HeightfieldParams flat;
      flat.size_x = t.plane_size.x();
      flat.size_y = t.plane_size.y();
      flat.resolution =
          std::min({kMaxDriveableEdge / std::sqrt(2.0), 0.5 * flat.size_x, 0.5 * flat.size_y});
      flat.relief = 0.0;
      TriangleMesh mesh = Heightfield(flat).ToMesh();
      if (!t.position.isZero() || !t.rpy.isZero()) {
        TransformMesh(mesh, core::MakePose(t.position, t.rpy));
      }
      return mesh;
    }
    case TerrainSpec::Kind::kHeightfield:
      return Heightfield(t.heightfield).ToMesh();
    case TerrainSpec::Kind::kHeightmap:
      // Cells wider than the drivable edge are split bilinearly (the same surface, finer).
      return GridMesh(RefineGrid(LoadHeightmap(t.heightmap), kMaxDriveableEdge / std::sqrt(2.0)));
    case TerrainSpec::Kind::kMesh: {
      TriangleMesh mesh = LoadMesh(t.mesh_path, t.mesh_import);
      TransformMesh(mesh, core::MakePose(t.position, t.rpy));
      return mesh;
    }
  }
  return {};
}

// Object surface in its own frame: origin at the base point the world file places.
TriangleMesh ObjectMesh(const ObjectSpec& o) {
  switch (o.type) {
    case ObjectSpec::Type::kBox: {
      TriangleMesh m = MakeBox(o.size);
      TransformMesh(m, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5 * o.size.z())));
      return m;
    }
    case ObjectSpec::Type::kCylinder: {
      TriangleMesh m = MakeCylinder(o.radius, o.height);
      TransformMesh(m, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5 * o.height)));
      return m;
    }
    case ObjectSpec::Type::kSphere: {
      TriangleMesh m = MakeSphere(o.radius);
      TransformMesh(m, Eigen::Isometry3d(Eigen::Translation3d(0, 0, o.radius)));
      return m;
    }
    case ObjectSpec::Type::kTree: {
      // Trunk to 40 % of the height, conical crown from 30 % to the top.
      const double trunk_height = 0.4 * o.height;
      TriangleMesh m = MakeCylinder(o.trunk_radius, trunk_height, 10);
      TransformMesh(m, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5 * trunk_height)));
      TriangleMesh crown = MakeCone(o.radius, 0.7 * o.height, 16);
      TransformMesh(crown, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.3 * o.height)));
      AppendMesh(m, crown);
      return m;
    }
    case ObjectSpec::Type::kWall: {
      TriangleMesh m = MakeBox({o.length, o.thickness, o.height});
      TransformMesh(m, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5 * o.height)));
      return m;
    }
    case ObjectSpec::Type::kRamp:
      return Subdivide(MakeRamp(o.length, o.width, o.slope, o.top_length), kMaxDriveableEdge);
    case ObjectSpec::Type::kMesh:
      return LoadMesh(o.mesh_path, o.mesh_import);
  }
  return {};
}

void BuildStatic(const WorldBody& body, int index, StaticBullet& out) {
  out.positions.reserve(body.mesh_W.vertices.size() * 3);
  for (const Eigen::Vector3d& v : body.mesh_W.vertices) {
    for (int k = 0; k < 3; ++k) out.positions.push_back(static_cast<btScalar>(v[k]));
  }
  out.indices.reserve(body.mesh_W.triangles.size() * 3);
  for (const auto& t : body.mesh_W.triangles) {
    for (int k = 0; k < 3; ++k) out.indices.push_back(static_cast<int>(t[k]));
  }
  out.arrays = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(body.mesh_W.triangles.size()), out.indices.data(), 3 * sizeof(int),
      static_cast<int>(body.mesh_W.vertices.size()), out.positions.data(), 3 * sizeof(btScalar));
  // Unquantized BVH: ray casts measured 10 % faster (bench lidar) for twice the node memory.
  out.shape = std::make_unique<btBvhTriangleMeshShape>(out.arrays.get(), false, true);
  out.edge_info = std::make_unique<btTriangleInfoMap>();
  btGenerateInternalEdgeInfo(out.shape.get(), out.edge_info.get());
  out.object = std::make_unique<btCollisionObject>();
  out.object->setCollisionShape(out.shape.get());
  out.object->setFriction(static_cast<btScalar>(body.friction));
  out.object->setRestitution(0);
  out.object->setUserIndex(index);
  out.object->setCollisionFlags(out.object->getCollisionFlags() |
                                btCollisionObject::CF_STATIC_OBJECT |
                                btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
}

}  // namespace

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     ToBt(Eigen::Vector3d(X.translation())));
}

Eigen::Isometry3d ToEigen(const btTransform& X) {
  const btQuaternion q = X.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

std::optional<btVector3> BulletWorld::CastStatic(const btVector3& from, const btVector3& to,
                                                 const btCollisionObject* only) const {
  struct Callback : btCollisionWorld::ClosestRayResultCallback {
    Callback(const btVector3& a, const btVector3& b, const btCollisionObject* o)
        : ClosestRayResultCallback(a, b), only_(o) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
      const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      if (only_ != nullptr) return object == only_;
      return object->isStaticObject();
    }
    const btCollisionObject* only_;
  } callback(from, to, only);
  dynamics->rayTest(from, to, callback);
  if (!callback.hasHit()) return std::nullopt;
  return callback.m_hitPointWorld;
}

int BulletWorld::StaticIndex(const btCollisionObject* object) const {
  // Static bodies carry their index (BuildStatic); robot bodies keep Bullet's default of -1.
  return object->isStaticObject() ? object->getUserIndex() : -1;
}

World::World(const WorldSpec& spec) : bullet_(std::make_unique<BulletState>()) {
  BulletState& w = *bullet_;
  w.spec = spec;
  w.step = 1.0 / spec.physics.step_hz;
  w.configuration = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.configuration.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<TyreContactSolver>();
  w.dynamics = std::make_unique<btDiscreteDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(),
                                                         w.solver.get(), w.configuration.get());
  w.dynamics->setGravity(btVector3(0, 0, static_cast<btScalar>(-spec.physics.gravity)));
  w.dynamics->getSolverInfo().m_numIterations = kSolverIterations;
  // Bullet's one global hook, set once for every world (several run at once on threads).
  static const bool hooked = (gContactAddedCallback = &OnContactPoint, true);
  (void)hooked;

  WorldBody terrain;
  terrain.name = "terrain";
  terrain.semantic = SemanticClass::kGround;
  terrain.friction = spec.terrain.friction;
  terrain.is_terrain = true;
  terrain.mesh_W = TerrainMesh(spec.terrain);
  w.terrain_bounds = ComputeBounds(terrain.mesh_W);
  w.bodies.push_back(std::move(terrain));
  w.statics.resize(1);
  BuildStatic(w.bodies[0], 0, w.statics[0]);
  if (!w.spec.terrain.zones.empty()) w.statics[0].object->setUserPointer(&w.spec.terrain.zones);
  w.dynamics->addCollisionObject(w.statics[0].object.get());

  for (const ObjectSpec& o : spec.objects) {
    Eigen::Vector3d p = o.position;
    if (!o.absolute_z) {
      const std::optional<double> ground = TerrainHeight(p.x(), p.y());
      if (!ground) {
        std::ostringstream msg;
        msg << spec.file << ": object '" << o.name << "' at (" << p.x() << ", " << p.y()
            << ") is off the terrain; move it inside the terrain or set absolute: true";
        throw InputError(msg.str());
      }
      p.z() += *ground;
    }
    WorldBody body;
    body.name = o.name;
    body.semantic = o.semantic;
    body.friction = o.friction;
    body.mesh_W = ObjectMesh(o);
    TransformMesh(body.mesh_W, core::MakePose(p, o.rpy));
    w.bodies.push_back(std::move(body));
  }
  w.statics.resize(w.bodies.size());
  for (std::size_t i = 1; i < w.bodies.size(); ++i) {
    BuildStatic(w.bodies[i], static_cast<int>(i), w.statics[i]);
    w.dynamics->addCollisionObject(w.statics[i].object.get());
  }
}

World::~World() {
  if (bullet_ && bullet_->dynamics) {
    for (StaticBullet& s : bullet_->statics) {
      if (s.object) bullet_->dynamics->removeCollisionObject(s.object.get());
    }
  }
}

const WorldSpec& World::spec() const { return bullet_->spec; }
const std::vector<WorldBody>& World::bodies() const { return bullet_->bodies; }
double World::step() const { return bullet_->step; }
double World::time() const { return bullet_->time; }

std::optional<double> World::TerrainHeight(double x, double y) const {
  const Bounds3 b = TerrainBounds();
  const btVector3 from(static_cast<btScalar>(x), static_cast<btScalar>(y),
                       static_cast<btScalar>(b.max.z() + 10.0));
  const btVector3 to(static_cast<btScalar>(x), static_cast<btScalar>(y),
                     static_cast<btScalar>(b.min.z() - 10.0));
  const auto hit = bullet_->CastStatic(from, to, bullet_->statics[0].object.get());
  if (!hit) return std::nullopt;
  return hit->z();
}

Bounds3 World::TerrainBounds() const { return bullet_->terrain_bounds; }

std::size_t World::TriangleCount() const {
  std::size_t n = 0;
  for (const WorldBody& b : bullet_->bodies) n += b.mesh_W.triangles.size();
  return n;
}

void World::Step() {
  bullet_->dynamics->stepSimulation(static_cast<btScalar>(bullet_->step), 1,
                                    static_cast<btScalar>(bullet_->step));
  bullet_->time += bullet_->step;
}

}  // namespace autoscan::sim

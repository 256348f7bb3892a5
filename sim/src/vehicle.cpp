#include "autoscan/sim/vehicle.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "autoscan/sim/errors.h"
#include "autoscan/sim/world.h"
#include "bullet_world.h"
#include "tyre_contact.h"
#include "vehicle_build.h"

namespace autoscan::sim {
namespace {

/// Clearance between the lowest wheel point and the terrain at spawn [m]: enough to start
/// every wheel out of contact, small enough that the drop settles within a fraction of 1 s.
constexpr double kSpawnClearance = 0.02;
/// A contact deeper than this at spawn counts as overlapping [m].
constexpr double kSpawnOverlap = 0.002;

/// Gain on a wheel's inertia about its non-spin axes. The hinge holds those axes; a light wheel
/// under a heavy chassis makes the iterative solver let the wheel roll sideways, which shows as
/// a robot creeping down a side slope at rest (1 cm/s on `hills` at gain 1, 0.2 mm/s at 10).
/// Spin inertia, and so driving, is unchanged.
constexpr double kCrossInertiaGain = 10.0;

// Solid cylinder inertia about its centre, spin axis z (across axes scaled) [kg m^2].
btVector3 CylinderInertia(double mass, double radius, double width) {
  const double spin = 0.5 * mass * radius * radius;
  const double across = kCrossInertiaGain * mass * (3.0 * radius * radius + width * width) / 12.0;
  return {static_cast<btScalar>(across), static_cast<btScalar>(across),
          static_cast<btScalar>(spin)};
}

std::unique_ptr<btCollisionShape> MakeShape(const Geometry& g, const std::string& link,
                                            const std::string& source) {
  switch (g.type) {
    case Geometry::Type::kBox:
      return std::make_unique<btBoxShape>(ToBt(0.5 * g.size));
    case Geometry::Type::kCylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(g.radius),
                                                          static_cast<btScalar>(g.radius),
                                                          static_cast<btScalar>(0.5 * g.length)));
    case Geometry::Type::kSphere:
      return std::make_unique<btSphereShape>(static_cast<btScalar>(g.radius));
    case Geometry::Type::kMesh: {
      if (!g.mesh) {
        throw InputError(source + ": link '" + link + "': collision mesh '" + g.mesh_uri +
                         "' was not loaded");
      }
      // A moving body needs a convex shape: use the hull of the mesh.
      std::vector<btScalar> coords;
      for (const Eigen::Vector3d& v : g.mesh->vertices) {
        for (int k = 0; k < 3; ++k) coords.push_back(static_cast<btScalar>(v[k]));
      }
      btConvexHullComputer hull;
      hull.compute(coords.data(), 3 * sizeof(btScalar), static_cast<int>(g.mesh->vertices.size()),
                   0, 0);
      auto shape = std::make_unique<btConvexHullShape>();
      for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
      shape->recalcLocalAabb();
      return shape;
    }
  }
  return nullptr;
}

// Refuses a spawn inside or through an object: surface contacts of each body, then a parity
// test (odd hits straight up) for a body wholly inside a closed object.
void CheckSpawnClear(const World& world, btDiscreteDynamicsWorld& dynamics,
                     const std::vector<std::pair<btRigidBody*, Eigen::Vector3d>>& probes,
                     const core::Pose2& pose) {
  const BulletWorld& wi = WorldAccess::Of(world);
  struct Overlap : btCollisionWorld::ContactResultCallback {
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      // Only contacts with the static world count: the robot's own bodies touch each other.
      const btCollisionObject* oa = a->getCollisionObject();
      const btCollisionObject* ob = b->getCollisionObject();
      if (hit == nullptr && cp.getDistance() < -kSpawnOverlap &&
          oa->isStaticObject() != ob->isStaticObject()) {
        hit = oa->isStaticObject() ? oa : ob;
      }
      return 0;
    }
    const btCollisionObject* hit = nullptr;
  };
  const Bounds3 tb = world.TerrainBounds();
  for (const auto& [body, p_W] : probes) {
    Overlap overlap;
    dynamics.contactTest(body, overlap);
    int index = overlap.hit ? wi.StaticIndex(overlap.hit) : -1;
    for (std::size_t s = 1; index < 0 && s < wi.statics.size(); ++s) {
      btCollisionWorld::AllHitsRayResultCallback up(
          ToBt(p_W), ToBt(Eigen::Vector3d(p_W.x(), p_W.y(), tb.max.z() + 1e3)));
      dynamics.rayTestSingle(btTransform(btQuaternion::getIdentity(), ToBt(p_W)),
                             btTransform(btQuaternion::getIdentity(), up.m_rayToWorld),
                             wi.statics[s].object.get(), wi.statics[s].shape.get(),
                             wi.statics[s].object->getWorldTransform(), up);
      if (up.m_hitFractions.size() % 2 == 1) index = static_cast<int>(s);
    }
    if (index >= 0) {
      const std::string in_the_way =
          index == 0 ? "the terrain"
                     : "object '" + wi.bodies[static_cast<std::size_t>(index)].name + "'";
      std::ostringstream msg;
      msg << world.spec().file << ": robot.spawn (" << pose.x << ", " << pose.y << "): the robot "
          << (index == 0 ? "cuts into the terrain (too rough here)" : "overlaps " + in_the_way)
          << "; choose a spawn in the open";
      throw SpawnError(msg.str(), in_the_way);
    }
  }
}

/// The largest standing tyre deflection accepted, as a fraction of the wheel radius.
constexpr double kMaxStandingDeflection = 0.1;
/// The Husky's standing deflection with the default stiffness [m], suggested to other robots.
constexpr double kHuskyStandingDeflection = 0.0045;

// A tyre that sinks more than kMaxStandingDeflection of the wheel's radius under the robot's own
// weight is a stiffness meant for a lighter robot (the default is the Husky's): refused, with the
// stiffness that would give the Husky's deflection.
void CheckTyreDeflection(const std::string& world_file, const std::string& robot,
                         const TyreContact& tyre, double wheel_radius) {
  if (tyre.stiffness <= 0.0) return;
  const double deflection = tyre.nominal_load / tyre.stiffness;
  if (deflection <= kMaxStandingDeflection * wheel_radius) return;
  std::ostringstream msg;
  msg << world_file << ": robot.drive.tyre_stiffness " << tyre.stiffness
      << " N/m sinks the tyres of robot '" << robot << "' " << deflection << " m under its "
      << tyre.nominal_load << " N per wheel, more than a tenth of the wheel radius " << wheel_radius
      << " m; set robot.drive.tyre_stiffness to about "
      << std::lround(tyre.nominal_load / kHuskyStandingDeflection) << " ("
      << 1e3 * kHuskyStandingDeflection << " mm, as the Husky's)";
  throw InputError(msg.str());
}

}  // namespace

const core::ParamTable<VehicleParams>& VehicleParamTable() {
  using P = VehicleParams;
  using core::Range;
  static const auto table =
      core::ParamTable<P>()
          .Add("effective_track", &P::effective_track, "m", Range::Positive(),
               "track width B_eff mapping yaw rate to wheel speeds (skid steer slips: wider "
               "than the wheels' 0.5708 m)",
               "ours: measured by `autoscan calibrate worlds/flat.yaml --wheel-speed 0.5` (turn "
               "in place, B_eff = 2 v_wheel / yaw rate; the wheel speeds of a 1.1 rad/s turn): "
               "0.90 at 0.25 m/s, 0.97 at 1 m/s")
          .Add("max_wheel_torque", &P::max_wheel_torque, "N m", Range::Positive(),
               "largest torque a wheel motor applies",
               "ours: 46 kg on a 30 deg slope needs 46 x 9.81 x sin 30 x 0.1651 / 4 = 9.3 N m "
               "per wheel; 20 leaves margin")
          .Add("max_speed", &P::max_speed, "m/s", Range::Positive(), "top forward speed",
               "Clearpath Husky datasheet: 1.0 m/s")
          .Add("max_yaw_rate", &P::max_yaw_rate, "rad/s", Range::Positive(), "largest yaw rate",
               "husky_control: 2.0 rad/s")
          .Add("max_linear_accel", &P::max_linear_accel, "m/s^2", Range::Positive(),
               "linear acceleration limit", "husky_control: 3.0 m/s^2")
          .Add("max_angular_accel", &P::max_angular_accel, "rad/s^2", Range::Positive(),
               "angular acceleration limit", "husky_control: 6.0 rad/s^2")
          .Add("wheel_friction", &P::wheel_friction, "", Range::NonNegative(),
               "wheel-ground friction coefficient (Bullet multiplies it with the ground's)",
               "ours: rubber on soil, 1.0")
          .Add("tyre_stiffness", &P::tyre_stiffness, "N/m", Range::NonNegative(),
               "each tyre's normal spring against the ground; 0: Bullet's rigid contact (the "
               "plant before 2026-12-24, four rigid wheels sharing their load as the solver "
               "converges, which changes with the physics rate)",
               "ours: 4.5 mm of deflection of the 13 in pneumatic tyre under the Husky's 113 N per "
               "wheel (no published figure found); the plant's sensitivity to it: "
               "docs/results.md#tyre-contact-2026-12-24")
          .Add("tyre_damping", &P::tyre_damping, "N s/m", Range::NonNegative(),
               "each tyre's normal damper beside the spring",
               "ours: 0.65 of critical damping of a quarter of the Husky (11.5 kg) on 25 kN/m")
          .Add("stiction_speed", &P::stiction_speed, "m/s", Range::NonNegative(),
               "slip speed at which a tyre's friction reaches mu N (it grows in proportion "
               "below); a parked robot creeps down a slope of angle a at stiction_speed sin a / "
               "mu; 0: Bullet's rigid friction with anchors",
               "ours: 10 % slip at 0.5 m/s, where tyre slip curves on firm ground peak (J. Y. "
               "Wong, Theory of Ground Vehicles: 10-20 %)")
          .Add("command_latency", &P::command_latency, "s", Range::Closed(0, 10),
               "delay from a command to the wheel motors (a controller's loop, a bus); 0: at once",
               "ours: 0, the simulated motors take a command at the next step; a plant setting "
               "to tune a tracker against, docs/worlds.md")
          .Add("payload_mass", &P::payload_mass, "kg", Range::Closed(0, 500),
               "a load fixed to the chassis, a point mass at payload_x, _y, _z; 0: none",
               "Clearpath Husky datasheet: 75 kg maximum payload")
          .Add("payload_x", &P::payload_x, "m", Range::Closed(-5, 5),
               "the payload's centre of mass forward of the root link", "ours: 0, centred")
          .Add("payload_y", &P::payload_y, "m", Range::Closed(-5, 5),
               "the payload's centre of mass left of the root link", "ours: 0, centred")
          .Add("payload_z", &P::payload_z, "m", Range::Closed(-5, 5),
               "the payload's centre of mass above the root link",
               "ours: 0.3, a load on the top plate (0.2475 m up in robots/husky/husky.urdf)")
          .Add("max_step", &P::max_step, "m", Range::Positive(),
               "highest step (kerb, root, rock edge) a planner may drive over; anything higher "
               "than this above the ground around it is an obstacle",
               "ours: measured driving straight at a box step: the simulated Husky climbs 0.08 m "
               "from 0.3 m/s, 0.10 m from 0.5 m/s, 0.12 m at 1 m/s, and stalls at 0.08 m at 0.2 "
               "m/s (its base is 0.132 m up: Clearpath's 130 mm ground clearance)")
          .Add("max_slope_deg", &P::max_slope_deg, "deg", Range::OpenClosed(0.0, 60.0),
               "steepest slope a planner may drive up or down",
               "ours: tests/sim/vehicle_behaviour_test.cpp: climbs 10, 20 and 30 deg ramps, "
               "fails 50 deg");
  return table;
}

void VehicleParams::Validate() const { VehicleParamTable().Validate(*this, "robot.drive."); }

WheelSpeeds WheelSpeedsFromTwist(const Twist& twist, double effective_track, double wheel_radius) {
  return {(twist.v - 0.5 * twist.w * effective_track) / wheel_radius,
          (twist.v + 0.5 * twist.w * effective_track) / wheel_radius};
}

Twist TwistFromWheelSpeeds(const WheelSpeeds& wheels, double effective_track, double wheel_radius) {
  return {0.5 * wheel_radius * (wheels.left + wheels.right),
          wheel_radius * (wheels.right - wheels.left) / effective_track};
}

struct Vehicle::Bodies {
  struct Wheel {
    std::unique_ptr<btSphereShape> shape;
    std::unique_ptr<btRigidBody> body;
    std::unique_ptr<btHingeConstraint> hinge;
    std::unique_ptr<btJointFeedback> feedback =
        std::make_unique<btJointFeedback>();                 // stable address for Bullet
    Eigen::Isometry3d X_RW = Eigen::Isometry3d::Identity();  // wheel body frame in root frame
    double sign = 1.0;  // +1 when positive spin about the body z axis drives forward
  };
  explicit Bodies(World& w) : world(w), dynamics(*WorldAccess::Of(w).dynamics) {}
  ~Bodies() {
    for (Wheel& wheel : wheels) {
      if (wheel.hinge) dynamics.removeConstraint(wheel.hinge.get());
      if (wheel.body) dynamics.removeRigidBody(wheel.body.get());
    }
    if (chassis) dynamics.removeRigidBody(chassis.get());
  }
  bool IsRobot(const btCollisionObject* o) const {
    if (o == chassis.get()) return true;
    return std::any_of(wheels.begin(), wheels.end(),
                       [o](const Wheel& w) { return w.body.get() == o; });
  }

  World& world;
  btDiscreteDynamicsWorld& dynamics;
  std::vector<std::unique_ptr<btCollisionShape>> chassis_parts;
  std::unique_ptr<btCompoundShape> chassis_shape;
  std::unique_ptr<btRigidBody> chassis;
  double chassis_mass = 0.0;
  TyreContact tyre;  // every wheel's, pointed at by the wheels' bodies (tyre_contact.h)
  Eigen::Isometry3d X_PR = Eigen::Isometry3d::Identity();  // root link in chassis body frame
  std::vector<Wheel> wheels;
};

Vehicle::Vehicle(World& world, const RobotModel& model, const VehicleParams& params)
    : bodies_(std::make_unique<Bodies>(world)), model_(model), params_(params) {}

Vehicle::~Vehicle() = default;

double Vehicle::mass() const {
  double m = bodies_->chassis_mass;
  for (const WheelInfo& w : wheels_) m += w.mass;
  return m;
}

std::unique_ptr<Vehicle> Vehicle::Spawn(World& world, const RobotModel& model,
                                        const VehicleParams& params, const core::Pose2& pose,
                                        SpawnCheck check) {
  params.Validate();
  const std::string& src = model.source_file;
  const std::vector<const Joint*> wheel_joints = model.WheelJoints();
  if (wheel_joints.empty()) {
    throw InputError(src + ": robot '" + model.name +
                     "' has no wheels: autoscan drives the continuous joints as skid-steer "
                     "wheels; declare each wheel joint with type=\"continuous\"");
  }
  std::unique_ptr<Vehicle> vehicle(new Vehicle(world, model, params));
  Bodies& im = *vehicle->bodies_;

  const std::set<std::string> wheel_links = detail::WheelSubtreeLinks(model, wheel_joints);
  std::vector<Inertial> payload;
  if (params.payload_mass > 0.0) {
    Inertial load;
    load.mass = params.payload_mass;
    load.X_LI.translation() = Eigen::Vector3d(params.payload_x, params.payload_y, params.payload_z);
    payload.push_back(load);
  }
  const detail::ChassisMass chassis = detail::ComputeChassisMass(model, wheel_links, payload);
  const double mass = chassis.mass;
  const Eigen::Vector3d com = chassis.X_RP.translation();
  const Eigen::Isometry3d& X_RP = chassis.X_RP;
  const Eigen::Vector3d& principal = chassis.principal;
  im.X_PR = X_RP.inverse();
  im.chassis_mass = mass;

  im.chassis_shape = std::make_unique<btCompoundShape>();
  for (const Link& l : model.links) {
    if (wheel_links.count(l.name)) continue;
    const Eigen::Isometry3d X_PL = im.X_PR * model.LinkPoseInRoot(l.name);
    for (const LinkElement& e : l.collisions) {
      im.chassis_parts.push_back(MakeShape(e.geometry, l.name, src));
      im.chassis_shape->addChildShape(ToBt(X_PL * e.X_LE), im.chassis_parts.back().get());
    }
  }
  if (im.chassis_parts.empty()) {
    throw InputError(src + ": the chassis has no collision geometry; add a <collision> to link '" +
                     model.root_link + "'");
  }

  for (const Joint* j : wheel_joints) {
    Bodies::Wheel wheel;
    vehicle->wheels_.push_back(detail::DescribeWheel(model, *j, wheel.X_RW, wheel.sign));
    im.wheels.push_back(std::move(wheel));
  }
  double radius_sum = 0.0;
  for (const WheelInfo& w : vehicle->wheels_) radius_sum += w.radius;
  vehicle->wheel_radius_ = radius_sum / static_cast<double>(vehicle->wheels_.size());

  const Eigen::Isometry3d X_WR =
      detail::PlaceOnTerrain(world, vehicle->wheels_, pose, kSpawnClearance);

  // Bodies.
  const btTransform X_WP = ToBt(X_WR * X_RP);
  im.chassis = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
      static_cast<btScalar>(mass), nullptr, im.chassis_shape.get(), ToBt(principal)));
  im.chassis->setWorldTransform(X_WP);
  im.chassis->setFriction(0.5);
  im.chassis->setRestitution(0);
  im.chassis->setActivationState(DISABLE_DEACTIVATION);
  im.dynamics.addRigidBody(im.chassis.get());
  for (std::size_t i = 0; i < im.wheels.size(); ++i) {
    Bodies::Wheel& wheel = im.wheels[i];
    const WheelInfo& info = vehicle->wheels_[i];
    // The tyre collides as a sphere of its radius: Bullet's sphere-triangle contact is exact and
    // smooth, about twice as fast as a cylinder's GJK contacts and steadier when turning in
    // place. It reaches (radius - width / 2) further sideways than the tyre (0.108 m on the
    // Husky), which only matters when a wheel brushes a wall.
    wheel.shape = std::make_unique<btSphereShape>(static_cast<btScalar>(info.radius));
    wheel.body = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
        static_cast<btScalar>(info.mass), nullptr, wheel.shape.get(),
        CylinderInertia(info.mass, info.radius, info.width)));
    wheel.body->setWorldTransform(ToBt(X_WR * wheel.X_RW));
    wheel.body->setFriction(static_cast<btScalar>(params.wheel_friction));
    wheel.body->setRollingFriction(0);
    wheel.body->setRestitution(0);
    wheel.body->setActivationState(DISABLE_DEACTIVATION);
    wheel.body->setUserPointer(&im.tyre);
    // With Bullet's rigid friction, anchors keep a standing wheel's contact in place, so a robot
    // parked on a side slope does not creep (velocity-level friction drifts without them).
    if (params.stiction_speed == 0.0) {
      wheel.body->setCollisionFlags(wheel.body->getCollisionFlags() |
                                    btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    }
    im.dynamics.addRigidBody(wheel.body.get());
    const btTransform frame_in_chassis = ToBt(im.X_PR * wheel.X_RW);
    wheel.hinge = std::make_unique<btHingeConstraint>(*im.chassis, *wheel.body, frame_in_chassis,
                                                      btTransform::getIdentity(), false);
    wheel.hinge->setJointFeedback(wheel.feedback.get());
    wheel.hinge->enableFeedback(true);
    im.dynamics.addConstraint(wheel.hinge.get(), true);
  }

  im.tyre = {
      params.tyre_stiffness, params.tyre_damping, params.stiction_speed,
      vehicle->mass() * world.spec().physics.gravity / static_cast<double>(im.wheels.size())};
  CheckTyreDeflection(world.spec().file, model.name, im.tyre, vehicle->wheel_radius_);
  if (params.stiction_speed > 0.0)
    im.dynamics.getSolverInfo().m_solverMode |= kTyreFrictionSolverModes;

  std::vector<std::pair<btRigidBody*, Eigen::Vector3d>> probes = {{im.chassis.get(), X_WR * com}};
  for (std::size_t i = 0; i < im.wheels.size(); ++i) {
    probes.emplace_back(im.wheels[i].body.get(), X_WR * vehicle->wheels_[i].p_RC);
  }
  if (check == SpawnCheck::kClearOfTheWorld) CheckSpawnClear(world, im.dynamics, probes, pose);

  vehicle->state_.wheel_speed.assign(im.wheels.size(), 0.0);
  vehicle->state_.wheel_torque.assign(im.wheels.size(), 0.0);
  vehicle->state_.wheel_angle.assign(im.wheels.size(), 0.0);
  vehicle->state_.odometry = pose;
  vehicle->state_.X_WR = X_WR;
  return vehicle;
}

void Vehicle::SetCommand(const Twist& command) {
  Twist t;
  t.v =
      std::isfinite(command.v) ? std::clamp(command.v, -params_.max_speed, params_.max_speed) : 0.0;
  t.w = std::isfinite(command.w)
            ? std::clamp(command.w, -params_.max_yaw_rate, params_.max_yaw_rate)
            : 0.0;
  if (params_.command_latency > 0.0) {
    sent_.emplace_back(clock_ + params_.command_latency, t);
  } else {
    target_ = t;
  }
}

void Vehicle::Apply(double dt) {
  // Commands whose latency has passed reach the motors, the latest last.
  while (!sent_.empty() && sent_.front().first <= clock_ + 1e-9) {
    target_ = sent_.front().second;
    sent_.pop_front();
  }
  clock_ += dt;
  Twist& cmd = state_.command;
  const double dv = params_.max_linear_accel * dt;
  const double dw = params_.max_angular_accel * dt;
  cmd.v += std::clamp(target_.v - cmd.v, -dv, dv);
  cmd.w += std::clamp(target_.w - cmd.w, -dw, dw);
  const WheelSpeeds ws = WheelSpeedsFromTwist(cmd, params_.effective_track, wheel_radius_);
  bodies_->tyre.holding = ws.left == 0.0 && ws.right == 0.0;
  const auto max_impulse = static_cast<btScalar>(params_.max_wheel_torque * dt);
  for (std::size_t i = 0; i < bodies_->wheels.size(); ++i) {
    Bodies::Wheel& wheel = bodies_->wheels[i];
    const double forward = wheels_[i].left ? ws.left : ws.right;
    // Bullet's hinge motor sets the speed of the chassis relative to the wheel: negate.
    wheel.hinge->enableAngularMotor(true, static_cast<btScalar>(-wheel.sign * forward),
                                    max_impulse);
  }
}

void Vehicle::Measure(double dt) {
  Bodies& im = *bodies_;
  const Eigen::Isometry3d X_WP = ToEigen(im.chassis->getWorldTransform());
  const Eigen::Isometry3d X_WR = X_WP * im.X_PR;
  const Eigen::Vector3d w_W = ToEigen(im.chassis->getAngularVelocity());
  const Eigen::Vector3d v_P = ToEigen(im.chassis->getLinearVelocity());
  const Eigen::Vector3d x_W = X_WR.linear().col(0);

  state_.distance += (X_WR.translation() - state_.X_WR.translation()).norm();
  state_.X_WR = X_WR;
  state_.w_W = w_W;
  state_.v_W = v_P + w_W.cross(X_WR.translation() - X_WP.translation());
  state_.forward_speed = state_.v_W.dot(x_W);
  state_.yaw_rate = w_W.z();
  state_.upright = X_WR.linear()(2, 2) > 0.0;

  double slip = 0.0;
  double left_sum = 0.0, right_sum = 0.0;
  int left_n = 0, right_n = 0;
  for (std::size_t i = 0; i < im.wheels.size(); ++i) {
    const Bodies::Wheel& wheel = im.wheels[i];
    const Eigen::Vector3d axis_W = X_WR.linear() * wheel.X_RW.linear().col(2);
    const double spin = (ToEigen(wheel.body->getAngularVelocity()) - w_W).dot(axis_W) * wheel.sign;
    const double torque = ToEigen(wheel.feedback->m_appliedTorqueBodyB).dot(axis_W) * wheel.sign;
    state_.wheel_speed[i] = spin;
    state_.wheel_torque[i] = torque;
    state_.wheel_angle[i] += spin * dt;
    state_.energy += std::abs(torque * spin) * dt;
    const Eigen::Vector3d p_W = X_WR * wheels_[i].p_RC;
    const double v_contact = (v_P + w_W.cross(p_W - X_WP.translation())).dot(x_W);
    slip += std::abs(spin * wheels_[i].radius - v_contact);
    (wheels_[i].left ? left_sum : right_sum) += spin;
    (wheels_[i].left ? left_n : right_n) += 1;
  }
  state_.slip = slip / static_cast<double>(im.wheels.size());

  const WheelSpeeds mean = {left_n ? left_sum / left_n : 0.0, right_n ? right_sum / right_n : 0.0};
  const Twist odom = TwistFromWheelSpeeds(mean, params_.effective_track, wheel_radius_);
  core::Pose2& o = state_.odometry;
  const double mid_yaw = o.yaw + 0.5 * odom.w * dt;
  o.x += odom.v * std::cos(mid_yaw) * dt;
  o.y += odom.v * std::sin(mid_yaw) * dt;
  o.yaw = core::WrapAngle(o.yaw + odom.w * dt);

  double depth = 0.0;
  state_.touching.clear();
  btDispatcher& dispatcher = *im.dynamics.getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool robot0 = im.IsRobot(manifold->getBody0());
    const bool robot1 = im.IsRobot(manifold->getBody1());
    if (robot0 == robot1) continue;
    bool touches = false;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const double distance = manifold->getContactPoint(c).getDistance();
      depth = std::max(depth, -distance);
      touches = touches || distance <= 0.0;
    }
    const int body =
        WorldAccess::Of(im.world).StaticIndex(robot0 ? manifold->getBody1() : manifold->getBody0());
    if (touches && body >= 0 &&
        im.world.bodies()[static_cast<std::size_t>(body)].semantic != SemanticClass::kGround &&
        std::find(state_.touching.begin(), state_.touching.end(), body) == state_.touching.end()) {
      state_.touching.push_back(body);
    }
  }
  state_.max_penetration = depth;
}

}  // namespace autoscan::sim

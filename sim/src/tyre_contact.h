#pragma once
// The wheels' contact with the ground: a compliant tyre and regularised Coulomb friction, set on
// Bullet's contact points before each solve (docs/robot.md#tyre-contact).

#include <btBulletDynamicsCommon.h>

#include <utility>
#include <vector>

namespace autoscan::sim {

/// One wheel's tyre. A wheel's rigid body points at its TyreContact (setUserPointer); no other
/// dynamic body carries a user pointer.
struct TyreContact {
  double stiffness = 0.0;       // [N/m] normal spring of the tyre, 0: Bullet's rigid contact
  double damping = 0.0;         // [N s/m] normal damper beside the spring
  double stiction_speed = 0.0;  // [m/s] slip speed at which friction reaches mu N, 0: rigid
  double nominal_load = 0.0;    // [N] the wheel's share of the robot's weight
  bool holding = false;         // the motors hold the wheels still: static friction
};

/// How much slower a held tyre slips than a rolling one under the same force: Coulomb's static
/// friction, so that a parked robot stays put on a slope (it creeps at stiction_speed sin(slope)
/// / mu while rolling, 1 cm/s on a 12 degree slope; a hundredth of that held).
constexpr double kHeldStictionFactor = 0.01;

/// The tyre of a collision object, or null when it is not a wheel.
const TyreContact* TyreOf(const btCollisionObject* object);

/// Bullet's sequential-impulse solver with each wheel contact made a tyre: a spring and damper
/// along the normal (Bullet's contact stiffness and damping, solved implicitly) and friction
/// F = -c v along the slip up to mu N, c = mu N_nominal / stiction_speed, as softened friction
/// rows. Both hold whatever the step, which Bullet's rigid contact does not (four rigid wheels on
/// uneven ground share their load as the solver happens to converge).
class TyreContactSolver : public btSequentialImpulseConstraintSolver {
 public:
  btScalar solveGroup(btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds,
                      int num_manifolds, btTypedConstraint** constraints, int num_constraints,
                      const btContactSolverInfo& info, btIDebugDraw* draw,
                      btDispatcher* dispatcher) override;

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int num_bodies,
                                        btPersistentManifold** manifolds, int num_manifolds,
                                        btTypedConstraint** constraints, int num_constraints,
                                        const btContactSolverInfo& info,
                                        btIDebugDraw* draw) override;

 private:
  // This solve's tyre contact points and the friction damping c [N s/m] of each.
  std::vector<std::pair<const btManifoldPoint*, double>> damping_;
};

/// The solver mode regularised friction needs (set on a world that has a tyre with a stiction
/// speed): two friction rows per contact, the first along the slip, so that c v acts along the
/// slip in any direction.
constexpr int kTyreFrictionSolverModes = SOLVER_USE_2_FRICTION_DIRECTIONS;

}  // namespace autoscan::sim

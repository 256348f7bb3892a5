#include "tyre_contact.h"

#include <algorithm>

namespace autoscan::sim {
namespace {

// Sets the tyre's normal spring and damper on the manifold's points and returns the friction's
// damping coefficient c [N s/m] each point carries: the tyre's shared among its touching points.
double PrepareTyre(btPersistentManifold& manifold, const TyreContact& tyre) {
  int touching = 0;
  for (int i = 0; i < manifold.getNumContacts(); ++i) {
    touching += manifold.getContactPoint(i).getDistance() <= 0 ? 1 : 0;
  }
  const double share = 1.0 / std::max(touching, 1);
  if (tyre.stiffness > 0.0) {
    for (int i = 0; i < manifold.getNumContacts(); ++i) {
      btManifoldPoint& cp = manifold.getContactPoint(i);
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
      cp.m_combinedContactStiffness1 = static_cast<btScalar>(tyre.stiffness * share);
      cp.m_combinedContactDamping1 = static_cast<btScalar>(tyre.damping * share);
    }
  }
  if (tyre.stiction_speed <= 0.0) return 0.0;
  const double stiction =
      tyre.holding ? tyre.stiction_speed * kHeldStictionFactor : tyre.stiction_speed;
  return tyre.nominal_load / stiction * share;  // times the point's mu
}

}  // namespace

const TyreContact* TyreOf(const btCollisionObject* object) {
  if (object == nullptr || object->isStaticOrKinematicObject()) return nullptr;
  return static_cast<const TyreContact*>(object->getUserPointer());
}

btScalar TyreContactSolver::solveGroup(btCollisionObject** bodies, int num_bodies,
                                       btPersistentManifold** manifolds, int num_manifolds,
                                       btTypedConstraint** constraints, int num_constraints,
                                       const btContactSolverInfo& info, btIDebugDraw* draw,
                                       btDispatcher* dispatcher) {
  damping_.clear();
  for (int m = 0; m < num_manifolds; ++m) {
    btPersistentManifold& manifold = *manifolds[m];
    const TyreContact* tyre = TyreOf(manifold.getBody0());
    if (tyre == nullptr) tyre = TyreOf(manifold.getBody1());
    if (tyre == nullptr || (tyre->stiffness <= 0.0 && tyre->stiction_speed <= 0.0)) continue;
    const double c = PrepareTyre(manifold, *tyre);
    if (c <= 0.0) continue;
    for (int i = 0; i < manifold.getNumContacts(); ++i) {
      const btManifoldPoint& cp = manifold.getContactPoint(i);
      damping_.emplace_back(&cp, c * cp.m_combinedFriction);
    }
  }
  return btSequentialImpulseConstraintSolver::solveGroup(bodies, num_bodies, manifolds,
                                                         num_manifolds, constraints,
                                                         num_constraints, info, draw, dispatcher);
}

btScalar TyreContactSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int num_bodies, btPersistentManifold** manifolds, int num_manifolds,
    btTypedConstraint** constraints, int num_constraints, const btContactSolverInfo& info,
    btIDebugDraw* draw) {
  const btScalar result = btSequentialImpulseConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info, draw);
  if (damping_.empty()) return result;
  for (int f = 0; f < m_tmpSolverContactFrictionConstraintPool.size(); ++f) {
    btSolverConstraint& row = m_tmpSolverContactFrictionConstraintPool[f];
    const btSolverConstraint& contact = m_tmpSolverContactConstraintPool[row.m_frictionIndex];
    const auto* point = static_cast<const btManifoldPoint*>(contact.m_originalContactPoint);
    const auto found = std::find_if(damping_.begin(), damping_.end(),
                                    [point](const auto& d) { return d.first == point; });
    if (found == damping_.end()) continue;
    // Soften the row as Bullet softens a contact row: with mixing m = 1 / (c dt) it settles where
    // J v + m lambda = 0, a friction impulse lambda = -c dt v (up to mu N), whatever dt; the row's
    // inverse effective mass gains m, its right-hand side scales to match.
    const btScalar mixing = static_cast<btScalar>(1.0 / (found->second * info.m_timeStep));
    const btScalar rigid = row.m_jacDiagABInv;
    row.m_jacDiagABInv = btScalar(1) / (btScalar(1) / rigid + mixing);
    row.m_rhs *= row.m_jacDiagABInv / rigid;
    row.m_cfm = mixing * row.m_jacDiagABInv;
  }
  return result;
}

}  // namespace autoscan::sim

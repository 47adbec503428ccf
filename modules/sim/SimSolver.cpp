#include "modules/sim/SimSolver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

#include "modules/sim/MassMatrix.h"

namespace splkit {

namespace {

// Contact-point options whose rows this solver does not build (Bullet's conversion handles them).
constexpr int kUnhandledPointFlags = BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP |
                                     BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING | BT_CONTACT_FLAG_FRICTION_ANCHOR;
constexpr int kUnhandledSolverModes = SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_USE_ARTICULATED_WARMSTARTING;

}  // namespace

void SimSolver::addMassMatrix(const btMultiBody* body, const MassMatrix* mass) {
  removeMassMatrix(body);
  masses_.emplace_back(body, mass);
}

void SimSolver::removeMassMatrix(const btMultiBody* body) {
  std::erase_if(masses_, [body](const auto& m) { return m.first == body; });
}

const MassMatrix* SimSolver::massOf(const btMultiBody* body) const {
  for (const auto& [b, m] : masses_) {
    if (b == body) return m;
  }
  return nullptr;
}

void SimSolver::convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) {
  if ((info.m_solverMode & kUnhandledSolverModes) != 0) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, count, info);
    return;
  }
  // As Bullet's own: the manifolds in order, then the multibody constraints' rows (not warm-started in
  // these solver modes).
  for (int i = 0; i < count; ++i) {
    btPersistentManifold* manifold = manifolds[i];
    if (convertRobotContact(manifold, info)) continue;
    if (btMultiBodyLinkCollider::upcast(manifold->getBody0()) == nullptr &&
        btMultiBodyLinkCollider::upcast(manifold->getBody1()) == nullptr) {
      convertContact(manifold, info);
    } else {
      convertMultiBodyContact(manifold, info);
    }
  }
  for (int i = 0; i < m_tmpNumMultiBodyConstraints; ++i) {
    m_data.m_solverBodyPool = &m_tmpSolverBodyPool;
    m_data.m_fixedBodyId = m_fixedBodyId;
    m_tmpMultiBodyConstraints[i]->createConstraintRows(m_multiBodyNonContactConstraints, m_data, info);
  }
  for (int i = 0; i < m_multiBodyNonContactConstraints.size(); ++i)
    m_multiBodyNonContactConstraints[i].m_appliedImpulse = 0.0;
}

bool SimSolver::convertRobotContact(btPersistentManifold* manifold, const btContactSolverInfo& info) {
  if (masses_.empty()) return false;
  const btMultiBodyLinkCollider* fcA = btMultiBodyLinkCollider::upcast(manifold->getBody0());
  const btMultiBodyLinkCollider* fcB = btMultiBodyLinkCollider::upcast(manifold->getBody1());
  if ((fcA == nullptr) == (fcB == nullptr)) return false;  // none or two multibodies
  const bool robotIsA = fcA != nullptr;
  const btMultiBodyLinkCollider* robot = robotIsA ? fcA : fcB;
  const MassMatrix* mass = massOf(robot->m_multiBody);
  auto* other = const_cast<btCollisionObject*>(robotIsA ? manifold->getBody1() : manifold->getBody0());
  if (mass == nullptr || !other->isStaticObject()) return false;
  auto* colA = const_cast<btCollisionObject*>(manifold->getBody0());
  auto* colB = const_cast<btCollisionObject*>(manifold->getBody1());
  if (colA->hasAnisotropicFriction() || colB->hasAnisotropicFriction()) return false;
  for (int j = 0; j < manifold->getNumContacts(); ++j) {
    const btManifoldPoint& cp = manifold->getContactPoint(j);
    if ((cp.m_contactPointFlags & kUnhandledPointFlags) != 0 || cp.m_combinedRollingFriction > 0 ||
        cp.m_combinedSpinningFriction > 0) {
      return false;
    }
  }
  const RobotSide side{robot->m_multiBody, robot->m_link, mass, robotIsA,
                       getOrInitSolverBody(*other, info.m_timeStep)};
  for (int j = 0; j < manifold->getNumContacts(); ++j) {
    btManifoldPoint& cp = manifold->getContactPoint(j);
    if (!(cp.getDistance() <= manifold->getContactProcessingThreshold())) {
      cp.m_appliedImpulse = 0;  // out of reach: nothing to warm-start from
      cp.m_prevRHS = 0;
      continue;
    }
    const int normalIndex = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal = m_multiBodyNormalContactConstraints.expandNonInitializing();
    setupRow(normal, cp.m_normalWorldOnB, cp, side, info, false);
    normal.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();
    btPlaneSpace1(cp.m_normalWorldOnB, cp.m_lateralFrictionDir1, cp.m_lateralFrictionDir2);
    cp.m_lateralFrictionDir1.normalize();
    cp.m_lateralFrictionDir2.normalize();
    const int directions = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0 ? 2 : 1;
    for (int d = 0; d < directions; ++d) {
      btMultiBodySolverConstraint& friction = m_multiBodyFrictionContactConstraints.expandNonInitializing();
      setupRow(friction, d == 0 ? cp.m_lateralFrictionDir1 : cp.m_lateralFrictionDir2, cp, side, info, true);
      friction.m_frictionIndex = normalIndex;
    }
    if (directions == 2 && (info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION) != 0)
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
  }
  return true;
}

void SimSolver::setupRow(btMultiBodySolverConstraint& row, const btVector3& normal, btManifoldPoint& cp,
                         const RobotSide& robot, const btContactSolverInfo& info, bool friction) {
  // The row Bullet's setupMultiBodyContactConstraint builds for a multibody against a static body in
  // these solver modes, with the response from the mass matrix.
  btMultiBody* mb = robot.body;
  const int ndof = 6 + mb->getNumDofs();
  row.m_orgConstraint = nullptr;
  row.m_orgDofIndex = -1;
  row.m_originalContactPoint = &cp;
  row.m_solverBodyIdA = robot.isA ? -1 : robot.otherId;
  row.m_solverBodyIdB = robot.isA ? robot.otherId : -1;
  row.m_multiBodyA = robot.isA ? mb : nullptr;
  row.m_multiBodyB = robot.isA ? nullptr : mb;
  row.m_linkA = robot.isA ? robot.link : -1;
  row.m_linkB = robot.isA ? -1 : robot.link;
  const double dt = info.m_timeStep;
  const double cfm = (friction ? info.m_frictionCFM : info.m_globalCfm) / dt;
  const double erp = friction ? info.m_frictionERP : info.m_erp2;

  // Robot side: Jacobian along the normal as seen from it (+normal on A, -normal on B).
  const btVector3& position = robot.isA ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
  const btVector3 centre =
      robot.link < 0 ? mb->getBasePos() : mb->getLink(robot.link).m_cachedWorldTransform.getOrigin();
  const btVector3 torqueAxis = (position - centre).cross(normal);
  int velocities = mb->getCompanionId();
  if (velocities < 0) {
    velocities = m_data.m_deltaVelocities.size();
    mb->setCompanionId(velocities);
    m_data.m_deltaVelocities.resize(velocities + ndof, 0.0);
  }
  const int jacobian = m_data.m_jacobians.size();
  m_data.m_jacobians.resize(jacobian + ndof, 0.0);
  m_data.m_deltaVelocitiesUnitImpulse.resize(jacobian + ndof, 0.0);
  double* jac = &m_data.m_jacobians[jacobian];
  double* response = &m_data.m_deltaVelocitiesUnitImpulse[jacobian];
  mb->fillContactJacobianMultiDof(robot.link, position, robot.isA ? normal : -normal, jac, m_data.scratch_r,
                                  m_data.scratch_v, m_data.scratch_m);
  robot.mass->solve(jac, response);
  double denominator = 0.0, relativeVelocity = 0.0;
  const double* v = mb->getVelocityVector();
  for (int i = 0; i < ndof; ++i) {
    denominator += jac[i] * response[i];
    relativeVelocity += v[i] * jac[i];
  }

  // Static side: no response and no velocity, but the solver reads its vectors, so they are set.
  const btSolverBody& other = m_tmpSolverBodyPool[robot.otherId];
  const btVector3& otherPosition = robot.isA ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA();
  const btVector3 otherTorqueAxis = (otherPosition - other.getWorldTransform().getOrigin()).cross(normal);
  const btVector3 zero(0, 0, 0);
  if (robot.isA) {
    row.m_deltaVelAindex = velocities;
    row.m_jacAindex = jacobian;
    row.m_relpos1CrossNormal = torqueAxis;
    row.m_contactNormal1 = normal;
    row.m_angularComponentA = zero;
    row.m_relpos2CrossNormal = -otherTorqueAxis;
    row.m_contactNormal2 = -normal;
    row.m_angularComponentB = zero;
  } else {
    row.m_deltaVelBindex = velocities;
    row.m_jacBindex = jacobian;
    row.m_relpos1CrossNormal = otherTorqueAxis;
    row.m_contactNormal1 = normal;
    row.m_angularComponentA = zero;
    row.m_relpos2CrossNormal = -torqueAxis;
    row.m_contactNormal2 = -normal;
    row.m_angularComponentB = zero;
  }

  const double d = denominator + cfm;
  row.m_jacDiagABInv = d > SIMD_EPSILON ? info.m_sor / d : 0.0;
  row.m_friction = cp.m_combinedFriction;
  double velocityError = -relativeVelocity, positionalError = 0.0;
  if (friction) {
    row.m_lowerLimit = -row.m_friction;
    row.m_upperLimit = row.m_friction;
  } else {
    const double restitution =
        std::max(0.0, static_cast<double>(restitutionCurve(relativeVelocity, cp.m_combinedRestitution,
                                                           info.m_restitutionVelocityThreshold)));
    velocityError += restitution;
    const double distance = cp.getDistance() + info.m_linearSlop;
    if (distance > 0) {
      velocityError -= distance / dt;  // speculative: may close the gap within the step, no more
    } else {
      positionalError = -distance * erp / dt;
    }
    row.m_lowerLimit = 0.0;
    row.m_upperLimit = 1e10;
  }
  row.m_rhs = (positionalError + velocityError) * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0.0;
  row.m_cfm = cfm * row.m_jacDiagABInv;
  row.m_appliedImpulse = 0.0;
  row.m_appliedPushImpulse = 0.0;
}

}  // namespace splkit

#include "modules/sim/SimSolver.h"

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "modules/sim/Kernels.h"
#include "modules/sim/MassMatrix.h"

namespace splkit {

namespace {

// Contact-point options whose rows this solver does not build (Bullet's conversion handles them).
constexpr int kUnhandledPointFlags = BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP |
                                     BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING;
constexpr int kUnhandledSolverModes =
    SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_USE_ARTICULATED_WARMSTARTING;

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

void SimSolver::convertContacts(btPersistentManifold** manifolds, int count,
                                const btContactSolverInfo& info) {
  if ((info.m_solverMode & kUnhandledSolverModes) != 0) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, count, info);
    return;
  }
  nonContactRows_.clear();  // rebuilt at the first iteration, once the rows are complete
  normalRows_.clear();
  frictionRows_.clear();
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
  RobotSide side{robot->m_multiBody, robot->m_link, mass, robotIsA,
                 getOrInitSolverBody(*other, info.m_timeStep)};
  int points = 0;
  for (int j = 0; j < manifold->getNumContacts(); ++j)
    points += manifold->getContactPoint(j).getDistance() <= manifold->getContactProcessingThreshold() ? 1 : 0;
  if (points >= 2) buildBasis(side);  // 6 passes instead of 3 per point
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

void SimSolver::buildBasis(RobotSide& robot) {
  const int ndof = 6 + robot.body->getNumDofs();
  basis_.resize(static_cast<std::size_t>(12 * ndof));
  robot.mass->wrenchBasis(robot.link, basis_.data(), basis_.data() + 6 * ndof);
  robot.basis = basis_.data();
}

void SimSolver::setupRow(btMultiBodySolverConstraint& row, const btVector3& normal, btManifoldPoint& cp,
                         const RobotSide& robot, const btContactSolverInfo& info, bool friction) {
  // The row Bullet's setupMultiBodyContactConstraint builds for a multibody against a static body in
  // these solver modes, with the response from the mass matrix.
  btMultiBody* mb = robot.body;
  row.m_orgConstraint = nullptr;
  row.m_orgDofIndex = -1;
  row.m_originalContactPoint = &cp;
  row.m_solverBodyIdA = robot.isA ? -1 : robot.otherId;
  row.m_solverBodyIdB = robot.isA ? robot.otherId : -1;
  row.m_multiBodyA = robot.isA ? mb : nullptr;
  row.m_multiBodyB = robot.isA ? nullptr : mb;
  row.m_linkA = robot.isA ? robot.link : -1;
  row.m_linkB = robot.isA ? -1 : robot.link;

  // Robot side: Jacobian along the normal as seen from it (+normal on A, -normal on B).
  const btVector3& position = robot.isA ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
  const Eigen::Vector3d& com = robot.mass->centreOfMass(robot.link);  // the basis's reference point
  const btVector3 centre(com.x(), com.y(), com.z());
  const btVector3 torqueAxis = (position - centre).cross(normal);
  const RowJacobian jacobian = robotJacobian(robot, position, centre, normal);

  // Static side: no response and no velocity, but the solver reads its vectors, so they are set.
  const btSolverBody& other = m_tmpSolverBodyPool[robot.otherId];
  const btVector3& otherPosition = robot.isA ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA();
  const btVector3 otherTorqueAxis = (otherPosition - other.getWorldTransform().getOrigin()).cross(normal);
  (robot.isA ? row.m_deltaVelAindex : row.m_deltaVelBindex) = jacobian.velocities;
  (robot.isA ? row.m_jacAindex : row.m_jacBindex) = jacobian.jacobian;
  row.m_relpos1CrossNormal = robot.isA ? torqueAxis : otherTorqueAxis;
  row.m_relpos2CrossNormal = -(robot.isA ? otherTorqueAxis : torqueAxis);
  row.m_contactNormal1 = normal;
  row.m_contactNormal2 = -normal;
  row.m_angularComponentA = row.m_angularComponentB = btVector3(0, 0, 0);
  setRowTarget(row, cp, info, friction, jacobian.denominator, jacobian.relativeVelocity);
}

SimSolver::RowJacobian SimSolver::robotJacobian(const RobotSide& robot, const btVector3& position,
                                                const btVector3& centre, const btVector3& normal) {
  btMultiBody* mb = robot.body;
  const int ndof = 6 + mb->getNumDofs();
  RowJacobian out;
  out.velocities = mb->getCompanionId();
  if (out.velocities < 0) {
    out.velocities = m_data.m_deltaVelocities.size();
    mb->setCompanionId(out.velocities);
    m_data.m_deltaVelocities.resize(out.velocities + ndof, 0.0);
  }
  out.jacobian = m_data.m_jacobians.size();
  // Both written whole below (the basis combination, or pointForce's own fill): no zeroing first.
  m_data.m_jacobians.resizeNoInitialize(out.jacobian + ndof);
  m_data.m_deltaVelocitiesUnitImpulse.resizeNoInitialize(out.jacobian + ndof);
  double* jac = &m_data.m_jacobians[out.jacobian];
  double* response = &m_data.m_deltaVelocitiesUnitImpulse[out.jacobian];
  const btVector3 direction = robot.isA ? normal : -normal;
  if (robot.basis != nullptr) {
    // d . v(p) = ((p - c) x d) . omega + d . v(c): six weights on the basis rows.
    const btVector3 arm = (position - centre).cross(direction);
    const double w[6] = {arm.x(), arm.y(), arm.z(), direction.x(), direction.y(), direction.z()};
    combineSix(ndof, robot.basis, w, jac);
    combineSix(ndof, robot.basis + 6 * ndof, w, response);
  } else {
    // Not Bullet's fillContactJacobianMultiDof: it reads caches of Bullet's articulated-body pass,
    // which robots that touch only static bodies skip (see SimWorld).
    robot.mass->pointForce(robot.link, {position.x(), position.y(), position.z()},
                           {direction.x(), direction.y(), direction.z()}, jac, response);
  }
  const double* v = mb->getVelocityVector();
  for (int i = 0; i < ndof; ++i) {
    out.denominator += jac[i] * response[i];
    out.relativeVelocity += v[i] * jac[i];
  }
  return out;
}

void SimSolver::setRowTarget(btMultiBodySolverConstraint& row, const btManifoldPoint& cp,
                             const btContactSolverInfo& info, bool friction, double denominator,
                             double relativeVelocity) {
  const double dt = info.m_timeStep;
  const double cfm = (friction ? info.m_frictionCFM : info.m_globalCfm) / dt;
  const double erp = friction ? info.m_frictionERP : info.m_erp2;
  const double d = denominator + cfm;
  row.m_jacDiagABInv = d > SIMD_EPSILON ? info.m_sor / d : 0.0;
  row.m_friction = cp.m_combinedFriction;
  double velocityError = -relativeVelocity, positionalError = 0.0;
  if (friction) {
    // An anchored point (kept by the manifold while its friction stayed inside the cone) pulls the two
    // bodies back to where they first touched: static friction with a memory, so that what the
    // iterations leave of each step's slide does not add up into a creep.
    if ((cp.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) != 0) {
      const double slid = (cp.getPositionWorldOnA() - cp.getPositionWorldOnB()).dot(row.m_contactNormal1);
      positionalError = -slid * erp / dt;
    }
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

void SimSolver::indexRows(btMultiBodyConstraintArray& rows, std::vector<FastRow>& index) {
  index.assign(static_cast<std::size_t>(rows.size()), FastRow{});
  for (int r = 0; r < rows.size(); ++r) {
    btMultiBodySolverConstraint& c = rows[r];
    // Exactly one multibody side, a robot with a mass matrix, against a body that never moves here.
    const bool onA = c.m_multiBodyA != nullptr;
    if (onA == (c.m_multiBodyB != nullptr)) continue;
    btMultiBody* mb = onA ? c.m_multiBodyA : c.m_multiBodyB;
    if (massOf(mb) == nullptr) continue;
    const int otherId = onA ? c.m_solverBodyIdB : c.m_solverBodyIdA;
    if (otherId >= 0 && !m_tmpSolverBodyPool[otherId].internalGetInvMass().isZero()) continue;
    FastRow& f = index[static_cast<std::size_t>(r)];
    const int jacobian = onA ? c.m_jacAindex : c.m_jacBindex;
    f.jacobian = &m_data.m_jacobians[jacobian];
    f.response = &m_data.m_deltaVelocitiesUnitImpulse[jacobian];
    f.velocities = &m_data.m_deltaVelocities[onA ? c.m_deltaVelAindex : c.m_deltaVelBindex];
    f.dofs = mb->getNumDofs() + 6;
    f.body = mb;
    fromBullet(c, f);
    f.rhs = c.m_rhs;
    f.cfm = c.m_cfm;
    f.inverse = c.m_jacDiagABInv;
    f.friction = c.m_friction;
    f.begin = static_cast<int>(nonZero_.size());
    for (int i = 0; i < f.dofs; ++i) {
      if (f.jacobian[i] != 0.0) nonZero_.push_back(i);
    }
    f.end = static_cast<int>(nonZero_.size());
    // Bullet marks the bodies of every row it touches, at every iteration; nothing clears the mark
    // while they run, so once is the same.
    mb->setPosUpdated(false);
  }
}

void SimSolver::toBullet(const FastRow& fast, btMultiBodySolverConstraint& row) {
  row.m_appliedImpulse = fast.applied;
  row.m_lowerLimit = fast.lower;
  row.m_upperLimit = fast.upper;
}

void SimSolver::fromBullet(const btMultiBodySolverConstraint& row, FastRow& fast) {
  fast.applied = row.m_appliedImpulse;
  fast.lower = row.m_lowerLimit;
  fast.upper = row.m_upperLimit;
}

double SimSolver::normalImpulse(int r) const {
  const FastRow& n = normalRows_[static_cast<std::size_t>(r)];
  return n.begin >= 0 ? n.applied
                      : static_cast<double>(m_multiBodyNormalContactConstraints[r].m_appliedImpulse);
}

namespace {

// The row's Jacobian times the pending velocity change, over its non-zero entries only.
inline double velocityChangeAlong(const double* jacobian, const double* velocities, const int* index,
                                  int begin, int end) {
  double dot = 0.0;
  for (int k = begin; k < end; ++k) {
    const int i = index[k];
    dot += jacobian[i] * velocities[i];
  }
  return dot;
}

}  // namespace

double SimSolver::resolve(btMultiBodySolverConstraint& c, FastRow& f) {
  if (f.begin < 0) return resolveSingleConstraintRowGeneric(c);
  const double dot = velocityChangeAlong(f.jacobian, f.velocities, nonZero_.data(), f.begin, f.end);
  double delta = f.rhs - f.applied * f.cfm - dot * f.inverse;
  const double sum = f.applied + delta;
  if (sum < f.lower) {
    delta = f.lower - f.applied;
    f.applied = f.lower;
  } else if (sum > f.upper) {
    delta = f.upper - f.applied;
    f.applied = f.upper;
  } else {
    f.applied = sum;
  }
  if (delta != 0.0) addScaled(f.dofs, delta, f.response, f.velocities);
  return f.inverse != 0.0 ? delta / f.inverse : 0.0;
}

double SimSolver::resolveCone(btMultiBodySolverConstraint& a, FastRow& fa, btMultiBodySolverConstraint& b,
                              FastRow& fb) {
  if (fa.begin < 0 || fb.begin < 0) {
    if (fa.begin >= 0) toBullet(fa, a);
    if (fb.begin >= 0) toBullet(fb, b);
    const double v = resolveConeFrictionConstraintRows(a, b);
    if (fa.begin >= 0) fromBullet(a, fa);
    if (fb.begin >= 0) fromBullet(b, fb);
    return v;
  }
  // Both directions' unclamped impulses from the same velocity state, then clamped together to the
  // ellipse their limits span (Bullet's implicit friction cone).
  const int* index = nonZero_.data();
  double deltaB = fb.rhs - fb.applied * fb.cfm -
                  velocityChangeAlong(fb.jacobian, fb.velocities, index, fb.begin, fb.end) * fb.inverse;
  double deltaA = fa.rhs - fa.applied * fa.cfm -
                  velocityChangeAlong(fa.jacobian, fa.velocities, index, fa.begin, fa.end) * fa.inverse;
  const double sumA = fa.applied + deltaA, sumB = fb.applied + deltaB;
  if (sumA * sumA + sumB * sumB >= fa.lower * fb.lower) {
    double clipA, clipB;
    const double r = std::sqrt(sumA * sumA + sumB * sumB);  // no overflow to guard against here
    if (fa.lower == fb.lower && r > 0.0) {
      // Equal limits (one contact's two directions): the cone is a circle, and Bullet's
      // |limit sin(atan2(A, B))|, |limit cos(...)| are |limit A / r|, |limit B / r|.
      clipA = std::fabs(fa.lower * sumA / r);
      clipB = std::fabs(fb.lower * sumB / r);
    } else {
      const double angle = std::atan2(sumA, sumB);
      clipA = std::fabs(fa.lower * std::sin(angle));
      clipB = std::fabs(fb.lower * std::cos(angle));
    }
    auto clip = [](FastRow& f, double sum, double limit, double& delta) {
      if (sum < -limit) {
        delta = -limit - f.applied;
        f.applied = -limit;
      } else if (sum > limit) {
        delta = limit - f.applied;
        f.applied = limit;
      } else {
        f.applied = sum;
      }
    };
    clip(fa, sumA, clipA, deltaA);
    clip(fb, sumB, clipB, deltaB);
  } else {
    fa.applied = sumA;
    fb.applied = sumB;
  }
  if (deltaA != 0.0) addScaled(fa.dofs, deltaA, fa.response, fa.velocities);
  if (deltaB != 0.0) addScaled(fb.dofs, deltaB, fb.response, fb.velocities);
  return (fa.inverse != 0.0 ? deltaA / fa.inverse : 0.0) + (fb.inverse != 0.0 ? deltaB / fb.inverse : 0.0);
}

btScalar SimSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                                  const btContactSolverInfo& info) {
  // The fast rows' impulses go back to Bullet's rows, and reach the multibodies' pending velocity
  // change here, all at once: each row's impulse only ever moved along its own response.
  auto flush = [](btMultiBodyConstraintArray& rows, const std::vector<FastRow>& index) {
    for (std::size_t r = 0; r < index.size(); ++r) {
      const FastRow& f = index[r];
      if (f.begin < 0) continue;
      toBullet(f, rows[static_cast<int>(r)]);
      if (f.applied != 0.0) f.body->applyDeltaVeeMultiDof2(f.response, f.applied);
    }
  };
  flush(m_multiBodyNonContactConstraints, nonContactRows_);
  flush(m_multiBodyNormalContactConstraints, normalRows_);
  flush(m_multiBodyFrictionContactConstraints, frictionRows_);
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, info);
}

namespace {

// Bullet's rows mark their bodies (the fast rows did so once, when indexed).
void touched(const btMultiBodySolverConstraint& c) {
  if (c.m_multiBodyA) c.m_multiBodyA->setPosUpdated(false);
  if (c.m_multiBodyB) c.m_multiBodyB->setPosUpdated(false);
}

void limitTo(btMultiBodySolverConstraint& f, double impulse) {
  f.m_lowerLimit = -(f.m_friction * impulse);
  f.m_upperLimit = f.m_friction * impulse;
}

}  // namespace

void SimSolver::touchedUnlessFast(const btMultiBodySolverConstraint& c, const FastRow& f) {
  if (f.begin < 0) touched(c);
}

// A friction row's limits, on the copy the iterations read.
void SimSolver::limitRowTo(btMultiBodySolverConstraint& c, FastRow& f, double impulse) {
  if (f.begin < 0) {
    limitTo(c, impulse);
  } else {
    f.lower = -(f.friction * impulse);
    f.upper = f.friction * impulse;
  }
}

btScalar SimSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                         btPersistentManifold** manifolds, int numManifolds,
                                         btTypedConstraint** constraints, int numConstraints,
                                         const btContactSolverInfo& info, btIDebugDraw* debugDrawer) {
  if (masses_.empty()) {
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, numBodies, manifolds,
                                                             numManifolds, constraints, numConstraints, info,
                                                             debugDrawer);
  }
  if (iteration == 0) {  // the rows are fixed for the step's iterations
    nonZero_.clear();
    indexRows(m_multiBodyNonContactConstraints, nonContactRows_);
    indexRows(m_multiBodyNormalContactConstraints, normalRows_);
    indexRows(m_multiBodyFrictionContactConstraints, frictionRows_);
  }
  // Bullet's order: rigid bodies, then the multibody joint rows (alternating direction), the normal
  // contacts, and the friction.
  double residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifolds, numManifolds, constraints, numConstraints, info, debugDrawer);
  residual = std::max(residual, solveNonContactRows(iteration, info));
  const bool contactIteration = iteration < info.m_numIterations;
  residual = solveNormalRows(contactIteration, residual);
  if (!contactIteration) return residual;
  const bool cone = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0 &&
                    (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0;
  return cone ? solveConeFriction(residual) : solveFrictionRows(residual);
}

double SimSolver::solveNonContactRows(int iteration, const btContactSolverInfo& info) {
  const int nonContact = m_multiBodyNonContactConstraints.size();
  double nonContactResidual = 0.0;
  for (int inner = 0; inner < info.m_numNonContactInnerIterations; ++inner) {
    nonContactResidual = 0.0;
    for (int j = 0; j < nonContact; ++j) {
      const int r = (iteration & 1) != 0 ? j : nonContact - 1 - j;
      btMultiBodySolverConstraint& c = m_multiBodyNonContactConstraints[r];
      FastRow& f = nonContactRows_[static_cast<std::size_t>(r)];
      const double v = resolve(c, f);
      nonContactResidual = std::max(nonContactResidual, v * v);
      touchedUnlessFast(c, f);
    }
  }
  return nonContactResidual;
}

double SimSolver::solveNormalRows(bool contactIteration, double residual) {
  for (int r = 0; r < m_multiBodyNormalContactConstraints.size(); ++r) {
    btMultiBodySolverConstraint& c = m_multiBodyNormalContactConstraints[r];
    FastRow& f = normalRows_[static_cast<std::size_t>(r)];
    const double v = contactIteration ? resolve(c, f) : 0.0;
    residual = std::max(residual, v * v);
    touchedUnlessFast(c, f);
  }
  return residual;
}

// The implicit friction cone: spinning, torsional, then the pairs of lateral rows.
double SimSolver::solveConeFriction(double residual) {
  for (int r = 0; r < m_multiBodySpinningFrictionContactConstraints.size(); ++r) {
    btMultiBodySolverConstraint& f = m_multiBodySpinningFrictionContactConstraints[r];
    const double impulse = normalImpulse(f.m_frictionIndex);
    if (impulse > 0.0) {
      limitTo(f, impulse);
      const double v = resolveSingleConstraintRowGeneric(f);
      residual = std::max(residual, v * v);
      touched(f);
    }
  }
  for (int r = 0; r + 1 < m_multiBodyTorsionalFrictionContactConstraints.size(); r += 2) {
    btMultiBodySolverConstraint& f = m_multiBodyTorsionalFrictionContactConstraints[r];
    btMultiBodySolverConstraint& g = m_multiBodyTorsionalFrictionContactConstraints[r + 1];
    const double impulse = normalImpulse(f.m_frictionIndex);
    if (impulse > 0.0 && f.m_frictionIndex == g.m_frictionIndex) {
      limitTo(f, impulse);
      limitTo(g, impulse);
      const double v = resolveConeFrictionConstraintRows(f, g);
      residual = std::max(residual, v * v);
      touched(f);
      touched(g);
    }
  }
  for (int r = 0; r + 1 < m_multiBodyFrictionContactConstraints.size(); r += 2) {
    btMultiBodySolverConstraint& f = m_multiBodyFrictionContactConstraints[r];
    btMultiBodySolverConstraint& g = m_multiBodyFrictionContactConstraints[r + 1];
    if (f.m_frictionIndex != g.m_frictionIndex) continue;
    FastRow& ff = frictionRows_[static_cast<std::size_t>(r)];
    FastRow& fg = frictionRows_[static_cast<std::size_t>(r) + 1];
    const double impulse = normalImpulse(f.m_frictionIndex);
    limitRowTo(f, ff, impulse);
    limitRowTo(g, fg, impulse);
    const double v = resolveCone(f, ff, g, fg);
    residual = std::max(residual, v * v);
    touchedUnlessFast(f, ff);
    touchedUnlessFast(g, fg);
  }
  return residual;
}

double SimSolver::solveFrictionRows(double residual) {
  for (int r = 0; r < m_multiBodyFrictionContactConstraints.size(); ++r) {
    btMultiBodySolverConstraint& f = m_multiBodyFrictionContactConstraints[r];
    FastRow& ff = frictionRows_[static_cast<std::size_t>(r)];
    const double impulse = normalImpulse(f.m_frictionIndex);
    if (impulse > 0.0) {
      limitRowTo(f, ff, impulse);
      const double v = resolve(f, ff);
      residual = std::max(residual, v * v);
      touchedUnlessFast(f, ff);
    }
  }
  return residual;
}

}  // namespace splkit

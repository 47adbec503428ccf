#include "modules/sim/ServoConstraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

#include "modules/sim/MassMatrix.h"

namespace splkit {

ServoConstraint::ServoConstraint(btMultiBody* body, int link, int coupledLink, const MassMatrix* mass)
    : btMultiBodyConstraint(body, nullptr, link, -1, 1, false, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      coupled_(coupledLink),
      mass_(mass) {
  m_maxAppliedImpulse = 0.0;
}

void ServoConstraint::setTarget(double angle, double maxSpeed, double maxImpulse, double erp) {
  target_ = angle;
  maxSpeed_ = maxSpeed;
  m_maxAppliedImpulse = maxImpulse;
  erp_ = erp;
}

void ServoConstraint::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  // The row acts on this joint's own velocity: a unit entry after the base's six.
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
  if (coupled_ >= 0) jacobianA(0)[6 + m_bodyA->getLink(coupled_).m_dofOffset] = -1;
  m_numDofsFinalized = m_jacSizeBoth;
}

int ServoConstraint::getIslandIdA() const {
  if (const btMultiBodyLinkCollider* c = m_bodyA->getBaseCollider()) return c->getIslandTag();
  for (int i = 0; i < m_bodyA->getNumLinks(); ++i) {
    if (const btMultiBodyLinkCollider* c = m_bodyA->getLink(i).m_collider) return c->getIslandTag();
  }
  return -1;
}

void ServoConstraint::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                           const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_maxAppliedImpulse <= 0.0) return;  // limp: no row at all
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  // The other side is the world's fixed solver body.
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  const double q = m_bodyA->getJointPos(m_linkA) - (coupled_ >= 0 ? m_bodyA->getJointPos(coupled_) : 0.0);
  const double desired = std::clamp(erp_ * (target_ - q) / info.m_timeStep, -maxSpeed_, maxSpeed_);
  const btVector3 zero(0, 0, 0);
  if (mass_ == nullptr) {
    fillMultiBodyConstraint(row, data, jacobianA(0), nullptr, zero, zero, zero, zero, 0.0, info,
                            -m_maxAppliedImpulse, m_maxAppliedImpulse, false, 1.0, false, desired);
  } else {
    fillFromMassMatrix(row, data, desired);
  }
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
}

void ServoConstraint::fillFromMassMatrix(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data,
                                         double desired) {
  // The same row fillMultiBodyConstraint makes for a one-body joint-space row, with the response to a
  // unit impulse, M^-1 J^T for J = e_a (- e_b when coupled), from the mass matrix's factor.
  btMultiBody* mb = m_bodyA;
  const int ndof = 6 + mb->getNumDofs();
  row.m_multiBodyA = mb;
  row.m_multiBodyB = nullptr;
  row.m_linkA = m_linkA;
  row.m_linkB = -1;
  int velocities = mb->getCompanionId();
  if (velocities < 0) {
    velocities = data.m_deltaVelocities.size();
    mb->setCompanionId(velocities);
    data.m_deltaVelocities.resize(velocities + ndof, 0.0);
  }
  row.m_deltaVelAindex = velocities;
  row.m_jacAindex = data.m_jacobians.size();
  data.m_jacobians.resize(row.m_jacAindex + ndof, 0.0);
  data.m_deltaVelocitiesUnitImpulse.resize(row.m_jacAindex + ndof, 0.0);
  double* jac = &data.m_jacobians[row.m_jacAindex];
  double* response = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
  const double* own = jacobianA(0);
  for (int i = 0; i < ndof; ++i)
    jac[i] = own[i];
  const int a = 6 + mb->getLink(m_linkA).m_dofOffset;
  const int b = coupled_ >= 0 ? 6 + mb->getLink(coupled_).m_dofOffset : -1;
  mass_->solveUnit(a, b, response);
  const double d = b >= 0 ? response[a] - response[b] : response[a];
  row.m_jacDiagABInv = d > SIMD_EPSILON ? 1.0 / d : 0.0;
  const double* v = mb->getVelocityVector();
  const double relative = b >= 0 ? v[a] - v[b] : v[a];
  const btVector3 zero(0, 0, 0);
  row.m_relpos1CrossNormal = row.m_contactNormal1 = row.m_relpos2CrossNormal = row.m_contactNormal2 = zero;
  row.m_angularComponentA = row.m_angularComponentB = zero;
  row.m_friction = 0.0;
  row.m_appliedImpulse = 0.0;
  row.m_appliedPushImpulse = 0.0;
  row.m_rhs = (desired - relative) * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0.0;
  row.m_cfm = 0.0;
  row.m_lowerLimit = -m_maxAppliedImpulse;
  row.m_upperLimit = m_maxAppliedImpulse;
  row.m_originalContactPoint = nullptr;
}

}  // namespace splkit

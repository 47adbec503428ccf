#include "modules/sim/ServoConstraint.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

namespace splkit {

ServoConstraint::ServoConstraint(btMultiBody* body, int link, int coupledLink)
    : btMultiBodyConstraint(body, nullptr, link, -1, 1, false, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      coupled_(coupledLink) {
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
  fillMultiBodyConstraint(row, data, jacobianA(0), nullptr, zero, zero, zero, zero, 0.0, info,
                          -m_maxAppliedImpulse, m_maxAppliedImpulse, false, 1.0, false, desired);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
}

}  // namespace splkit

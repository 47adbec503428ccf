#include "modules/sim/JointRows.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

#include "modules/sim/MassMatrix.h"

namespace splkit {

JointRows::JointRows(btMultiBody* body, const MassMatrix* mass)
    : btMultiBodyConstraint(body, nullptr, -1, -1, 1, false, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR),
      mass_(mass) {
  m_maxAppliedImpulse = 0.0;
}

int JointRows::addServo(int link, double lower, double upper) {
  joints_.push_back({link, -1, lower, upper});
  return static_cast<int>(joints_.size()) - 1;
}

void JointRows::addCoupling(int link, int source, double lower, double upper) {
  Joint j{link, source, lower, upper};
  // Target 0 for (angle - source angle), fully corrected each step, effectively unclamped.
  j.maxSpeed = 1e9;
  j.maxImpulse = 1e9;
  j.erp = 1.0;
  joints_.push_back(j);
}

void JointRows::setServo(int index, double target, double maxSpeed, double maxImpulse, double erp) {
  Joint& j = joints_.at(static_cast<std::size_t>(index));
  j.target = target;
  j.maxSpeed = maxSpeed;
  j.maxImpulse = maxImpulse;
  j.erp = erp;
}

void JointRows::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  m_numDofsFinalized = m_jacSizeBoth;
}

int JointRows::getIslandIdA() const {
  if (const btMultiBodyLinkCollider* c = m_bodyA->getBaseCollider()) return c->getIslandTag();
  for (int i = 0; i < m_bodyA->getNumLinks(); ++i) {
    if (const btMultiBodyLinkCollider* c = m_bodyA->getLink(i).m_collider) return c->getIslandTag();
  }
  return -1;
}

btMultiBodySolverConstraint& JointRows::addRow(btMultiBodyConstraintArray& rows,
                                               btMultiBodyJacobianData& data, const btContactSolverInfo& info,
                                               int a, int b, double sign, double lower, double upper,
                                               double desired) {
  btMultiBody* mb = m_bodyA;
  const int ndof = 6 + mb->getNumDofs();
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row.m_solverBodyIdA = data.m_fixedBodyId;  // the other side is the world's fixed solver body
  row.m_solverBodyIdB = data.m_fixedBodyId;
  if (mass_ == nullptr) {
    unit_.assign(static_cast<std::size_t>(ndof), 0.0);
    unit_[static_cast<std::size_t>(a)] = sign;
    if (b >= 0) unit_[static_cast<std::size_t>(b)] = -sign;
    const btVector3 zero(0, 0, 0);
    fillMultiBodyConstraint(row, data, unit_.data(), nullptr, zero, zero, zero, zero, 0.0, info, lower, upper,
                            false, 1.0, false, desired);
  } else {
    // The row fillMultiBodyConstraint makes for a one-body joint-space row, with M^-1 J^T from the
    // mass matrix's factor.
    row.m_multiBodyA = mb;
    row.m_multiBodyB = nullptr;
    row.m_linkA = -1;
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
    data.m_deltaVelocitiesUnitImpulse.resizeNoInitialize(row.m_jacAindex +
                                                         ndof);  // solveUnit writes it whole
    double* jac = &data.m_jacobians[row.m_jacAindex];
    double* response = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
    jac[a] = sign;
    if (b >= 0) jac[b] = -sign;
    mass_->solveUnit(a, b, response);
    double d = response[a] - (b >= 0 ? response[b] : 0.0);  // (e_a - e_b) . M^-1 (e_a - e_b); sign^2 = 1
    if (sign < 0) {
      for (int i = 0; i < ndof; ++i)
        response[i] = -response[i];
    }
    row.m_jacDiagABInv = d > SIMD_EPSILON ? 1.0 / d : 0.0;
    const double* v = mb->getVelocityVector();
    const double relative = sign * (v[a] - (b >= 0 ? v[b] : 0.0));
    const btVector3 zero(0, 0, 0);
    row.m_relpos1CrossNormal = row.m_contactNormal1 = row.m_relpos2CrossNormal = row.m_contactNormal2 = zero;
    row.m_angularComponentA = row.m_angularComponentB = zero;
    row.m_friction = 0.0;
    row.m_appliedImpulse = 0.0;
    row.m_appliedPushImpulse = 0.0;
    row.m_rhs = (desired - relative) * row.m_jacDiagABInv;
    row.m_rhsPenetration = 0.0;
    row.m_cfm = 0.0;
    row.m_lowerLimit = lower;
    row.m_upperLimit = upper;
    row.m_originalContactPoint = nullptr;
  }
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
  return row;
}

void JointRows::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                     const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  btMultiBody* mb = m_bodyA;
  const double dt = info.m_timeStep;
  // Limits first, the servos next and the couplings last: the solver sweeps these rows alternately
  // forwards and backwards and ends on a forward sweep, so the coupling is the last joint row it
  // satisfies (the HipYawPitch pair then stays within a tenth of a degree under load).
  for (const Joint& j : joints_) {
    const int a = 6 + mb->getLink(j.link).m_dofOffset;
    const double q = mb->getJointPos(j.link);
    // As btMultiBodyJointLimitConstraint: a unilateral row per violated side (at most 100 N s),
    // pushing back by a fraction of the violation per step.
    for (int side = 0; side < 2; ++side) {
      const double penetration = side == 0 ? q - j.lower : j.upper - q;
      if (penetration > 0) continue;
      btMultiBodySolverConstraint& row =
          addRow(rows, data, info, a, -1, side == 0 ? 1.0 : -1.0, 0.0, 100.0, 0.0);
      const bool split = info.m_splitImpulse && penetration <= info.m_splitImpulsePenetrationThreshold;
      const double erp = split ? info.m_erp2 : info.m_erp;
      const double rel = side == 0 ? mb->getJointVel(j.link) : -mb->getJointVel(j.link);
      const double positional = -penetration * erp / dt * row.m_jacDiagABInv;
      const double velocity = -rel * row.m_jacDiagABInv;
      row.m_rhs = split ? velocity : positional + velocity;
      row.m_rhsPenetration = split ? positional : 0.0;
    }
  }
  for (const Joint& j : joints_) {
    if (j.source >= 0 || !(j.maxImpulse > 0.0)) continue;
    const double q = mb->getJointPos(j.link);
    addRow(rows, data, info, 6 + mb->getLink(j.link).m_dofOffset, -1, 1.0, -j.maxImpulse, j.maxImpulse,
           std::clamp(j.erp * (j.target - q) / dt, -j.maxSpeed, j.maxSpeed));
  }
  for (const Joint& j : joints_) {
    if (j.source < 0) continue;
    const double error = mb->getJointPos(j.link) - mb->getJointPos(j.source);
    addRow(rows, data, info, 6 + mb->getLink(j.link).m_dofOffset, 6 + mb->getLink(j.source).m_dofOffset, 1.0,
           -j.maxImpulse, j.maxImpulse, std::clamp(-j.erp * error / dt, -j.maxSpeed, j.maxSpeed));
  }
}

}  // namespace splkit

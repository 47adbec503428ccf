#pragma once

// A joint position servo as one row of Bullet's multibody constraint solver: it asks the joint for the
// velocity that closes a fraction (erp) of the angle error within the step, clamped to the joint's
// no-load speed, with at most maxImpulse of joint impulse per step (stiffness x maximum torque x dt).
// Solving it in the constraint solver keeps a stiff servo stable however light the links it moves.
//
// Why not btMultiBodyJointMotor: that one names the same multibody as both of its bodies, so Bullet
// runs an articulated-body pass for each of them (one with an all-zero Jacobian) on every row and
// step. This servo has one body; the zero pass is gone and the solution is the same.
//
// Why it fills its row itself: given the robot's MassMatrix (updated before each step), a joint-space
// row's response to a unit impulse is a column of M^-1, where Bullet's fillMultiBodyConstraint runs an
// articulated-body pass per row. Without one it falls back to Bullet's pass.

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

namespace splkit {

class MassMatrix;

class ServoConstraint final : public btMultiBodyConstraint {
 public:
  // With a coupled link the row acts on (angle of link - angle of coupled link) instead: a servo with
  // target 0, no speed clamp and a large impulse keeps two joints geared 1:1 (the NAO's HipYawPitch
  // pair, one motor for both).
  ServoConstraint(btMultiBody* body, int link, int coupledLink = -1, const MassMatrix* mass = nullptr);

  void setTarget(double angle, double maxSpeed, double maxImpulse, double erp);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw* /*drawer*/) override {}

 private:
  void fillFromMassMatrix(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data, double desired);

  double target_ = 0.0;
  double maxSpeed_ = 0.0;
  double erp_ = 0.2;
  int coupled_ = -1;
  const MassMatrix* mass_ = nullptr;
};

}  // namespace splkit

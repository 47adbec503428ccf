#pragma once

// All of a robot's joint rows in Bullet's multibody solver, from one constraint object: per joint its
// limit rows (only while the joint is at or past a limit, as btMultiBodyJointLimitConstraint does), then
// its position servo, or, for a geared joint, the coupling to its source.
//
// The servo asks the joint for the velocity that closes a fraction (erp) of the angle error within the
// step, clamped to the joint's no-load speed, with at most maxImpulse of joint impulse per step
// (stiffness x maximum torque x dt; 0 is limp and makes no row). Solving it in the constraint solver
// keeps a stiff servo stable however light the links it moves. The coupling row holds a geared joint to
// its source 1:1, position-corrected (the NAO's HipYawPitch pair has one motor for both).
//
// Why one object: Bullet sorts its multibody constraints by island and then scans the whole sorted
// list once per island, so fifty constraints per robot cost 14 robots some 10 000 island-id calls per
// step. And why it fills its rows itself: with the robot's MassMatrix a joint-space row's response to a
// unit impulse is a sparse solve instead of Bullet's articulated-body pass per row. Without one it uses
// Bullet's fillMultiBodyConstraint (the reference the tests compare against).

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include <vector>

namespace splkit {

class MassMatrix;

class JointRows final : public btMultiBodyConstraint {
 public:
  JointRows(btMultiBody* body, const MassMatrix* mass);

  // A joint moving `link` with limits [lower, upper] and a servo (no row until setServo gives it an
  // impulse). Returns its index.
  int addServo(int link, double lower, double upper);
  // A joint moving `link` held to `source`'s angle, with the same limits as the source.
  void addCoupling(int link, int source, double lower, double upper);
  void setServo(int index, double target, double maxSpeed, double maxImpulse, double erp);

  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw* /*drawer*/) override {}

 private:
  struct Joint {
    int link = -1;
    int source = -1;  // >= 0: a coupling to this link instead of a servo
    double lower = 0.0, upper = 0.0;
    double target = 0.0, maxSpeed = 0.0, maxImpulse = 0.0, erp = 0.2;
  };
  // A one-body row along +-e_a (- e_b), with the solver's velocity target and impulse limits.
  btMultiBodySolverConstraint& addRow(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info, int a, int b, double sign,
                                      double lower, double upper, double desired);

  const MassMatrix* mass_;
  std::vector<Joint> joints_;
  std::vector<double> unit_;  // scratch Jacobian for Bullet's fill
};

}  // namespace splkit

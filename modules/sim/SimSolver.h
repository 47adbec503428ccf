#pragma once

// The world's constraint solver: Bullet's multibody sequential-impulse solver, except that the contact
// rows between a robot that has a MassMatrix and a static object (the ground, the goals) take their
// responses to a unit impulse from that matrix instead of one articulated-body pass per row. A standing
// NAO has about 24 such rows per step (4 points per foot, a normal and two friction rows each).
//
// The rows are the ones Bullet's convertMultiBodyContact makes for its default solver settings, in the
// same order, so a run differs from one with Bullet's own conversion only by rounding (a test checks
// this). Anything outside those settings, and every other contact (ball, robot against robot), goes to
// Bullet's conversion unchanged.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

class btMultiBody;

namespace splkit {

class MassMatrix;

class SimSolver final : public btMultiBodyConstraintSolver {
 public:
  // The mass matrix must be current at every step while registered (SimRobot updates it before each).
  void addMassMatrix(const btMultiBody* body, const MassMatrix* mass);
  void removeMassMatrix(const btMultiBody* body);

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;

 private:
  const MassMatrix* massOf(const btMultiBody* body) const;
  // Converts a robot-against-static manifold; false if it is not one this solver handles.
  bool convertRobotContact(btPersistentManifold* manifold, const btContactSolverInfo& info);
  struct RobotSide {
    btMultiBody* body;
    int link;  // -1: the base
    const MassMatrix* mass;
    bool isA;     // the robot is the manifold's body 0
    int otherId;  // the static side's solver body
  };
  void setupRow(btMultiBodySolverConstraint& row, const btVector3& normal, btManifoldPoint& cp,
                const RobotSide& robot, const btContactSolverInfo& info, bool friction);

  std::vector<std::pair<const btMultiBody*, const MassMatrix*>> masses_;
};

}  // namespace splkit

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
//
// The iterations are Bullet's too (same order, same clamping, the same implicit friction cone), except
// that a row between one such robot and a static body reads the robot's velocity change only where its
// Jacobian is non-zero (one entry for a servo, about a dozen for a contact, of 30) and skips the static
// side, whose velocity never changes. Bullet also adds every impulse to the multibody's pending velocity
// change as it iterates; for these rows that happens once, with each row's final impulse, at the end.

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
  const std::vector<std::pair<const btMultiBody*, const MassMatrix*>>& massMatrices() const {
    return masses_;
  }
  // All registrations at once (a second solver for the same world's islands takes the first's).
  void setMassMatrices(const std::vector<std::pair<const btMultiBody*, const MassMatrix*>>& masses) {
    masses_ = masses;
  }

 protected:
  void convertContacts(btPersistentManifold** manifolds, int count, const btContactSolverInfo& info) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifolds, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& info, btIDebugDraw* debugDrawer) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                         const btContactSolverInfo& info) override;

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
    // With two or more points on the link: the Jacobians of a unit torque about and a unit force at
    // the link's centre of mass along each world axis, then their responses (12 x dofs values), so that
    // a row's Jacobian and response are combinations of six each.
    const double* basis = nullptr;
  };
  void buildBasis(RobotSide& robot);
  void setupRow(btMultiBodySolverConstraint& row, const btVector3& normal, btManifoldPoint& cp,
                const RobotSide& robot, const btContactSolverInfo& info, bool friction);
  // A row's robot side: its velocity and Jacobian entries (indices into m_data, the Jacobian and
  // response written there), J M^-1 J^T and the relative velocity along it.
  struct RowJacobian {
    int velocities = 0, jacobian = 0;
    double denominator = 0.0, relativeVelocity = 0.0;
  };
  RowJacobian robotJacobian(const RobotSide& robot, const btVector3& position, const btVector3& centre,
                            const btVector3& normal);
  // A row's limits, right-hand side and constraint force mixing, as Bullet sets them.
  void setRowTarget(btMultiBodySolverConstraint& row, const btManifoldPoint& cp,
                    const btContactSolverInfo& info, bool friction, double denominator,
                    double relativeVelocity);

  // A row the iterations solve on the sparse path, copied out of Bullet's row (352 bytes, most of it
  // unused here) into what the iterations read: its impulse lives here until the finish writes it back.
  // begin < 0: a row of Bullet's, solved by Bullet's code on Bullet's row.
  struct FastRow {
    double rhs = 0.0, cfm = 0.0, inverse = 0.0;  // inverse: the row's m_jacDiagABInv
    double lower = 0.0, upper = 0.0, friction = 0.0, applied = 0.0;
    const double* jacobian = nullptr;
    const double* response = nullptr;
    double* velocities = nullptr;
    int begin = -1, end = -1;  // its non-zero Jacobian entries nonZero_[begin..end)
    int dofs = 0;
    btMultiBody* body = nullptr;
  };
  void indexRows(btMultiBodyConstraintArray& rows, std::vector<FastRow>& index);
  double resolve(btMultiBodySolverConstraint& row, FastRow& fast);
  // solveSingleIteration's passes: the joint rows (their own residual), then the normal contacts and the
  // friction (with the implicit cone or without), which take the residual so far and return it with
  // their rows'.
  double solveNonContactRows(int iteration, const btContactSolverInfo& info);
  double solveNormalRows(bool contactIteration, double residual);
  double solveConeFriction(double residual);
  double solveFrictionRows(double residual);
  static void touchedUnlessFast(const btMultiBodySolverConstraint& c, const FastRow& f);
  static void limitRowTo(btMultiBodySolverConstraint& c, FastRow& f, double impulse);
  double resolveCone(btMultiBodySolverConstraint& a, FastRow& fa, btMultiBodySolverConstraint& b,
                     FastRow& fb);
  // The impulse of normal row r as the iterations see it.
  double normalImpulse(int r) const;
  // Copies a fast row's impulse and limits to Bullet's row, or takes them back from it.
  static void toBullet(const FastRow& fast, btMultiBodySolverConstraint& row);
  static void fromBullet(const btMultiBodySolverConstraint& row, FastRow& fast);

  std::vector<std::pair<const btMultiBody*, const MassMatrix*>> masses_;
  std::vector<int> nonZero_;
  std::vector<double> basis_;
  std::vector<FastRow> nonContactRows_, normalRows_, frictionRows_;
};

}  // namespace splkit

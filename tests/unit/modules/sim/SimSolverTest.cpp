#include "modules/sim/SimSolver.h"

#include <gtest/gtest.h>

#include <numeric>

#include "modules/sim/SimRobot.h"
#include "tests/unit/modules/sim/SimRig.h"

using namespace splkit;

namespace {

// Two worlds with the same robot: contact and servo rows from the mass matrix, or from Bullet's own
// conversion with its articulated-body pass per row.
struct Twins {
  test::SimRig rig;
  SimWorld fastWorld{rig.field}, referenceWorld{rig.field};
  std::unique_ptr<SimRobot> fast, reference;

  Twins(float stiffness, double yaw, bool anchors = true) {
    SimRobotPlacement p{{-1.0, 0.5}, yaw, "stand", stiffness};
    p.frictionAnchors = anchors;
    fast = std::make_unique<SimRobot>(fastWorld, rig.robot, p);
    p.bulletRowResponse = true;
    reference = std::make_unique<SimRobot>(referenceWorld, rig.robot, p);
  }
  void command(const ActuatorFrame& a) {
    fast->command(a);
    reference->command(a);
  }
  void advanceTo(double seconds) {
    fastWorld.advanceTo(fromSeconds(seconds));
    referenceWorld.advanceTo(fromSeconds(seconds));
  }
};

float total(const ContactSense& c) {
  return std::accumulate(c.fsr.begin(), c.fsr.end(), 0.0f);
}

}  // namespace

TEST(SimSolver, GroundContactRowsFromTheMassMatrixCarryTheRobotAsBulletsOwnDo) {
  Twins t(1.0f, 0.7);
  t.command(t.rig.hold("stand", 1.0f));
  for (double s : {0.05, 0.5, 2.0}) {
    t.advanceTo(s);
    const ContactSense f = t.fast->contacts(), r = t.reference->contacts();
    for (std::size_t k = 0; k < f.fsr.size(); ++k)
      EXPECT_NEAR(f.fsr[k], r.fsr[k], 1e-3) << "sensor " << k << " at " << s << " s";
    EXPECT_LT((t.fast->torsoPose().translation() - t.reference->torsoPose().translation()).norm(), 1e-6);
  }
  // The feet carry the robot's weight (5.3 kg) in both.
  EXPECT_NEAR(total(t.fast->contacts()), 5.305, 0.3);
}

TEST(SimSolver, AFallingRobotLandsAsWithBulletsOwnRows) {
  // Limp: the robot folds and its torso, arms and head meet the ground, on both sides of each manifold.
  // The soles' friction anchors are off: whether a manifold keeps an anchored point or takes the new
  // one is a threshold on the last step's impulses, which rounding flips (with them the twins parted by
  // 0.3 mm at 0.2 s, 3 mm at 1.5 s). The standing twins above cover the anchored rows.
  Twins t(0.0f, -0.3, false);
  t.advanceTo(1.5);
  EXPECT_TRUE(t.fast->fallen() || t.fast->torsoPose().translation().z() < 0.2);
  EXPECT_LT((t.fast->torsoPose().translation() - t.reference->torsoPose().translation()).norm(), 1e-4);
  const auto qf = t.fast->jointPositions(), qr = t.reference->jointPositions();
  for (std::size_t j = 0; j < kJointCount; ++j)
    EXPECT_NEAR(qf[j], qr[j], 1e-3) << "joint " << j;
}

TEST(SimSolver, ABallRollingIntoTheFeetMeetsTheSameRobotEitherWay) {
  // The ball's contacts with the robot stay Bullet's rows (and the robot Bullet's articulated-body pass
  // while it touches the ball), mixed in one iteration with the robot's own ground and servo rows.
  Twins t(1.0f, 0.0);
  t.command(t.rig.hold("stand", 1.0f));
  t.advanceTo(0.2);
  const Eigen::Vector2d from(-0.5, 0.55), velocity(-1.2, 0.0);  // towards the robot at (-1.0, 0.5)
  t.fastWorld.rollBall(from, velocity);
  t.referenceWorld.rollBall(from, velocity);
  t.advanceTo(1.5);
  const BallState fb = t.fastWorld.ball(), rb = t.referenceWorld.ball();
  EXPECT_GT(fb.position.x(), -0.95);  // stopped or turned back by the feet, not through them
  // Not to rounding here: the robot's touchdown is discontinuous (in Bullet's own rows alone, joint
  // velocities changed by 1e-15 change one step's velocities by 0.15 rad/s), so the two runs part at
  // the first contact; measured 1.1 mm for the ball and 0.15 mm for the torso after 1.5 s.
  EXPECT_LT((fb.position - rb.position).norm(), 5e-3);
  EXPECT_LT((t.fast->torsoPose().translation() - t.reference->torsoPose().translation()).norm(), 1e-3);
  EXPECT_FALSE(t.fast->fallen());
}

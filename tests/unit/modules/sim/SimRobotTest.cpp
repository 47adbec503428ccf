#include "modules/sim/SimRobot.h"

#include <gtest/gtest.h>

#include "tests/unit/modules/sim/SimRig.h"

using namespace splkit;

namespace {

using Rig = test::SimRig;

}  // namespace

TEST(SimRobot, TheNaoModelWeighsWhatTheRobotWeighs) {
  Rig rig;
  EXPECT_EQ(rig.robot.links.size(), 25u);  // torso, 23 LoLA joints with a link (not the hands), RHipYawPitch
  EXPECT_NEAR(rig.robot.totalMass(), 5.305, 0.01);
}

TEST(SimRobot, StandsAtStiffnessOne) {
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  nao.command(rig.hold("stand", 1.0f));
  world.advanceTo(fromSeconds(10.0));
  EXPECT_FALSE(nao.fallen());
  EXPECT_GT(nao.torsoPose().translation().z(), 0.25);
  const auto q = nao.jointPositions();
  EXPECT_NEAR(q[static_cast<std::size_t>(Joint::LKneePitch)], 0.873, 0.05);
}

TEST(SimRobot, FallsAtStiffnessZero) {
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  nao.command(rig.hold("stand", 0.0f));
  world.advanceTo(fromSeconds(5.0));
  EXPECT_TRUE(nao.fallen() || nao.torsoPose().translation().z() < 0.2);
}

TEST(SimRobot, JointLimitsHoldAndTheHipYawPitchPairMovesTogether) {
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  ActuatorFrame a = rig.hold("stand", 1.0f);
  a.position[static_cast<std::size_t>(Joint::HeadYaw)] = 3.0f;  // beyond 2.0857
  a.position[static_cast<std::size_t>(Joint::LHipYawPitch)] = -0.2f;
  nao.command(a);
  world.advanceTo(fromSeconds(2.0));
  const auto q = nao.jointPositions();
  EXPECT_LE(q[static_cast<std::size_t>(Joint::HeadYaw)], 2.0857 + 0.01);
  EXPECT_GT(q[static_cast<std::size_t>(Joint::HeadYaw)], 1.9);
  EXPECT_NEAR(q[static_cast<std::size_t>(Joint::LHipYawPitch)], -0.2, 0.05);
  // One motor drives both on the robot; the coupling row holds them within a tenth of a degree.
  EXPECT_NEAR(nao.linkJointPosition("RHipYawPitch"), nao.linkJointPosition("LHipYawPitch"), 2e-3);
  EXPECT_THROW(nao.linkJointPosition("torso"), std::out_of_range);
}

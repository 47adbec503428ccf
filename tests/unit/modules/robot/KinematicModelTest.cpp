#include "modules/robot/KinematicModel.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/LegKinematics.h"
#include "tests/unit/modules/sim/SimRig.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit;

namespace {

const test::SimRig& rig() {
  static const test::SimRig r;
  return r;
}

motion::JointAngles toAngles(const JointArray<float>& q) {
  motion::JointAngles a{};
  for (std::size_t j = 0; j < kJointCount; ++j)
    a[j] = q[j];
  return a;
}

}  // namespace

TEST(KinematicModel, NaoV6ConvertsWithTheFactsDimensions) {
  const motion::BodyModel m = kinematicModel(rig().robot);
  ASSERT_EQ(m.links.size(), rig().robot.links.size());
  EXPECT_NEAR(m.totalMass(), rig().robot.totalMass(), 1e-12);
  EXPECT_LT((m.soleInFoot - Eigen::Vector3d(0.02, 0.0, -0.04519)).norm(), 1e-12);
  EXPECT_NEAR(m.leg(motion::Side::Left).thigh, 0.100, 1e-12);
  EXPECT_NEAR(m.leg(motion::Side::Right).tibia, 0.1029, 1e-12);
  EXPECT_EQ(m.leg(motion::Side::Right).joints[0], motion::joint::LHipYawPitch) << "geared to the left hip";
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.linkIndex("RHipYawPitch"))].joint, -1);
  EXPECT_NEAR(m.upper[motion::joint::LKneePitch], 2.1126, 1e-6);
  EXPECT_NEAR(m.maxSpeed[motion::joint::RWristYaw], 24.6, 1e-5);
  EXPECT_GE(m.arm(motion::Side::Right).links[0], 0);
  EXPECT_GE(m.headPitchLink, 0);
}

TEST(KinematicModel, MatchesTheHandBuiltFactsModel) {
  const motion::BodyModel m = kinematicModel(rig().robot);
  const motion::BodyModel facts = test::naoModel();
  ASSERT_EQ(m.links.size(), facts.links.size());
  for (const motion::BodyLink& f : facts.links) {
    const int i = m.linkIndex(f.name);
    ASSERT_GE(i, 0) << f.name;
    const motion::BodyLink& l = m.links[static_cast<std::size_t>(i)];
    EXPECT_EQ(l.joint, f.joint) << f.name;
    EXPECT_EQ(l.parent < 0 ? std::string() : m.links[static_cast<std::size_t>(l.parent)].name,
              f.parent < 0 ? std::string() : facts.links[static_cast<std::size_t>(f.parent)].name);
    EXPECT_LT((l.origin - f.origin).norm(), 1e-12) << f.name;
    EXPECT_LT((l.axis - f.axis).norm(), 1e-8) << f.name;
    EXPECT_LT((l.com - f.com).norm(), 1e-12) << f.name;
    EXPECT_NEAR(l.mass, f.mass, 1e-12) << f.name;
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_NEAR(m.lower[j], facts.lower[j], 1e-6) << j;
    EXPECT_NEAR(m.upper[j], facts.upper[j], 1e-6) << j;
  }
}

TEST(KinematicModel, ForwardKinematicsAgreesWithTheDescription) {
  const motion::BodyModel m = kinematicModel(rig().robot);
  std::mt19937_64 rng(2);
  for (int n = 0; n < 20; ++n) {
    JointArray<float> q{};
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const auto& d = rig().robot.joints[j];
      q[j] = std::uniform_real_distribution<float>(d.lower, d.upper)(rng);
    }
    const auto expected = rig().robot.linkPoses(q);
    const auto got = motion::linkPoses(m, toAngles(q));
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_LT((got[i].matrix() - expected[i].matrix()).norm(), 1e-6) << m.links[i].name;
  }
}

TEST(KinematicModel, StandPoseRoundTripsThroughLegIk) {
  const motion::BodyModel m = kinematicModel(rig().robot);
  const motion::JointAngles stand = toAngles(rig().robot.pose("stand"));
  const auto poses = motion::linkPoses(m, stand);
  const auto& left = poses[static_cast<std::size_t>(m.linkIndex("LAnkleRoll"))];
  const auto& right = poses[static_cast<std::size_t>(m.linkIndex("RAnkleRoll"))];
  const motion::LegsIk ik = motion::solveLegs(m, left, right, motion::JointAngles{});
  EXPECT_TRUE(ik.reachable);
  for (int j = motion::joint::LHipYawPitch; j <= motion::joint::RAnkleRoll; ++j)
    EXPECT_NEAR(ik.q[static_cast<std::size_t>(j)], stand[static_cast<std::size_t>(j)], 1e-9) << j;
  // Standing, both soles are parallel, at the same height, and level up to the pose's rounding
  // (-0.436 + 0.873 - 0.436 leaves 1 mrad of pitch).
  const auto ls = motion::ankleToSole(m, motion::Side::Left, left);
  const auto rs = motion::ankleToSole(m, motion::Side::Right, right);
  EXPECT_NEAR(ls.translation().z(), rs.translation().z(), 1e-9);
  EXPECT_LT((ls.linear().col(2) - rs.linear().col(2)).norm(), 1e-9);
  EXPECT_LT((ls.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1.5e-3);
  EXPECT_LT(motion::legIkRoundTripMaxError(m, 500, 5), 1e-9);
}

TEST(KinematicModel, MissingPiecesAreRejected) {
  RobotDescription noLinks = rig().robot;
  noLinks.links.clear();
  EXPECT_THROW(kinematicModel(noLinks), std::invalid_argument);
  RobotDescription noFootBox = rig().robot;
  noFootBox.links[static_cast<std::size_t>(noFootBox.linkIndex("LAnkleRoll"))].shape = ShapeDescription{};
  try {
    kinematicModel(noFootBox);
    ADD_FAILURE() << "no throw without the foot box";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("box"), std::string::npos) << e.what();
  }
  RobotDescription noKnee = rig().robot;
  noKnee.links[static_cast<std::size_t>(noKnee.linkIndex("LKneePitch"))].name = "LKnee";
  EXPECT_THROW(kinematicModel(noKnee), std::invalid_argument);
}

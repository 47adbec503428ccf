#include "motion/kinematics/ForwardKinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tests/unit/motion/kinematics/NaoModel.h"

using namespace splkit::motion;
using splkit::test::nao;
using splkit::test::naoModel;

namespace {

Eigen::Vector3d ankle(const JointAngles& q, const char* name) {
  return linkPoses(nao(), q)[static_cast<std::size_t>(nao().linkIndex(name))].translation();
}

JointAngles randomAngles(std::mt19937_64& rng) {
  JointAngles q{};
  for (std::size_t j = 0; j < q.size(); ++j)
    q[j] = std::uniform_real_distribution<double>(nao().lower[j], nao().upper[j])(rng);
  return q;
}

// Rotation vector of a small rotation (log map), enough for finite differences.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

}  // namespace

TEST(ForwardKinematics, ZeroPoseAnklesSitBelowTheHipsByThighAndTibia) {
  const JointAngles q{};
  const double z = -0.085 - 0.100 - 0.1029;
  EXPECT_LT((ankle(q, "LAnkleRoll") - Eigen::Vector3d(0, 0.05, z)).norm(), 1e-12);
  EXPECT_LT((ankle(q, "RAnkleRoll") - Eigen::Vector3d(0, -0.05, z)).norm(), 1e-12);
  for (const auto& pose : linkPoses(nao(), q))
    EXPECT_TRUE(pose.linear().isIdentity(1e-12)) << "link frames are parallel to the torso at zero angles";
}

TEST(ForwardKinematics, KneeBendOf90DegreesSwingsTheTibiaBackward) {
  JointAngles q{};
  q[joint::LKneePitch] = std::numbers::pi / 2;
  // Knee at hip - thigh; a positive knee turns the shank about +y, sending the ankle behind the knee.
  EXPECT_LT((ankle(q, "LAnkleRoll") - Eigen::Vector3d(-0.1029, 0.05, -0.185)).norm(), 1e-12);
  EXPECT_LT((ankle(q, "RAnkleRoll") - Eigen::Vector3d(0, -0.05, -0.2879)).norm(), 1e-12);
  q[joint::LHipPitch] = -std::numbers::pi / 2;  // thigh forward, horizontal; shank then hangs down
  EXPECT_LT((ankle(q, "LAnkleRoll") - Eigen::Vector3d(0.1, 0.05, -0.085 - 0.1029)).norm(), 1e-12);
}

TEST(ForwardKinematics, HipYawPitchTurnsBothLegsAboutTheirTiltedAxes) {
  const double theta = std::numbers::pi / 2, L = 0.2029;
  JointAngles q{};
  q[joint::LHipYawPitch] = theta;
  // Rodrigues' formula for (0, 0, -L) about (0, 1, -1)/sqrt2 and (0, 1, 1)/sqrt2.
  const double s = std::sin(theta), c = std::cos(theta);
  const Eigen::Vector3d left(-L * s / std::sqrt(2.0), 0.05 + L * (1 - c) / 2, -0.085 - L * (1 + c) / 2);
  const Eigen::Vector3d right(-L * s / std::sqrt(2.0), -0.05 - L * (1 - c) / 2, -0.085 - L * (1 + c) / 2);
  EXPECT_LT((ankle(q, "LAnkleRoll") - left).norm(), 1e-9);
  EXPECT_LT((ankle(q, "RAnkleRoll") - right).norm(), 1e-9) << "RHipYawPitch is geared to LHipYawPitch";
}

TEST(ForwardKinematics, ArmAndHeadChainsFollowTheFactsOffsets) {
  JointAngles q{};
  q[joint::LShoulderPitch] = std::numbers::pi / 2;  // arm straight down
  const auto p = linkPoses(nao(), q);
  const Eigen::Vector3d wrist = p[static_cast<std::size_t>(nao().linkIndex("LWristYaw"))].translation();
  EXPECT_LT((wrist - Eigen::Vector3d(0, 0.098 + 0.015, 0.100 - 0.105 - 0.05595)).norm(), 1e-12);
  q[joint::HeadYaw] = 0.3;
  const Eigen::Isometry3d head = linkPoses(nao(), q)[static_cast<std::size_t>(nao().headPitchLink)];
  EXPECT_LT((head.translation() - Eigen::Vector3d(0, 0, 0.1265)).norm(), 1e-12);
  EXPECT_NEAR(std::atan2(head.linear()(1, 0), head.linear()(0, 0)), 0.3, 1e-12);
}

TEST(ForwardKinematics, BufferVersionAndSingleChainAgreeWithFullPoses) {
  std::mt19937_64 rng(3);
  Poses buffer;
  for (int n = 0; n < 20; ++n) {
    const JointAngles q = randomAngles(rng);
    linkPoses(nao(), q, buffer);
    const Poses full = linkPoses(nao(), q);
    ASSERT_EQ(buffer.size(), nao().links.size());
    for (std::size_t i = 0; i < full.size(); ++i) {
      EXPECT_TRUE(buffer[i].isApprox(full[i], 1e-14));
      EXPECT_LT((linkPose(nao(), q, static_cast<int>(i)).matrix() - full[i].matrix()).norm(), 1e-12);
    }
  }
}

TEST(ForwardKinematics, CentreOfMassAtZeroMatchesAHandSum) {
  // Joint positions at zero angles, summed from the FACTS offsets by hand.
  const std::pair<const char*, Eigen::Vector3d> at[] = {{"torso", {0, 0, 0}},
                                                        {"HeadYaw", {0, 0, 0.1265}},
                                                        {"HeadPitch", {0, 0, 0.1265}},
                                                        {"LShoulderPitch", {0, 0.098, 0.1}},
                                                        {"LShoulderRoll", {0, 0.098, 0.1}},
                                                        {"LElbowYaw", {0.105, 0.113, 0.1}},
                                                        {"LElbowRoll", {0.105, 0.113, 0.1}},
                                                        {"LWristYaw", {0.16095, 0.113, 0.1}},
                                                        {"LHipYawPitch", {0, 0.05, -0.085}},
                                                        {"LHipRoll", {0, 0.05, -0.085}},
                                                        {"LHipPitch", {0, 0.05, -0.085}},
                                                        {"LKneePitch", {0, 0.05, -0.185}},
                                                        {"LAnklePitch", {0, 0.05, -0.2879}},
                                                        {"LAnkleRoll", {0, 0.05, -0.2879}}};
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& [name, origin] : at) {
    const BodyLink& l = nao().links[static_cast<std::size_t>(nao().linkIndex(name))];
    sum += l.mass * (origin + l.com);
    if (l.name == "torso" || l.name.rfind("Head", 0) == 0) continue;
    std::string right = "R" + l.name.substr(1);  // mirrored twin
    const BodyLink& r = nao().links[static_cast<std::size_t>(nao().linkIndex(right))];
    sum += r.mass * (Eigen::Vector3d(origin.x(), -origin.y(), origin.z()) + r.com);
  }
  const double mass =
      1.0496 + 0.0784 + 0.6053 +
      2 * (0.0930 + 0.1578 + 0.0648 + 0.0776 + 0.1853 + 0.0698 + 0.1405 + 0.3897 + 0.3014 + 0.1342 + 0.1718);
  EXPECT_NEAR(nao().totalMass(), mass, 1e-12);
  const Eigen::Vector3d com = centreOfMass(nao(), JointAngles{});
  EXPECT_LT((com - sum / mass).norm(), 1e-12);
  EXPECT_NEAR(com.y(), 0.0, 1e-12) << "the body is symmetric";
  EXPECT_LT((centreOfMass(nao(), linkPoses(nao(), JointAngles{})) - com).norm(), 1e-15);
}

TEST(ForwardKinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  const std::pair<const char*, Eigen::Vector3d> points[] = {{"LAnkleRoll", nao().soleInFoot},
                                                            {"RAnkleRoll", {0.02, 0, -0.04519}},
                                                            {"LWristYaw", nao().handOffset},
                                                            {"HeadPitch", {0.05871, 0, 0.06364}},
                                                            {"RHipYawPitch", {0.01, 0.02, 0.03}}};
  for (int n = 0; n < 10; ++n) {
    const JointAngles q = randomAngles(rng);
    for (const auto& [name, point] : points) {
      const int link = nao().linkIndex(name);
      const auto J = jacobian(nao(), q, link, point);
      const Eigen::Isometry3d base = linkPose(nao(), q, link);
      for (std::size_t j = 0; j < joint::Count; ++j) {
        JointAngles qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const Eigen::Isometry3d tp = linkPose(nao(), qp, link), tm = linkPose(nao(), qm, link);
        const Eigen::Vector3d v = (tp * point - tm * point) / (2 * h);
        const Eigen::Vector3d w = (rotationVector(tp.linear() * base.linear().transpose()) -
                                   rotationVector(tm.linear() * base.linear().transpose())) /
                                  (2 * h);
        EXPECT_LT((J.col(static_cast<int>(j)).head<3>() - v).norm(), 1e-8) << name << " joint " << j;
        EXPECT_LT((J.col(static_cast<int>(j)).tail<3>() - w).norm(), 1e-8) << name << " joint " << j;
      }
    }
  }
  // The right leg has no joint of its own for the hip yaw: its motion shows in the shared column.
  const auto J = jacobian(nao(), JointAngles{}, nao().linkIndex("RAnkleRoll"), Eigen::Vector3d::Zero());
  EXPECT_GT(J.col(joint::LHipYawPitch).norm(), 0.1);
  EXPECT_EQ(J.col(joint::LHipRoll).norm(), 0.0);
}

TEST(ForwardKinematics, ComJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(5);
  const double h = 1e-6;
  for (int n = 0; n < 10; ++n) {
    const JointAngles q = randomAngles(rng);
    const auto J = comJacobian(nao(), q);
    for (std::size_t j = 0; j < joint::Count; ++j) {
      JointAngles qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Eigen::Vector3d v = (centreOfMass(nao(), qp) - centreOfMass(nao(), qm)) / (2 * h);
      EXPECT_LT((J.col(static_cast<int>(j)) - v).norm(), 1e-9) << "joint " << j;
    }
  }
}

TEST(BodyModel, FinalizeNamesWhatIsWrong) {
  auto expectThrow = [](BodyModel m, const std::string& needle) {
    try {
      m.finalize();
      ADD_FAILURE() << "no throw for " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  BodyModel noKnee = naoModel();
  noKnee.links[static_cast<std::size_t>(noKnee.linkIndex("RKneePitch"))].name = "RKnee";
  expectThrow(noKnee, "RKneePitch");
  BodyModel flatThigh = naoModel();
  flatThigh.links[static_cast<std::size_t>(flatThigh.linkIndex("LKneePitch"))].origin.setZero();
  expectThrow(flatThigh, "thigh");
  BodyModel shortTibia = naoModel();
  shortTibia.links[static_cast<std::size_t>(shortTibia.linkIndex("RAnklePitch"))].origin = {0.01, 0, -0.1};
  expectThrow(shortTibia, "tibia");
  BodyModel badAxis = naoModel();
  badAxis.links[static_cast<std::size_t>(badAxis.linkIndex("LHipRoll"))].axis = Eigen::Vector3d::UnitY();
  expectThrow(badAxis, "LHipRoll");
  BodyModel limits = naoModel();
  limits.lower[joint::LKneePitch] = 3.0;
  expectThrow(limits, "limit");
  EXPECT_NO_THROW(naoModel());
  EXPECT_EQ(nao().leg(Side::Right).joints[0], joint::LHipYawPitch);
  EXPECT_NEAR(nao().leg(Side::Left).thigh, 0.100, 1e-15);
  EXPECT_NEAR(nao().leg(Side::Left).tibia, 0.1029, 1e-15);
}

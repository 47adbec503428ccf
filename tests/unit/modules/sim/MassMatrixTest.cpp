#include "modules/sim/MassMatrix.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <gtest/gtest.h>

#include <random>

#include "modules/sim/SimRobot.h"
#include "tests/unit/modules/sim/SimRig.h"

using namespace splkit;

namespace {

// Bullet's own answer to "which velocity change does this generalized impulse cause": one
// articulated-body pass, valid for the configuration of its last acceleration pass.
Eigen::VectorXd bulletResponse(btMultiBody& mb, const Eigen::VectorXd& force) {
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  Eigen::VectorXd out(force.size());
  mb.calcAccelerationDeltasMultiDof(force.data(), out.data(), r, v);
  return out;
}

void refreshBullet(btMultiBody& mb) {
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> o;
  mb.forwardKinematics(q, o);  // the links' world transforms, as the solver sees them
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.002, r, v, m, false, false, false);
}

// One NAO in a world, with the mass matrix of its multibody.
struct Nao {
  test::SimRig rig;
  SimWorld world{rig.field};
  SimRobot robot{world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"}};
  MassMatrix mass{robot.bullet()};
};

}  // namespace

TEST(MassMatrix, AnswersAsBulletsArticulatedBodyPassDoesInAnyPose) {
  Nao nao;
  btMultiBody& mb = nao.robot.bullet();
  MassMatrix& mass = nao.mass;
  ASSERT_EQ(mass.size(), 6 + mb.getNumDofs());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int pose = 0; pose < 5; ++pose) {
    // A tumbled torso somewhere on the field, and every joint somewhere in +-1 rad.
    mb.setWorldToBaseRot(
        btQuaternion(btVector3(unit(rng), unit(rng), unit(rng)).normalized(), 3 * unit(rng)));
    mb.setBasePos(btVector3(3 * unit(rng), 2 * unit(rng), 0.3 + 0.1 * unit(rng)));
    for (int i = 0; i < mb.getNumLinks(); ++i)
      mb.setJointPos(i, unit(rng));
    refreshBullet(mb);
    mass.update();
    EXPECT_LT((mass.matrix() - mass.matrix().transpose()).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::MatrixXd identity = mass.inverse() * mass.matrix();
    EXPECT_LT((identity - Eigen::MatrixXd::Identity(mass.size(), mass.size())).cwiseAbs().maxCoeff(), 1e-9);
    // A unit torque and a unit force on a link, as Bullet's Jacobian of the matching constraint row.
    for (int link : {-1, 3, mb.getNumLinks() - 1}) {
      Eigen::MatrixXd jac(mass.size(), 6), response(mass.size(), 6);
      mass.wrenchBasis(link, jac.data(), response.data());
      const btVector3 centre =
          link < 0 ? mb.getBasePos() : mb.getLink(link).m_cachedWorldTransform.getOrigin();
      for (int k = 0; k < 6; ++k) {
        btVector3 axis(0, 0, 0), zero(0, 0, 0);
        axis[k % 3] = 1.0;
        Eigen::VectorXd expected(mass.size());
        btAlignedObjectArray<btScalar> r;
        btAlignedObjectArray<btVector3> v;
        btAlignedObjectArray<btMatrix3x3> m;
        mb.fillConstraintJacobianMultiDof(link, centre, k < 3 ? axis : zero, k < 3 ? zero : axis,
                                          expected.data(), r, v, m);
        EXPECT_LT((jac.col(k) - expected).cwiseAbs().maxCoeff(), 1e-12) << "link " << link << " row " << k;
        EXPECT_LT((response.col(k) - bulletResponse(mb, expected)).cwiseAbs().maxCoeff(),
                  1e-8 * (1.0 + response.col(k).cwiseAbs().maxCoeff()));
      }
    }
    for (int trial = 0; trial < 8; ++trial) {
      Eigen::VectorXd f(mass.size());
      for (int k = 0; k < f.size(); ++k)
        f[k] = unit(rng);
      const Eigen::VectorXd expected = bulletResponse(mb, f);
      Eigen::VectorXd mine(f.size());
      mass.solve(f.data(), mine.data());
      EXPECT_LT((mine - expected).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + expected.cwiseAbs().maxCoeff()))
          << "pose " << pose << " trial " << trial;
    }
  }
}

TEST(MassMatrix, RefusesBodiesItCannotDescribe) {
  btMultiBody fixed(1, 1.0, btVector3(1, 1, 1), true, false);
  fixed.setupRevolute(0, 1.0, btVector3(1, 1, 1), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                      btVector3(0, 0, 0.1), btVector3(0, 0, 0.1), true);
  fixed.finalizeMultiDof();
  EXPECT_THROW(MassMatrix{fixed}, std::invalid_argument);
  btMultiBody prismatic(1, 1.0, btVector3(1, 1, 1), false, false);
  prismatic.setupPrismatic(0, 1.0, btVector3(1, 1, 1), -1, btQuaternion::getIdentity(), btVector3(0, 0, 1),
                           btVector3(0, 0, 0.1), btVector3(0, 0, 0.1), true);
  prismatic.finalizeMultiDof();
  EXPECT_THROW(MassMatrix{prismatic}, std::invalid_argument);
}

TEST(MassMatrix, ServoRowsFromItMoveTheRobotAsBulletsOwnRowsDo) {
  // The same robot, the same commands: once with the servo rows' responses from the mass matrix, once
  // from Bullet's pass per row. They differ only by rounding, so two seconds of standing and a head and
  // arm movement agree to well under a micrometre. Without the soles' friction anchors: whether a
  // manifold keeps an anchored point is a threshold that rounding can flip (with them the joints parted
  // by 2e-5 rad in these 2 s; SimSolverTest compares anchored contact rows).
  test::SimRig rig;
  SimWorld fastWorld(rig.field), referenceWorld(rig.field);
  SimRobotPlacement placement{{-1.0, 0.0}, 0.0, "stand"};
  placement.frictionAnchors = false;
  SimRobot fast(fastWorld, rig.robot, placement);
  placement.bulletRowResponse = true;
  SimRobot reference(referenceWorld, rig.robot, placement);
  ActuatorFrame a = rig.hold("stand", 1.0f);
  a.position[static_cast<std::size_t>(Joint::HeadYaw)] = 1.0f;
  a.position[static_cast<std::size_t>(Joint::LShoulderPitch)] = 0.3f;
  a.stiffness[static_cast<std::size_t>(Joint::RElbowRoll)] = 0.3f;
  fast.command(a);
  reference.command(a);
  fastWorld.advanceTo(fromSeconds(2.0));
  referenceWorld.advanceTo(fromSeconds(2.0));
  const auto qf = fast.jointPositions(), qr = reference.jointPositions();
  for (std::size_t j = 0; j < kJointCount; ++j)
    EXPECT_NEAR(qf[j], qr[j], 1e-5) << "joint " << j;
  EXPECT_NEAR(qf[static_cast<std::size_t>(Joint::HeadYaw)], 1.0, 0.01);
  EXPECT_LT((fast.torsoPose().translation() - reference.torsoPose().translation()).norm(), 1e-6);
}

TEST(MassMatrix, FreeMotionIsBulletsArticulatedBodyStep) {
  // A tumbling robot with every joint moving, under gravity and a push: the velocity change of one step
  // from M^-1 and the Newton-Euler pass against Bullet's articulated-body pass.
  Nao nao;
  btMultiBody& mb = nao.robot.bullet();
  MassMatrix& mass = nao.mass;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    mb.setWorldToBaseRot(
        btQuaternion(btVector3(unit(rng), unit(rng), unit(rng)).normalized(), 3 * unit(rng)));
    mb.setBasePos(btVector3(unit(rng), unit(rng), 0.3));
    mb.setBaseVel(btVector3(unit(rng), unit(rng), unit(rng)));
    mb.setBaseOmega(btVector3(3 * unit(rng), 3 * unit(rng), 3 * unit(rng)));
    for (int i = 0; i < mb.getNumLinks(); ++i) {
      mb.setJointPos(i, unit(rng));
      mb.setJointVel(i, 4 * unit(rng));
    }
    auto forces = [&] {
      mb.clearForcesAndTorques();
      const btVector3 g(0, 0, -9.81);
      mb.addBaseForce(g * mb.getBaseMass() + btVector3(unit(rng), 0, 0) * 20.0);
      mb.addBaseTorque(btVector3(0, unit(rng), 0));
      for (int i = 0; i < mb.getNumLinks(); ++i)
        mb.addLinkForce(i, g * mb.getLinkMass(i));
    };
    std::mt19937 replay = rng;
    forces();
    mass.update();
    Eigen::VectorXd du(mass.size());
    mass.freeMotion(0.002, du.data());
    const Eigen::VectorXd before = Eigen::Map<const Eigen::VectorXd>(mb.getVelocityVector(), mass.size());
    rng = replay;
    forces();
    refreshBullet(mb);  // Bullet's pass, which also steps the velocities
    const Eigen::VectorXd after = Eigen::Map<const Eigen::VectorXd>(mb.getVelocityVector(), mass.size());
    EXPECT_LT((du - (after - before)).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + du.cwiseAbs().maxCoeff()))
        << "trial " << trial << "\n"
        << du.transpose() << "\n"
        << (after - before).transpose();
    for (int i = 0; i < mb.getNumLinks(); ++i)
      mb.setJointVel(i, 0.0);
  }
}

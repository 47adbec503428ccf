#include "modules/sim/SimRobot.h"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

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

TEST(SimRobot, StandingFeetHoldTheCarpetWhileTheHeadSwings) {
  // The head's reaction torque reaches the feet at every reversal. Static friction keeps them where
  // they stand; friction rows without an anchor let each step's residual slide add up (without the
  // soles' anchors this robot turned 0.054 rad in these 20 s).
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  ActuatorFrame a = rig.hold("stand", 1.0f);
  const auto head = static_cast<std::size_t>(Joint::HeadYaw);
  for (int k = 1; k <= 2000; ++k) {  // 20 s: a 1 rad swing each way, 2 s a sweep
    a.position[head] = static_cast<float>(std::sin(k * 0.01 * M_PI / 2.0));
    nao.command(a);
    world.advanceTo(fromSeconds(k * 0.01));
  }
  ASSERT_FALSE(nao.fallen());
  const Eigen::Matrix3d r = nao.torsoPose().linear();
  EXPECT_LT(std::abs(std::atan2(r(1, 0), r(0, 0))), 0.003);
  EXPECT_LT((nao.torsoPose().translation().head<2>() - Eigen::Vector2d(-1.0, 0.0)).norm(), 0.01);
}

TEST(SimRobot, OnlyTheSolesOnStaticBodiesAreAnchored) {
  // A ball rolled against a standing robot's left foot: the soles' points on the carpet are anchored
  // (static friction), the foot's points on the ball are not (a rolling ball's contact moves).
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  nao.command(rig.hold("stand", 1.0f));
  world.advanceTo(fromSeconds(0.2));
  world.rollBall({-0.6, 0.05}, {-1.0, 0.0});
  int groundAnchored = 0, ballPoints = 0, ballAnchored = 0;
  btDispatcher* d = world.bullet().getDispatcher();
  for (int step = 0; step < 80 && ballPoints == 0; ++step) {
    world.advanceTo(fromSeconds(0.2 + 0.005 * (step + 1)));
    for (int m = 0; m < d->getNumManifolds(); ++m) {
      const btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
      const bool ground = manifold->getBody0() == world.ground() || manifold->getBody1() == world.ground();
      const bool moving = !manifold->getBody0()->isStaticObject() && !manifold->getBody1()->isStaticObject();
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const bool anchored =
            (manifold->getContactPoint(p).m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) != 0;
        if (ground) groundAnchored += anchored ? 1 : 0;
        if (moving) ballPoints += 1, ballAnchored += anchored ? 1 : 0;
      }
    }
  }
  EXPECT_GT(groundAnchored, 0);
  ASSERT_GT(ballPoints, 0);  // the ball reached the foot
  EXPECT_EQ(ballAnchored, 0);
}

TEST(SimRobot, ATeleportLeavesNoContactBehind) {
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  nao.command(rig.hold("stand", 1.0f));
  world.advanceTo(fromSeconds(0.5));
  nao.teleport({-0.99, 0.0}, 0.02);  // shorter than a manifold's breaking distance
  btDispatcher* d = world.bullet().getDispatcher();
  int points = 0;
  for (int m = 0; m < d->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = d->getManifoldByIndexInternal(m);
    if (btMultiBodyLinkCollider::upcast(manifold->getBody0()) != nullptr ||
        btMultiBodyLinkCollider::upcast(manifold->getBody1()) != nullptr)
      points += manifold->getNumContacts();  // the robot's (the ball lies on the carpet too)
  }
  EXPECT_EQ(points, 0);
  world.advanceTo(fromSeconds(2.0));
  EXPECT_FALSE(nao.fallen());
  const Eigen::Matrix3d r = nao.torsoPose().linear();
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.02, 0.005);  // stands where it was put, not pulled back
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

// The kinematics (virtual mass of the kicking foot) take their inertias from principalInertia; the
// physics from Bullet's shapes. They must agree for every link of the model.
TEST(SimRobot, PrincipalInertiasAreThePhysicsOnes) {
  Rig rig;
  for (const LinkDescription& l : rig.robot.links) {
    const Eigen::Vector3d& s = l.shape.size;
    std::unique_ptr<btCollisionShape> shape;
    switch (l.shape.kind) {
      case ShapeDescription::Kind::Box:
        shape = std::make_unique<btBoxShape>(btVector3(s.x(), s.y(), s.z()));
        break;
      case ShapeDescription::Kind::Sphere:
        shape = std::make_unique<btSphereShape>(s.x());
        break;
      case ShapeDescription::Kind::CapsuleX:
        shape = std::make_unique<btCapsuleShapeX>(s.x(), 2 * s.y());
        break;
      case ShapeDescription::Kind::CapsuleZ:
        shape = std::make_unique<btCapsuleShapeZ>(s.x(), 2 * s.y());
        break;
      case ShapeDescription::Kind::None:
        break;
    }
    btVector3 bullet(0, 0, 0);
    if (shape) {
      shape->calculateLocalInertia(l.mass, bullet);
    } else {
      bullet.setValue(0.4 * l.mass * 0.02 * 0.02, 0.4 * l.mass * 0.02 * 0.02, 0.4 * l.mass * 0.02 * 0.02);
    }
    const Eigen::Vector3d ours = principalInertia(l);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(ours[k], bullet[k], 1e-9 + 1e-6 * bullet[k]) << l.name << " axis " << k;
  }
}

#include "modules/sim/SimBody.h"

#include <gtest/gtest.h>

#include "modules/sim/KinematicRobot.h"
#include "modules/sim/SimRobot.h"
#include "tests/unit/modules/sim/SimRig.h"

using namespace splkit;

namespace {

using Rig = test::SimRig;

SensorNoise noNoise() {
  SensorNoise n;
  n.jointRad = n.gyroRadPerS = n.gyroBiasRadPerS = n.accelMPerS2 = n.accelBiasMPerS2 = 0.0;
  n.torsoAngleRad = n.fsrKg = n.sonarM = 0.0;
  return n;
}

float sum(const std::array<float, kFsrPerFoot>& a) {
  return a[0] + a[1] + a[2] + a[3];
}

}  // namespace

TEST(SimBody, AStandingDynamicRobotFeelsItsWeightOnItsFeetAndGravityInItsAccelerometer) {
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  SimBody body(world, nao, rig.robot.cycleTime, noNoise(), 1);
  for (Time t = 0; t <= fromSeconds(2.0); t += rig.robot.cycleTime) {
    world.advanceTo(t);
    body.measure(t);
  }
  const SensorFrame f = body.sensors();
  const double total = sum(f.fsrLeft) + sum(f.fsrRight);
  EXPECT_NEAR(total, rig.robot.totalMass(), 0.1 * rig.robot.totalMass());
  EXPECT_NEAR(sum(f.fsrLeft), sum(f.fsrRight), 0.25 * total);  // symmetric stance
  EXPECT_NEAR(f.accelerometer.z(), 9.81, 0.3);
  EXPECT_LT(f.gyroscope.norm(), 0.05);
  EXPECT_LT(f.torsoAngle.norm(), 0.15);
  EXPECT_NEAR(f.position[static_cast<std::size_t>(Joint::LKneePitch)], 0.873, 0.05);
  EXPECT_GT(f.sequence, 100u);
  // Nothing ahead within 5 m (the goal at +x is more than 5 m away from x = -1 beside the ball).
  EXPECT_FLOAT_EQ(f.sonar[0], 5.0f);
}

TEST(SimBody, NoiseAndBiasAreSeededAndShowInTheFrames) {
  Rig rig;
  auto run = [&](std::uint64_t seed) {
    SimWorld world(rig.field);
    KinematicRobot robot(world, rig.robot, {{0.0, 2.0}, 0.0, "stand"});
    SensorNoise noise;
    noise.gyroBiasRadPerS = 0.01;
    SimBody body(world, robot, rig.robot.cycleTime, noise, seed);
    Eigen::Vector3f gyroMean = Eigen::Vector3f::Zero();
    const int n = 400;
    for (int i = 1; i <= n; ++i) {
      const Time t = i * rig.robot.cycleTime;
      world.advanceTo(t);
      body.measure(t);
      gyroMean += body.sensors().gyroscope / n;
    }
    return std::make_pair(gyroMean, body.sensors().position);
  };
  const auto a = run(1), b = run(1), c = run(2);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, c.first);
  // At rest the mean gyro is the bias: not zero, within a few sigma of the bias spread.
  EXPECT_GT(a.first.norm(), 1e-4);
  EXPECT_LT(a.first.norm(), 0.06);
}

TEST(SimBody, CamerasHangOnTheHeadAtTheirMountsAndTheBottomOneLooksFurtherDown) {
  Rig rig;
  SimWorld world(rig.field);
  KinematicRobot robot(world, rig.robot, {{0.0, 2.0}, 0.0, "stand"});
  SimBody body(world, robot, rig.robot.cycleTime, noNoise(), 1);
  const SimTruth truth = body.truth();
  const Eigen::Isometry3d top(truth.topCameraToField), bottom(truth.bottomCameraToField);
  // A standing NAO's top camera is about half a metre above the carpet.
  EXPECT_GT(top.translation().z(), 0.40);
  EXPECT_LT(top.translation().z(), 0.60);
  EXPECT_GT(top.translation().z(), bottom.translation().z());
  const double topDown = -top.linear().col(0).z(), bottomDown = -bottom.linear().col(0).z();
  EXPECT_NEAR(std::asin(topDown), 0.0209, 1e-6);
  EXPECT_NEAR(std::asin(bottomDown), 0.6929, 1e-6);
  // Turning the head turns the cameras.
  ActuatorFrame a;
  a.position = rig.robot.pose("stand");
  a.position[static_cast<std::size_t>(Joint::HeadYaw)] = 0.5f;
  a.stiffness.fill(1.0f);
  robot.command(a);
  world.advanceTo(fromSeconds(1.0));
  const Eigen::Isometry3d turned(body.truth().topCameraToField);
  EXPECT_NEAR(std::atan2(turned.linear()(1, 0), turned.linear()(0, 0)), 0.5, 1e-3);
  EXPECT_NEAR((body.cameraToTorso(CameraId::Top).translation() - Eigen::Vector3d(0, 0, 0.1265)).norm(),
              Eigen::Vector3d(0.05871, 0, 0.06364).norm(), 1e-6);
}

TEST(SimBody, SonarSeesARobotInFront) {
  Rig rig;
  SimWorld world(rig.field);
  KinematicRobot a(world, rig.robot, {{0.0, 2.0}, 0.0, "stand"});
  KinematicRobot b(world, rig.robot, {{0.6, 2.2}, 0.0, "stand"});  // ahead and to the left
  SimBody body(world, a, rig.robot.cycleTime, noNoise(), 1);
  world.step();
  body.measure(world.time());
  const SensorFrame f = body.sensors();
  EXPECT_LT(f.sonar[0], 0.8f);  // left sonar
  EXPECT_GT(f.sonar[0], 0.3f);
  EXPECT_FLOAT_EQ(f.sonar[1], 5.0f);
}

TEST(SimBody, ChestButtonPressesLastAsLongAsScripted) {
  Rig rig;
  SimWorld world(rig.field);
  KinematicRobot robot(world, rig.robot, {{0.0, 2.0}, 0.0, "stand"});
  SimBody body(world, robot, rig.robot.cycleTime, noNoise(), 1);
  body.press(Touch::ChestButton, 0.1);
  body.measure(0);
  EXPECT_EQ(body.sensors().touch[0], 1.0f);
  world.advanceTo(fromSeconds(0.2));
  body.measure(world.time());
  EXPECT_EQ(body.sensors().touch[0], 0.0f);
}

TEST(KinematicRobot, PushesTheBallItWalksInto) {
  Rig rig;
  SimWorld world(rig.field);
  world.rollBall({0.5, 0.0}, {0.0, 0.0});
  KinematicRobot robot(world, rig.robot, {{0.0, 0.0}, 0.0, "stand"}, {0.0, 0.0});
  robot.walk({0.25, 0.0, 0.0});
  world.advanceTo(fromSeconds(3.0));
  EXPECT_GT(world.ball().position.x(), 0.8);
  EXPECT_GT(world.ballDistanceTravelled(), 0.3);
}

TEST(KinematicRobot, RobotsDoNotWalkThroughEachOther) {
  Rig rig;
  SimWorld world(rig.field);
  KinematicRobot a(world, rig.robot, {{-1.0, 2.0}, 0.0, "stand"});
  KinematicRobot b(world, rig.robot, {{1.0, 2.0}, M_PI, "stand"});
  a.walk({0.25, 0, 0});
  b.walk({0.25, 0, 0});
  for (int i = 0; i < 2500; ++i) {  // 5 s: each would cover more than half the 2 m between them
    world.step();
    KinematicRobot::separate({&a, &b}, rig.field);
  }
  const double gap = (a.groundPose().head<2>() - b.groundPose().head<2>()).norm();
  EXPECT_GE(gap, a.radius() + b.radius() - 1e-9);
  EXPECT_LT(gap, 0.5);  // they did meet
}

TEST(KinematicRobot, DoesNotWalkThroughAGoalPostOrNet) {
  Rig rig;
  SimWorld world(rig.field);
  // Walking along the goal line toward the left post, and another into the back of the net.
  KinematicRobot post(world, rig.robot, {{4.55, 0.0}, M_PI / 2, "stand"});
  KinematicRobot net(world, rig.robot, {{5.8, 0.0}, M_PI, "stand"});
  post.walk({0.25, 0, 0});
  net.walk({0.25, 0, 0});
  for (int i = 0; i < 5000; ++i) {  // 10 s: 2.4 m if nothing stopped them
    world.step();
    KinematicRobot::separate({&post, &net}, rig.field);
  }
  // The post's centre is at y = 0.75 + 0.05 and the side net runs back from it: the robot (radius
  // 0.12) stops a net's half thickness (0.01) plus its radius short of y = 0.8.
  EXPECT_LE(post.groundPose().y(), 0.8 - 0.01 - post.radius() + 1e-9);
  EXPECT_GT(post.groundPose().y(), 0.5);
  // The back net is 0.5 m behind the posts' centres (x = 4.525).
  EXPECT_GE(net.groundPose().x(), 4.525 + 0.5 + 0.01 + net.radius() - 1e-9);
  EXPECT_LT(net.groundPose().x(), 5.3);
}

TEST(KinematicRobot, AFallLiesForAWhileThenItStandsAgain) {
  Rig rig;
  SimWorld world(rig.field);
  KinematicOptions o;
  o.getUpSeconds = 2.0;
  KinematicRobot robot(world, rig.robot, {{0.0, 2.0}, 0.0, "stand"}, o);
  robot.walk({0.2, 0, 0});
  robot.push({5.0, 0.0, 0.0});
  world.advanceTo(fromSeconds(1.0));
  EXPECT_TRUE(robot.fallen());
  EXPECT_LT(robot.torsoPose().linear().col(2).z(), 0.1);
  EXPECT_NEAR(robot.groundPose().x(), 0.0, 1e-9);  // lying still
  world.advanceTo(fromSeconds(2.5));
  EXPECT_FALSE(robot.fallen());
  EXPECT_GT(robot.groundPose().x(), 0.0);
}

TEST(KinematicRobot, RejectsBadOptions) {
  Rig rig;
  SimWorld world(rig.field);
  KinematicOptions o;
  o.slip = 1.5;
  EXPECT_THROW(KinematicRobot(world, rig.robot, {{0.0, 0.0}, 0.0, "stand"}, o), std::invalid_argument);
}

TEST(SimRobot, APushFellsAStandingRobotAndTeleportStandsItUpElsewhere) {
  Rig rig;
  SimWorld world(rig.field);
  SimRobot nao(world, rig.robot, {{-1.0, 0.0}, 0.0, "stand"});
  ActuatorFrame a;
  a.position = rig.robot.pose("stand");
  a.stiffness.fill(1.0f);
  nao.command(a);
  world.advanceTo(fromSeconds(1.0));
  ASSERT_FALSE(nao.fallen());
  nao.push({8.0, 0.0, 0.0});
  world.advanceTo(fromSeconds(4.0));
  EXPECT_TRUE(nao.fallen());
  nao.teleport({2.0, -1.0}, 1.0);
  world.advanceTo(fromSeconds(6.0));
  EXPECT_FALSE(nao.fallen());
  EXPECT_NEAR(nao.torsoPose().translation().x(), 2.0, 0.05);
  EXPECT_NEAR(nao.torsoPose().translation().y(), -1.0, 0.05);
}

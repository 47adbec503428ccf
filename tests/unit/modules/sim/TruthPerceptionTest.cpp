#include "framework/Broker.h"
#include "framework/Controller.h"
#include "modules/assembly/RobotModels.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/TruthPerception.h"
#include "modules/sim/TruthPercepts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace splkit {
namespace {

FieldDescription field() {
  return fieldFromConfig(
      Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml").root()["field"]);
}

TruthPerceptionParameters exact() {
  TruthPerceptionParameters p;
  p.sigma = 0.0;
  p.sigmaPerMetre = 0.0;
  return p;
}

// A robot standing upright at (x, y, yaw) on the field, head straight, the ball at `ball`.
TruthView standing(double x, double y, double yaw, const Eigen::Vector2d& ball) {
  TruthView v;
  Eigen::Isometry3d robot = Eigen::Isometry3d::Identity();
  robot.translation() = Eigen::Vector3d(x, y, 0.0);
  robot.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  v.torsoToField = robot * vision::torsoToRobot(0.32);
  for (auto c : {vision::Camera::Top, vision::Camera::Bottom})
    v.cameraToField[static_cast<std::size_t>(c)] =
        robot * vision::standingCamera(c, 640, 480).cameraToGround();
  v.balls.push_back(Eigen::Vector3d(ball.x(), ball.y(), 0.05));
  return v;
}

std::size_t count(const vision::CameraPercepts& p) {
  return p.balls.size() + p.lines.size() + p.intersections.size() + p.centreCircle.size() +
         p.penaltyMarks.size() + p.goalPosts.size() + p.robots.size();
}

TEST(TruthPerception, BallInFrontIsSeenBallBehindIsNot) {
  const TruthPerceiver perceiver(field(), exact());
  Random random(1);
  const auto front = perceiver.perceive(vision::Camera::Top, standing(-1.0, 0.0, 0.0, {0.5, 0.0}), random);
  ASSERT_EQ(front.balls.size(), 1u);
  EXPECT_NEAR(front.balls[0].position.x(), 1.5, 1e-9);
  EXPECT_NEAR(front.balls[0].position.y(), 0.0, 1e-9);
  EXPECT_GT(front.balls[0].radiusPx, 5.0);
  for (auto c : {vision::Camera::Top, vision::Camera::Bottom}) {
    const auto behind = perceiver.perceive(c, standing(-1.0, 0.0, 0.0, {-2.5, 0.0}), random);
    EXPECT_TRUE(behind.balls.empty()) << vision::cameraName(c);
  }
  // Too far (7 m ahead, beyond the 6 m limit) is not seen either.
  const auto far = perceiver.perceive(vision::Camera::Top, standing(-3.5, 0.0, 0.0, {3.5, 0.0}), random);
  EXPECT_TRUE(far.balls.empty());
}

TEST(TruthPerception, NoiseZeroGivesExactPositionsAndTheirPixels) {
  const TruthView view = standing(2.5, 1.075, 0.0, {4.0, 1.075});
  const TruthPerceiver perceiver(field(), exact());
  Random random(3);
  const auto top = perceiver.perceive(vision::Camera::Top, view, random);
  const vision::CameraModel model = perceiver.cameraModel(vision::Camera::Top, view);
  ASSERT_EQ(top.balls.size(), 1u);
  EXPECT_NEAR((top.balls[0].position - Eigen::Vector2d(1.5, 0.0)).norm(), 0.0, 1e-9);
  const auto px = model.pointToPixel(Eigen::Vector3d(1.5, 0.0, 0.05));
  ASSERT_TRUE(px);
  EXPECT_NEAR((top.balls[0].pixel - *px).norm(), 0.0, 1e-9);
  // The goal area's corner straight ahead is an L whose bisector points forward-right; where its side
  // line meets the goal line, a T.
  bool sawL = false, sawT = false;
  for (const auto& i : top.intersections) {
    if ((i.position - Eigen::Vector2d(1.425, 0.0)).norm() < 1e-9) {
      sawL = true;
      EXPECT_EQ(i.type, vision::IntersectionType::L);
      EXPECT_NEAR(i.direction, -M_PI / 4, 1e-9);
    }
    if ((i.position - Eigen::Vector2d(1.975, 0.0)).norm() < 1e-9) {
      sawT = true;
      EXPECT_EQ(i.type, vision::IntersectionType::T);
      EXPECT_NEAR(std::abs(i.direction), M_PI, 1e-9);  // the stem runs back toward the field
    }
  }
  EXPECT_TRUE(sawL);
  EXPECT_TRUE(sawT);
  // The near post of that goal (the far one is outside the view), on the ground where SimWorld puts it.
  ASSERT_EQ(top.goalPosts.size(), 1u);
  EXPECT_NEAR((top.goalPosts[0].position - Eigen::Vector2d(4.5 - 0.025 + 0.05 - 2.5, 0.8 - 1.075)).norm(),
              0.0, 1e-9);
  EXPECT_LT(top.goalPosts[0].pixelTop.y(), top.goalPosts[0].pixelBase.y());
  // Every line lies inside the image at both ends (a clipped end on the image's edge).
  ASSERT_FALSE(top.lines.empty());
  auto inside = [](const Eigen::Vector2d& p) {
    return p.x() > -1e-6 && p.y() > -1e-6 && p.x() < 640 + 1e-6 && p.y() < 480 + 1e-6;
  };
  for (const auto& l : top.lines) {
    EXPECT_TRUE(inside(l.pixelFrom)) << l.pixelFrom.transpose();
    EXPECT_TRUE(inside(l.pixelTo)) << l.pixelTo.transpose();
  }
}

TEST(TruthPerception, CentreCircleAndRobotsInTheBottomCamera) {
  TruthView view = standing(-1.0, 0.0, 0.0, {5.0, 3.0});
  TruthRobot other;
  other.torsoToField.translation() = Eigen::Vector3d(-0.2, 0.1, 0.32);
  other.jersey = vision::JerseyColour::Red;
  view.robots.push_back(other);
  const TruthPerceiver perceiver(field(), exact());
  Random random(5);
  const auto bottom = perceiver.perceive(vision::Camera::Bottom, view, random);
  ASSERT_EQ(bottom.centreCircle.size(), 1u);
  EXPECT_NEAR((bottom.centreCircle[0].position - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-9);
  ASSERT_EQ(bottom.robots.size(), 1u);
  EXPECT_EQ(bottom.robots[0].jersey, vision::JerseyColour::Red);
  EXPECT_NEAR((bottom.robots[0].position - Eigen::Vector2d(0.8, 0.1)).norm(), 0.0, 1e-9);
  EXPECT_GT(bottom.robots[0].box[3], 0.0);
}

TEST(TruthPerception, DropoutOneDropsEverything) {
  const TruthView view = standing(2.5, 1.075, 0.0, {3.0, 1.075});
  TruthPerceptionParameters p;
  const TruthPerceiver keepAll(field(), p);
  p.dropout = 1.0;
  const TruthPerceiver dropAll(field(), p);
  Random random(7);
  for (auto c : {vision::Camera::Top, vision::Camera::Bottom}) {
    EXPECT_GT(count(keepAll.perceive(c, view, random)), 0u);
    EXPECT_EQ(count(dropAll.perceive(c, view, random)), 0u);
  }
}

TEST(TruthPerception, NoiseGrowsWithDistanceAndIsSeeded) {
  TruthPerceptionParameters p;
  p.sigma = 0.0;
  p.sigmaPerMetre = 0.05;
  const TruthPerceiver perceiver(field(), p);
  const TruthView view = standing(-1.0, 0.0, 0.0, {0.5, 0.0});
  Random a(11), b(11), c(12);
  const auto pa = perceiver.perceive(vision::Camera::Top, view, a);
  const auto pb = perceiver.perceive(vision::Camera::Top, view, b);
  const auto pc = perceiver.perceive(vision::Camera::Top, view, c);
  ASSERT_EQ(pa.balls.size(), 1u);
  ASSERT_EQ(pc.balls.size(), 1u);
  EXPECT_EQ(pa.balls[0].position, pb.balls[0].position);  // same seed, same bits
  EXPECT_EQ(pa.lines.size(), pb.lines.size());
  EXPECT_NE(pa.balls[0].position, pc.balls[0].position);
  EXPECT_NEAR(pa.balls[0].covariance(0, 0), std::pow(0.05 * 1.5, 2), 1e-12);
  // The noisy position's pixel is what the percept reports.
  const auto px =
      perceiver.cameraModel(vision::Camera::Top, view)
          .pointToPixel(Eigen::Vector3d(pa.balls[0].position.x(), pa.balls[0].position.y(), 0.05));
  ASSERT_TRUE(px);
  EXPECT_NEAR((pa.balls[0].pixel - *px).norm(), 0.0, 1e-9);
}

TEST(TruthPerception, BadParametersAreRefused) {
  TruthPerceptionParameters p;
  p.dropout = 1.5;
  EXPECT_THROW(TruthPerceiver(field(), p), std::invalid_argument);
  p = {};
  p.topSize[0] = 641;
  EXPECT_THROW(TruthPerceiver(field(), p), std::invalid_argument);
}

// The module takes the field model from the run's services (provideModels), never from the
// configuration root, and says what is missing when nobody lent it.
TEST(TruthPerceptionModule, TakesTheFieldFromTheServicesAndNamesItWhenMissing) {
  ModuleFactory factory;
  factory.add<TruthPerception>();
  const Config threads = Config::fromString(
      "threads:\n  - {name: perception, rate_hz: 30, modules: [TruthPerception]}\nexternal_keys: "
      "[sim.truth]\n",
      "threads.yaml");
  {
    Memory memory;
    Broker broker;
    Controller controller(memory, broker, factory);
    try {
      controller.configure(threads.root());
      FAIL() << "configured without a field model";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("TruthPerception needs the field model"), std::string::npos)
          << e.what();
    }
  }
  Services services;
  RobotModels models;
  provideModels(Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml"), nullptr, services,
                models);
  Memory memory;
  Broker broker;
  Controller controller(memory, broker, factory,
                        ModuleEnvironment{nullptr, nullptr, nullptr, nullptr, &services});
  EXPECT_NO_THROW(controller.configure(threads.root()));
}

}  // namespace
}  // namespace splkit

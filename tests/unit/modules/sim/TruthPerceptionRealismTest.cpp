// The realistic truth-perception features (occlusion, misses with distance, the per-frame tilt
// error, false percepts, confidences) and the promise that the defaults keep today's percepts.

#include "framework/Broker.h"
#include "framework/Controller.h"
#include "framework/Hash.h"
#include "framework/ValueTraits.h"
#include "modules/assembly/RobotModels.h"
#include "modules/field/FieldConfig.h"
#include "modules/sim/TruthOcclusion.h"
#include "modules/sim/TruthPerception.h"
#include "modules/sim/TruthPercepts.h"
#include "modules/sim/TruthTilt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace splkit {
namespace {

FieldDescription realismField() {
  return fieldFromConfig(
      Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml").root()["field"]);
}

// A robot standing upright at (x, y, yaw), head straight, with a ball at `ball` (field frame).
TruthView realismView(double x, double y, double yaw, const Eigen::Vector2d& ball) {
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

TruthRobot occluderRobotAt(double x, double y) {
  TruthRobot r;
  r.torsoToField.translation() = Eigen::Vector3d(x, y, 0.32);
  r.jersey = vision::JerseyColour::Red;
  return r;
}

// Numbers rounded to 1e-9 (so that the digest does not hang on the last bit of a libm call), in the
// order the percepts' visit() lists them.
void hashRounded(Hasher& h, const nlohmann::json& j) {
  if (j.is_number()) {
    h.u64(static_cast<std::uint64_t>(std::llround(j.get<double>() * 1e9)));
  } else if (j.is_boolean()) {
    h.u64(j.get<bool>() ? 1 : 0);
  } else if (j.is_array() || j.is_object()) {
    h.u64(j.size());
    for (const auto& e : j)
      hashRounded(h, e);
  }
}

// 40 frames over four views (robots in some), both cameras, one generator: every draw counts.
std::uint64_t perceptsDigest(const TruthPerceptionParameters& params, std::uint64_t seed) {
  const TruthPerceiver perceiver(realismField(), params);
  std::vector<TruthView> views = {
      realismView(-1.0, 0.0, 0.0, {0.5, 0.0}), realismView(2.5, 1.075, 0.0, {4.0, 1.075}),
      realismView(0.0, -2.0, 1.2, {1.0, 0.5}), realismView(-3.0, 2.0, -0.6, {-1.0, 1.0})};
  views[0].robots = {occluderRobotAt(0.0, 0.3), occluderRobotAt(1.5, -0.5)};
  views[2].robots = {occluderRobotAt(0.5, 0.0)};
  Random random(seed);
  Hasher h;
  for (int frame = 0; frame < 40; ++frame) {
    const TruthView& view = views[static_cast<std::size_t>(frame) % views.size()];
    for (auto c : {vision::Camera::Top, vision::Camera::Bottom}) {
      // The percepts only: the camera's view they record came later and is no percept.
      nlohmann::json j = valueToJson(perceiver.perceive(c, view, random));
      j.erase("intrinsics");
      j.erase("cameraToRobot");
      hashRounded(h, j);
    }
  }
  return h.digest();
}

// Recorded from the truth perception as it was before occlusion, misses with distance, tilt, false
// percepts and confidences existed (commit aa8bb14): the defaults must keep those percepts.
TEST(TruthPerception, DefaultsReproduceThePerceptsOfBeforeTheRealisticFeatures) {
  TruthPerceptionParameters p;
  EXPECT_EQ(perceptsDigest(p, 17), 4112944645373997062ULL);
  p.dropout = 0.3;
  EXPECT_EQ(perceptsDigest(p, 18), 14485813957789421261ULL);
  // Each option explicitly off, or on where it has nothing to do: the same percepts.
  TruthPerceptionParameters off;
  off.occlusion = false, off.missPerMetre = 0, off.tiltSigma = 0, off.falseRate = 0;
  off.confidencePerMetre = 0, off.maxMiss = 0.5;
  EXPECT_EQ(perceptsDigest(off, 17), 4112944645373997062ULL);
  TruthPerceptionParameters idle;
  idle.maxMiss = 0.2;  // caps only the distance term
  idle.dropout = 0.3;
  EXPECT_EQ(perceptsDigest(idle, 18), 14485813957789421261ULL);
}

TruthPerceptionParameters exactRealism() {
  TruthPerceptionParameters p;
  p.sigma = 0.0;
  p.sigmaPerMetre = 0.0;
  return p;
}

TEST(TruthPerception, OccludersHideWhatIsBehindThemOnly) {
  const TruthOccluders one({{1.0, 0.0}}, Eigen::Vector3d(0.0, 0.0, 0.5));
  EXPECT_TRUE(one.hides({2.0, 0.0, 0.0}));
  EXPECT_TRUE(one.hides({3.0, 0.1, 0.05}));
  EXPECT_FALSE(one.hides({0.5, 0.0, 0.0}));   // in front of it
  EXPECT_FALSE(one.hides({2.0, 0.4, 0.0}));   // beside its shadow
  EXPECT_FALSE(one.hides({1.05, 0.0, 0.0}));  // at its feet
  EXPECT_FALSE(one.hides({2.0, 0.0, 0.0}, 0));
  // A camera above the robot sees over it to the ground far behind.
  const TruthOccluders low({{1.0, 0.0}}, Eigen::Vector3d(0.0, 0.0, 1.0));
  EXPECT_TRUE(low.hides({2.0, 0.0, 0.0}));
  EXPECT_FALSE(low.hides({6.0, 0.0, 0.0}));
  // A line across the shadow comes out in two pieces, each edge where the shadow's ray grazes the robot.
  const auto parts = one.visibleParts({2.0, -1.0}, {2.0, 1.0});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_NEAR(parts[0].first, 0.0, 1e-12);
  EXPECT_NEAR(parts[1].second, 1.0, 1e-12);
  // The tangent from the origin to the circle of radius r at distance 1 meets x = 2 at y = 2 tan(asin r).
  const double edge = 2 * std::tan(std::asin(TruthOccluders::kRadius));
  EXPECT_NEAR(-1.0 + 2.0 * parts[0].second, -edge, 1e-3);
  EXPECT_NEAR(-1.0 + 2.0 * parts[1].first, edge, 1e-3);
  EXPECT_EQ(TruthOccluders({}, Eigen::Vector3d(0, 0, 0.5)).visibleParts({2, -1}, {2, 1}).size(), 1u);
}

// The near post of the goal ahead lies at (2.025, -0.275) in the robot frame (TruthPerceptionTest).
TEST(TruthPerception, ARobotBetweenTheCameraAndAPostHidesIt) {
  TruthPerceptionParameters p = exactRealism();
  p.occlusion = true;
  const TruthPerceiver perceiver(realismField(), p);
  Random random(21);
  TruthView view = realismView(2.5, 1.075, 0.0, {6.0, 3.0});
  const auto clear = perceiver.perceive(vision::Camera::Top, view, random);
  ASSERT_EQ(clear.goalPosts.size(), 1u);
  view.robots = {occluderRobotAt(2.5 + 1.0, 1.075 - 0.136)};  // halfway along the ray to the post
  const auto hidden = perceiver.perceive(vision::Camera::Top, view, random);
  EXPECT_TRUE(hidden.goalPosts.empty());
  // The robot itself (too near for the top camera) is seen by the bottom one.
  EXPECT_EQ(perceiver.perceive(vision::Camera::Bottom, view, random).robots.size(), 1u);
  // Lines behind it lose their hidden part: less length, and none of what is left lies in its shadow.
  auto length = [](const vision::CameraPercepts& c) {
    double sum = 0;
    for (const auto& l : c.lines)
      sum += (l.to - l.from).norm();
    return sum;
  };
  EXPECT_LT(length(hidden), length(clear) - 0.2);
  const TruthOccluders shadow({{1.0, -0.136}}, perceiver.cameraModel(vision::Camera::Top, view).position());
  for (const auto& l : hidden.lines)
    for (double t = 0.01; t < 1.0; t += 0.05) {
      const Eigen::Vector2d q = l.from + t * (l.to - l.from);
      EXPECT_FALSE(shadow.hides(Eigen::Vector3d(q.x(), q.y(), 0.0))) << q.transpose();
    }
  // Stepped aside by 0.6 m, it hides the post no more; without occlusion it never did.
  view.robots = {occluderRobotAt(2.5 + 1.0, 1.075 + 0.5)};
  EXPECT_EQ(perceiver.perceive(vision::Camera::Top, view, random).goalPosts.size(), 1u);
  view.robots = {occluderRobotAt(2.5 + 1.0, 1.075 - 0.136)};
  const TruthPerceiver blind(realismField(), exactRealism());
  EXPECT_EQ(blind.perceive(vision::Camera::Top, view, random).goalPosts.size(), 1u);
}

TEST(TruthPerception, ABallOrARobotBehindARobotIsHidden) {
  TruthPerceptionParameters p = exactRealism();
  p.occlusion = true;
  const TruthPerceiver perceiver(realismField(), p);
  Random random(22);
  TruthView view = realismView(-1.0, 0.0, 0.0, {1.5, 0.0});
  view.robots = {occluderRobotAt(0.3, 0.0), occluderRobotAt(2.5, 0.05)};
  const auto seen = perceiver.perceive(vision::Camera::Top, view, random);
  EXPECT_TRUE(seen.balls.empty());
  ASSERT_EQ(seen.robots.size(), 1u);
  EXPECT_NEAR(seen.robots[0].position.x(), 1.3, 1e-9);
  view.robots = {occluderRobotAt(0.3, 0.6), occluderRobotAt(2.5, 0.05)};
  const auto aside = perceiver.perceive(vision::Camera::Top, view, random);
  EXPECT_EQ(aside.balls.size(), 1u);
  EXPECT_EQ(aside.robots.size(), 2u);
}

// p = dropout + miss_per_metre * d, capped: measured over many frames of a ball at 1 m and at 4 m.
TEST(TruthPerception, MissesGrowWithDistance) {
  TruthPerceptionParameters p = exactRealism();
  p.dropout = 0.05;
  p.missPerMetre = 0.1;
  p.maxMiss = 0.4;
  const TruthPerceiver perceiver(realismField(), p);
  Random random(23);
  const int frames = 4000;
  auto missRate = [&](double ahead) {
    const TruthView view = realismView(-2.0, 0.0, 0.0, {-2.0 + ahead, 0.0});
    int missed = 0;
    for (int i = 0; i < frames; ++i)
      missed += perceiver.perceive(vision::Camera::Top, view, random).balls.empty() ? 1 : 0;
    return static_cast<double>(missed) / frames;
  };
  // One sigma of a rate over 4000 frames is at most 0.008.
  EXPECT_NEAR(missRate(1.5), 0.20, 0.025);
  EXPECT_NEAR(missRate(3.0), 0.35, 0.03);
  EXPECT_NEAR(missRate(5.0), 0.40, 0.03);  // 0.55 capped
  EXPECT_DOUBLE_EQ(p.missProbability(1.0), 0.15);
  EXPECT_DOUBLE_EQ(p.missProbability(5.0), 0.4);
  p.dropout = 0.6;  // the cap never lowers the constant dropout
  EXPECT_DOUBLE_EQ(p.missProbability(5.0), 0.6);
}

TEST(TruthPerception, TiltMovesAGroundPointByTheSquareOfItsDistance) {
  const double h = 0.5, d = 3.0;
  const Eigen::Vector3d camera(0, 0, h);
  const auto pitched = TruthTilt{0.002, 0.0}.apply(camera, {d, 0.0, 0.0});
  ASSERT_TRUE(pitched);
  EXPECT_NEAR(pitched->x() - d, -(d * d + h * h) / h * 0.002, 0.05 * (d * d + h * h) / h * 0.002);
  EXPECT_NEAR(pitched->y(), 0.0, 1e-12);
  const auto rolled = TruthTilt{0.0, 0.002}.apply(camera, {d, 0.0, 0.0});
  ASSERT_TRUE(rolled);
  EXPECT_NEAR(std::abs(rolled->y()), h * 0.002, 1e-6);  // the ray swings about the forward axis
  // Turned above the horizon, the ray meets no ground.
  EXPECT_FALSE((TruthTilt{-0.3, 0.0}.apply(camera, {d, 0.0, 0.0})));
  const Eigen::Matrix2d cov = TruthTilt::covariance(camera, {d, 0.0, 0.0}, 0.01);
  EXPECT_NEAR(std::sqrt(cov(0, 0)), (d * d + h * h) / h * 0.01, 1e-3);
  EXPECT_NEAR(std::sqrt(cov(1, 1)), h * 0.01, 1e-5);
}

// The (pitch, roll) that moves the reference points onto the tilted ones, by Gauss-Newton; returns the
// largest remaining distance.
double fitTilt(const Eigen::Vector3d& camera, const std::vector<Eigen::Vector3d>& reference,
               const std::vector<Eigen::Vector2d>& tilted, TruthTilt& tilt) {
  tilt = {};
  auto residuals = [&](const TruthTilt& t) {
    Eigen::VectorXd r(2 * reference.size());
    for (std::size_t i = 0; i < reference.size(); ++i)
      r.segment<2>(2 * i) = t.apply(camera, reference[i]).value_or(Eigen::Vector2d(1e3, 1e3)) - tilted[i];
    return r;
  };
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Eigen::VectorXd r = residuals(tilt);
    Eigen::MatrixXd J(r.size(), 2);
    J.col(0) = (residuals({tilt.pitch + 1e-6, tilt.roll}) - r) / 1e-6;
    J.col(1) = (residuals({tilt.pitch, tilt.roll + 1e-6}) - r) / 1e-6;
    const Eigen::Vector2d step = (J.transpose() * J).ldlt().solve(-J.transpose() * r);
    tilt.pitch += step.x(), tilt.roll += step.y();
  }
  const Eigen::VectorXd r = residuals(tilt);
  double worst = 0;
  for (std::size_t i = 0; i < reference.size(); ++i)
    worst = std::max(worst, r.segment<2>(2 * i).norm());
  return worst;
}

// Every point percept of a frame (ball, junctions, marks, posts, robots, line ends) is where one
// (pitch, roll) of that frame puts it; frames differ, by about tilt_sigma.
TEST(TruthPerception, TheTiltErrorMovesAWholeFrameAtOnce) {
  TruthPerceptionParameters p = exactRealism();
  p.tiltSigma = 0.01;
  const TruthPerceiver tilted(realismField(), p), exact(realismField(), exactRealism());
  TruthView view = realismView(2.5, 1.075, 0.0, {4.0, 1.075});
  view.robots = {occluderRobotAt(3.5, 0.2)};
  const Eigen::Vector3d camera = exact.cameraModel(vision::Camera::Top, view).position();
  Random random(24), none(24);
  const auto truth = exact.perceive(vision::Camera::Top, view, none);
  std::vector<Eigen::Vector3d> reference;
  for (const auto& b : truth.balls)
    reference.emplace_back(b.position.x(), b.position.y(), 0.05);
  auto ground = [&](const Eigen::Vector2d& q) { reference.emplace_back(q.x(), q.y(), 0.0); };
  for (const auto& i : truth.intersections)
    ground(i.position);
  for (const auto& g : truth.goalPosts)
    ground(g.position);
  for (const auto& r : truth.robots)
    ground(r.position);
  for (const auto& l : truth.lines)
    ground(l.from), ground(l.to);
  ASSERT_GE(reference.size(), 8u);
  double sumPitch = 0, sumPitch2 = 0, sumRoll2 = 0;
  const int frames = 200;
  for (int f = 0; f < frames; ++f) {
    const auto seen = tilted.perceive(vision::Camera::Top, view, random);
    ASSERT_EQ(seen.lines.size(), truth.lines.size());
    ASSERT_EQ(seen.intersections.size(), truth.intersections.size());
    std::vector<Eigen::Vector2d> moved;
    for (const auto& b : seen.balls)
      moved.push_back(b.position);
    for (const auto& i : seen.intersections)
      moved.push_back(i.position);
    for (const auto& g : seen.goalPosts)
      moved.push_back(g.position);
    for (const auto& r : seen.robots)
      moved.push_back(r.position);
    for (const auto& l : seen.lines)
      moved.push_back(l.from), moved.push_back(l.to);
    ASSERT_EQ(moved.size(), reference.size());
    TruthTilt fit;
    EXPECT_LT(fitTilt(camera, reference, moved, fit), 1e-6) << "frame " << f;
    sumPitch += fit.pitch, sumPitch2 += fit.pitch * fit.pitch, sumRoll2 += fit.roll * fit.roll;
    // The pixels show the truth: the tilt is in the interpretation, not in the image.
    EXPECT_NEAR((seen.balls[0].pixel - truth.balls[0].pixel).norm(), 0.0, 1e-9);
    EXPECT_GT(seen.balls[0].covariance(0, 0), truth.balls[0].covariance(0, 0) + 1e-5);
  }
  EXPECT_NEAR(sumPitch / frames, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(sumPitch2 / frames), 0.01, 0.0015);
  EXPECT_NEAR(std::sqrt(sumRoll2 / frames), 0.01, 0.0015);
}

TEST(TruthPerception, FalsePointsAppearAtTheRequestedRate) {
  TruthPerceptionParameters p = exactRealism();
  p.falseRate = 0.5;
  const TruthPerceiver liar(realismField(), p), honest(realismField(), exactRealism());
  const TruthView view = realismView(2.5, 1.075, 0.0, {4.0, 1.075});
  Random random(25), none(25);
  const auto truth = honest.perceive(vision::Camera::Top, view, none);
  const int frames = 4000;
  std::size_t extraBalls = 0, extraJunctions = 0, extraMarks = 0;
  for (int f = 0; f < frames; ++f) {
    const auto seen = liar.perceive(vision::Camera::Top, view, random);
    ASSERT_EQ(seen.lines.size(), truth.lines.size());
    ASSERT_EQ(seen.goalPosts.size(), truth.goalPosts.size());
    extraBalls += seen.balls.size() - truth.balls.size();
    extraJunctions += seen.intersections.size() - truth.intersections.size();
    extraMarks += seen.penaltyMarks.size() - truth.penaltyMarks.size();
    for (const auto& m : seen.penaltyMarks)
      EXPECT_TRUE(m.pixel.x() >= 0 && m.pixel.x() <= 640 && m.pixel.y() >= 0 && m.pixel.y() <= 480);
  }
  const double total = static_cast<double>(extraBalls + extraJunctions + extraMarks);
  // Poisson: one sigma of the mean over 4000 frames is 0.011.
  EXPECT_NEAR(total / frames, 0.5, 0.04);
  EXPECT_NEAR(extraBalls / total, 0.2, 0.04);
  EXPECT_NEAR(extraJunctions / total, 0.4, 0.05);
}

TEST(TruthPerception, ConfidenceFallsWithDistance) {
  TruthPerceptionParameters p = exactRealism();
  p.confidencePerMetre = 0.2;
  const TruthPerceiver perceiver(realismField(), p);
  Random random(26);
  const auto seen = perceiver.perceive(vision::Camera::Top, realismView(-1.0, 0.0, 0.0, {0.5, 0.0}), random);
  ASSERT_EQ(seen.balls.size(), 1u);
  EXPECT_NEAR(seen.balls[0].confidence, 1.0 / (1.0 + 0.2 * 1.5), 1e-12);
  ASSERT_FALSE(seen.lines.empty());
  for (const auto& l : seen.lines) {
    EXPECT_LT(l.confidence, 1.0);
    EXPECT_GT(l.confidence, 1.0 / (1.0 + 0.2 * 6.0) - 1e-12);
  }
}

TEST(TruthPerception, RealisticOptionsAreSeededAndCheckedAndReachTheModule) {
  TruthPerceptionParameters p;
  p.occlusion = true, p.missPerMetre = 0.05, p.tiltSigma = 0.01, p.falseRate = 0.05;
  p.confidencePerMetre = 0.1;
  EXPECT_EQ(perceptsDigest(p, 31), perceptsDigest(p, 31));
  EXPECT_NE(perceptsDigest(p, 31), perceptsDigest(p, 32));
  TruthPerceptionParameters bad;
  bad.falseRate = -1;
  EXPECT_THROW(TruthPerceiver(realismField(), bad), std::invalid_argument);
  bad = {};
  bad.maxMiss = 1.5;
  EXPECT_THROW(TruthPerceiver(realismField(), bad), std::invalid_argument);
  // The parameter names a scenario's modules section uses; a value out of range is refused.
  ModuleFactory factory;
  factory.add<TruthPerception>();
  const Config threads = Config::fromString(
      "threads:\n  - {name: perception, rate_hz: 30, modules: [TruthPerception]}\nexternal_keys: "
      "[sim.truth]\n",
      "threads.yaml");
  Services services;
  RobotModels models;
  provideModels(Config::loadFile(std::string(SPLKIT_CONFIG_DIR) + "/fields/spl2025.yaml"), nullptr, services,
                models);
  auto configure = [&](const std::string& percepts) {
    const Config parameters =
        Config::fromString("TruthPerception: {percepts: {" + percepts + "}}\n", "p.yaml");
    Memory memory;
    Broker broker;
    Controller controller(memory, broker, factory,
                          ModuleEnvironment{nullptr, nullptr, nullptr, nullptr, &services});
    controller.configure(threads.root(), parameters.root());
  };
  EXPECT_NO_THROW(
      configure("occlusion: true, miss_per_metre: 0.05, max_miss: 0.9, tilt_sigma: 0.01, false_rate: 0.05, "
                "confidence_per_metre: 0.1"));
  EXPECT_ANY_THROW(configure("false_rate: 50"));
  EXPECT_ANY_THROW(configure("tilt_sigma: -0.1"));
}

}  // namespace
}  // namespace splkit

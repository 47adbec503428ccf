#include "perception/localisation/MeasurementModel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "framework/Random.h"

namespace splkit::localisation {
namespace {

constexpr double kModelPi = 3.14159265358979323846;

// The robust mixture for one matched observation, as the header gives it.
double mixture(double m2, double floor = -4) {
  return std::log(std::exp(-0.5 * m2) + std::exp(floor));
}

Observation pointObservation(ObservationKind kind, Eigen::Vector2d z, double sigma = 0.01) {
  Observation o;
  o.kind = kind;
  o.a = o.b = z;
  o.covariance = sigma * sigma * Eigen::Matrix2d::Identity();
  return o;
}

Observation lineObservation(Eigen::Vector2d a, Eigen::Vector2d b) {
  Observation o;
  o.kind = ObservationKind::Line;
  o.a = a;
  o.b = b;
  o.direction = std::atan2(b.y() - a.y(), b.x() - a.x());
  o.hasDirection = true;
  return o;
}

// Point noise of the model: the percept's covariance plus (pointSigma^2 + (sigmaPerMetre d)^2) I.
double pointVariance(double sigma, double distance) {
  return sigma * sigma + 0.05 * 0.05 + std::pow(0.03 * distance, 2);
}

struct MeasurementModels : ::testing::Test {
  FieldDescription field;
  FieldLandmarks landmarks{field};
  MeasurementModel model{landmarks, MeasurementParameters{}};

  double single(const Pose2& pose, const Observation& o) const {
    ObservationSet set;
    set.items.push_back(o);
    return model.logLikelihood(pose, set);
  }
};

TEST_F(MeasurementModels, ALineAsComputedByHandEitherWayRound) {
  // From (-2, 0) facing +x the halfway line is 2 m ahead; it is seen at 2.05 m.
  const Pose2 pose{-2, 0, 0};
  const Observation seen = lineObservation({2.05, -1}, {2.05, 1});
  const double varianceD = 0.08 * 0.08 + std::pow(0.03 * 2.05, 2);  // at the segment's midpoint
  const double m2 = 0.05 * 0.05 / varianceD;
  EXPECT_NEAR(single(pose, seen), mixture(m2), 1e-12);
  EXPECT_NEAR(single(pose, lineObservation({2.05, 1}, {2.05, -1})), mixture(m2), 1e-12);
  // Turned by 0.05 rad: the angle residual adds (0.05 / 0.08)^2; a line's distance from the robot does
  // not change with the heading, so a line seen at 2 m has no distance residual.
  const Pose2 turned{-2, 0, 0.05};
  const Observation straight = lineObservation({2.0, -1}, {2.0, 1});
  EXPECT_NEAR(single(turned, straight), mixture(std::pow(0.05 / 0.08, 2)), 1e-12);
  const Association a = model.associate(pose, seen);
  EXPECT_EQ(a.landmark, static_cast<int>(landmarks.halfwayLine));
  EXPECT_NEAR(a.mahalanobis2, m2, 1e-12);
}

TEST_F(MeasurementModels, ALineMustOverlapItsFieldLine) {
  // The penalty area's front line at x = -2.875 spans |y| <= 1.975. Seen from (-3.875, 0) 1 m ahead, a
  // segment at y 3..4 (robot frame) lies past its end by more than the 0.5 m slack: only the floor.
  const Pose2 pose{-3.875, 0, 0};
  EXPECT_GT(single(pose, lineObservation({1, -1}, {1, 1})), -0.1);
  EXPECT_DOUBLE_EQ(single(pose, lineObservation({1, 3}, {1, 4})), -4.0);
  EXPECT_GT(single(pose, lineObservation({1, 2.2}, {1, 3})), -0.1);  // within the slack
}

TEST_F(MeasurementModels, ATWithItsDirectionAsComputedByHand) {
  // The T where the halfway line meets the +y touch line, stem pointing -y into the field.
  const FieldIntersection* t = nullptr;
  for (const FieldIntersection& x : landmarks.intersections)
    if (x.type == IntersectionType::T && std::abs(x.point.x()) < 1e-9 && x.point.y() > 0) t = &x;
  ASSERT_NE(t, nullptr);
  EXPECT_NEAR(t->direction, -kModelPi / 2, 1e-12);
  const Pose2 pose{0.3, 1.0, kModelPi / 2};
  const Eigen::Vector2d truth = pose.toLocal(t->point);
  Observation o = pointObservation(ObservationKind::Intersection, truth + Eigen::Vector2d(0.03, -0.02));
  o.type = IntersectionType::T;
  o.direction = wrapAngle(t->direction - pose.theta + 0.1);
  o.hasDirection = true;
  const double v = pointVariance(0.01, o.a.norm());
  const double m2 = (0.03 * 0.03 + 0.02 * 0.02) / v + std::pow(0.1 / 0.15, 2);
  EXPECT_NEAR(single(pose, o), mixture(m2), 1e-12);
  // Seen as an L it matches no L junction there: the floor.
  o.type = IntersectionType::L;
  EXPECT_DOUBLE_EQ(single(pose, o), -4.0);
  // The direction wraps: the same T seen with the heading off by 2 pi is the same.
  o.type = IntersectionType::T;
  o.direction += 2 * kModelPi;
  EXPECT_NEAR(single(pose, o), mixture(m2), 1e-12);
}

TEST_F(MeasurementModels, TheCircleWithItsLineAsComputedByHand) {
  const Pose2 pose{-1, 0.2, 0};
  Observation o = pointObservation(ObservationKind::CentreCircle, {1.02, -0.2}, 0.03);
  o.hasDirection = true;
  o.direction = -kModelPi / 2 + 0.05;  // the halfway line, either way round
  const double m2 = 0.02 * 0.02 / pointVariance(0.03, o.a.norm()) + std::pow(0.05 / 0.15, 2);
  EXPECT_NEAR(single(pose, o), mixture(m2), 1e-12);
  o.direction = kModelPi / 2 + 0.05;
  EXPECT_NEAR(single(pose, o), mixture(m2), 1e-12);
  o.hasDirection = false;
  EXPECT_NEAR(single(pose, o), mixture(0.02 * 0.02 / pointVariance(0.03, o.a.norm())), 1e-12);
}

TEST_F(MeasurementModels, AMarkAndAPostPairAsComputedByHand) {
  const Pose2 pose{2.0, -0.5, 0.3};
  const Eigen::Vector2d mark = pose.toLocal(landmarks.penaltyMarks[1]);
  const Observation m = pointObservation(ObservationKind::PenaltyMark, mark + Eigen::Vector2d(-0.04, 0));
  EXPECT_NEAR(single(pose, m), mixture(0.04 * 0.04 / pointVariance(0.01, m.a.norm())), 1e-12);

  ObservationSet posts;
  double expected = 0;
  for (std::size_t i : {2u, 3u}) {
    const Eigen::Vector2d z = pose.toLocal(landmarks.goalPosts[i]) + Eigen::Vector2d(0, 0.05);
    posts.items.push_back(pointObservation(ObservationKind::GoalPost, z, 0.04));
    expected += mixture(0.05 * 0.05 / pointVariance(0.04, z.norm()));
  }
  EXPECT_NEAR(model.logLikelihood(pose, posts), expected, 1e-12);
  EXPECT_EQ(model.associate(pose, posts.items[0]).landmark, 2);
  EXPECT_EQ(model.associate(pose, posts.items[1]).landmark, 3);
}

TEST_F(MeasurementModels, GatingPicksTheBestLandmarkAndOutliersCostTheFloor) {
  const Pose2 pose{-1, 0, 0};
  // Nothing within the gate: exactly the floor, scaled by the confidence.
  Observation far = pointObservation(ObservationKind::GoalPost, {0.5, 0.5});
  EXPECT_EQ(model.associate(pose, far).landmark, -1);
  EXPECT_DOUBLE_EQ(single(pose, far), -4.0);
  far.confidence = 0.5;
  EXPECT_DOUBLE_EQ(single(pose, far), -2.0);
  // A mark 2.7 m ahead of (0.5, 0) facing +x is the +x mark; from the mirrored pose, the -x one.
  const Pose2 mid{0.5, 0, 0};
  const Observation mark = pointObservation(ObservationKind::PenaltyMark, {2.7, 0});
  EXPECT_EQ(model.associate(mid, mark).landmark, 1);
  EXPECT_EQ(model.associate(mirrored(mid), mark).landmark, 0);
}

TEST_F(MeasurementModels, OneFalsePerceptDoesNotOutweighTheRightPose) {
  const Pose2 truth{-2.5, 1.0, 0.4}, wrong{-2.0, 0.5, 0.1};
  ObservationSet set;
  for (const Eigen::Vector2d& p : landmarks.goalPosts)
    if (p.x() < 0) set.items.push_back(pointObservation(ObservationKind::GoalPost, truth.toLocal(p)));
  set.items.push_back(
      pointObservation(ObservationKind::PenaltyMark, truth.toLocal(landmarks.penaltyMarks[0])));
  const double clean = model.logLikelihood(truth, set);
  // A false post 1 m ahead, near no post from the truth.
  set.items.push_back(pointObservation(ObservationKind::GoalPost, {1.0, 0.0}));
  const double withFalse = model.logLikelihood(truth, set);
  EXPECT_NEAR(withFalse, clean - 4.0, 1e-12);  // the false one costs the floor, no more
  EXPECT_GT(withFalse, model.logLikelihood(wrong, set));
}

TEST_F(MeasurementModels, ManyParticlesGiveTheSameAsOneAtATime) {
  Random random(7);
  std::vector<Particle> particles;
  for (int i = 0; i < 40; ++i)
    particles.push_back(
        {{random.uniform(-4.5, 4.5), random.uniform(-3, 3), random.uniform(-kModelPi, kModelPi)}, 1});
  ObservationSet set;
  const Pose2 truth{-1.2, 0.7, -0.6};
  set.items.push_back(lineObservation(truth.toLocal({0, -1}), truth.toLocal({0, 1})));
  set.items.push_back(
      pointObservation(ObservationKind::PenaltyMark, truth.toLocal(landmarks.penaltyMarks[0])));
  particles.push_back({truth, 1});
  std::vector<double> out(particles.size());
  model.logLikelihoods(particles, set, out);
  for (std::size_t i = 0; i < particles.size(); ++i)
    EXPECT_DOUBLE_EQ(out[i], model.logLikelihood(particles[i].pose, set));
  EXPECT_EQ(std::max_element(out.begin(), out.end()) - out.begin(), static_cast<long>(particles.size() - 1));
  // A shorter output span is filled as far as it goes.
  std::vector<double> two(2, 99.0);
  model.logLikelihoods(particles, set, two);
  EXPECT_DOUBLE_EQ(two[1], out[1]);
}

TEST_F(MeasurementModels, BadParametersAreRefused) {
  MeasurementParameters bad;
  bad.lineSigma = 0;
  EXPECT_THROW(MeasurementModel(landmarks, bad), std::invalid_argument);
}

// 150 particles x 20 observations, printed for the record (no threshold: tests do not time).
TEST_F(MeasurementModels, PrintsTheTimeOfAFullFrame) {
  Random random(3);
  std::vector<Particle> particles;
  for (int i = 0; i < 150; ++i)
    particles.push_back({{random.uniform(-1.5, -0.5), random.uniform(0, 1), random.uniform(-0.5, 0.5)}, 1});
  const Pose2 truth{-1, 0.5, 0};
  ObservationSet set;
  for (int i = 0; i < 8; ++i) {
    const double y = -2 + 0.5 * i;
    set.items.push_back(lineObservation(truth.toLocal({0, y}), truth.toLocal({0, y + 0.4})));
  }
  for (const FieldIntersection& x : landmarks.intersections) {
    if (set.items.size() >= 20) break;
    Observation o = pointObservation(ObservationKind::Intersection, truth.toLocal(x.point));
    o.type = x.type;
    o.hasDirection = x.type != IntersectionType::X;
    o.direction = wrapAngle(x.direction - truth.theta);
    set.items.push_back(o);
  }
  std::vector<double> out(particles.size());
  const int repeats = 200;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r)
    model.logLikelihoods(particles, set, out);
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / repeats;
  std::printf("logLikelihoods: 150 particles x %zu observations: %.1f us\n", set.items.size(), us);
  EXPECT_TRUE(std::isfinite(out[0]));
}

}  // namespace
}  // namespace splkit::localisation

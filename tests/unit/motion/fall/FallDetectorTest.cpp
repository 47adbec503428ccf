#include "motion/fall/FallDetector.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

using namespace splkit::motion;

namespace {

constexpr double kCycle = 0.012;
constexpr double kG = 9.81;

// A robot at rest (or turning at `rate`) with its torso at (roll, pitch): the accelerometer reads gravity
// in the torso frame, the feet carry `load` kg.
FallInput sample(double t, double roll, double pitch, Eigen::Vector3d rate = Eigen::Vector3d::Zero(),
                 double load = 5.3) {
  FallInput in;
  in.time = t;
  in.torsoAngle = {roll, pitch};
  in.gyro = rate;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  in.accelerometer = R.transpose() * Eigen::Vector3d(0, 0, kG);
  in.leftFootLoad = in.rightFootLoad = load / 2;
  return in;
}

// A body lying still with the torso's x axis (its front) pointing along `front` and z (its head) along
// `head`, both in the world frame.
FallInput lyingSample(double t, const Eigen::Vector3d& front, const Eigen::Vector3d& head) {
  FallInput in;
  in.time = t;
  Eigen::Matrix3d R;
  R.col(0) = front;
  R.col(2) = head;
  R.col(1) = head.cross(front);
  in.accelerometer = R.transpose() * Eigen::Vector3d(0, 0, kG);
  // What LoLA's angle estimate reports for that orientation (roll about x, then pitch about y).
  in.torsoAngle = {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)))};
  return in;
}

// Falls forward (or sideways: axis 0 roll, 1 pitch; sign > 0 front / right) from upright with a
// constant angular acceleration, until tilt `until`; returns the tilt at detection (or NaN).
double fallAndDetect(FallDetector& d, int axis, double sign, double accel, double until, FallDirection* dir) {
  double angle = 0.0, rate = 0.0, t = 0.0;
  while (std::abs(angle) < until) {
    rate += sign * accel * kCycle;
    angle += rate * kCycle;
    t += kCycle;
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();
    gyro[axis] = rate;
    const FallStatus& s =
        axis == 0 ? d.update(sample(t, angle, 0.0, gyro)) : d.update(sample(t, 0.0, angle, gyro));
    if (s.state == FallState::Falling) {
      *dir = s.direction;
      return std::abs(angle);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TEST(FallDetector, UprightWithNoiseAndSwayStaysUpright) {
  FallDetector d;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  // Walking sway: +-0.1 rad at 2 Hz in roll, +-0.05 in pitch, plus gyro, angle and accelerometer noise.
  for (int i = 0; i < 5000; ++i) {
    const double t = i * kCycle;
    const double roll = 0.1 * std::sin(2 * M_PI * 2 * t), pitch = 0.05 * std::cos(2 * M_PI * 1.3 * t);
    Eigen::Vector3d rate(0.1 * 2 * M_PI * 2 * std::cos(2 * M_PI * 2 * t),
                         -0.05 * 2 * M_PI * 1.3 * std::sin(2 * M_PI * 1.3 * t), 0.0);
    FallInput in = sample(t, roll + 0.01 * noise(rng), pitch + 0.01 * noise(rng), rate);
    in.gyro += 0.05 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    in.accelerometer += 0.5 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    ASSERT_EQ(d.update(in).state, FallState::Upright) << "at t = " << t;
  }
  EXPECT_LT(d.status().detectedAt, 0.0);
}

TEST(FallDetector, AGrowingForwardTiltIsAFrontFallBefore45Degrees) {
  for (const double accel : {2.0, 8.0, 30.0}) {  // rad/s^2: a slow topple to a hard push
    FallDetector d;
    FallDirection dir = FallDirection::None;
    const double at = fallAndDetect(d, 1, +1.0, accel, M_PI / 2, &dir);
    ASSERT_FALSE(std::isnan(at)) << "accel " << accel;
    EXPECT_LT(at, 45.0 * M_PI / 180.0) << "accel " << accel;
    EXPECT_GT(at, 0.2) << "accel " << accel;  // but not at the first wobble
    EXPECT_EQ(dir, FallDirection::Front);
    EXPECT_GT(d.status().detectedAt, 0.0);
  }
}

TEST(FallDetector, ReportsTheDirectionOfBackwardAndSidewaysFalls) {
  struct Case {
    int axis;
    double sign;
    FallDirection expected;
  };
  for (const Case& c : {Case{1, -1.0, FallDirection::Back}, Case{0, +1.0, FallDirection::Right},
                        Case{0, -1.0, FallDirection::Left}}) {
    FallDetector d;
    FallDirection dir = FallDirection::None;
    const double at = fallAndDetect(d, c.axis, c.sign, 10.0, M_PI / 2, &dir);
    ASSERT_FALSE(std::isnan(at));
    EXPECT_LT(at, 45.0 * M_PI / 180.0);
    EXPECT_EQ(dir, c.expected) << fallDirectionName(dir);
  }
}

TEST(FallDetector, AQuickWobbleThatComesBackIsNoFall) {
  FallDetector d;
  // Tilts to 0.3 rad and back within half a second: Unstable at most, then Upright again.
  double t = 0.0;
  for (int i = 0; i < 42; ++i, t += kCycle) {
    const double phase = M_PI * i / 41.0;
    d.update(sample(t, 0.0, 0.3 * std::sin(phase), {0.0, 0.3 * M_PI / 0.5 * std::cos(phase), 0.0}));
    ASSERT_NE(d.state(), FallState::Falling);
  }
  for (int i = 0; i < 50; ++i, t += kCycle)
    d.update(sample(t, 0.0, 0.0));
  EXPECT_EQ(d.state(), FallState::Upright);
}

TEST(FallDetector, LyingOnTheBellyOrBackOrSideIsReportedOnceAtRest) {
  struct Case {
    Eigen::Vector3d front, head;
    LyingSide expected;
  };
  const Case cases[] = {
      {{0, 0, -1}, {1, 0, 0}, LyingSide::Front},  // belly down, head along +x
      {{0, 0, 1}, {-1, 0, 0}, LyingSide::Back},
      {{0, 0, 1}, {0, 1, 0}, LyingSide::Back},  // on the back with the head along +y
      {{1, 0, 0}, {0, 1, 0}, LyingSide::Side},  // on the left side (its y axis points down)
  };
  for (const Case& c : cases) {
    FallDetector d;
    double t = 0.0;
    for (int i = 0; i < 10; ++i, t += kCycle)  // upright first
      d.update(sample(t, 0.0, 0.0));
    // Then lying still: a lying body is a fall (tilt beyond fallenAngle) that comes to rest.
    for (int i = 0; i < 100; ++i, t += kCycle)
      d.update(lyingSample(t, c.front, c.head));
    EXPECT_EQ(d.state(), FallState::Lying);
    EXPECT_EQ(d.status().lying, c.expected) << lyingSideName(d.status().lying);
  }
}

TEST(FallDetector, LyingIsNotReportedWhileTheBodyStillMoves) {
  FallDetector d;
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += kCycle) {
    FallInput in = lyingSample(t, {0, 0, -1}, {1, 0, 0});
    in.gyro = {0.0, 2.0 * std::sin(t * 20), 0.0};  // still bouncing
    d.update(in);
  }
  EXPECT_EQ(d.state(), FallState::Falling);
}

TEST(FallDetector, GettingUpGoesThroughRecoveringBackToUpright) {
  FallDetector d;
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += kCycle)
    d.update(lyingSample(t, {0, 0, -1}, {1, 0, 0}));
  ASSERT_EQ(d.state(), FallState::Lying);
  // The torso rises (a squat before the stand), the feet not yet loaded: Recovering, not Upright.
  for (int i = 0; i < 50; ++i, t += kCycle)
    d.update(sample(t, 0.0, 0.3, Eigen::Vector3d::Zero(), 0.5));
  EXPECT_EQ(d.state(), FallState::Recovering);
  EXPECT_EQ(d.status().lying, LyingSide::Front);
  for (int i = 0; i < 50; ++i, t += kCycle)
    d.update(sample(t, 0.0, 0.02, Eigen::Vector3d::Zero(), 5.0));
  EXPECT_EQ(d.state(), FallState::Upright);
  EXPECT_EQ(d.status().direction, FallDirection::None);
}

TEST(FallDetector, NonFiniteInputsAreIgnored) {
  FallDetector d;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  double t = 0.0;
  for (int i = 0; i < 10; ++i, t += kCycle)
    d.update(sample(t, 0.0, 0.0));
  const FallStatus before = d.status();
  for (int i = 0; i < 200; ++i, t += kCycle) {
    FallInput in = sample(t, 0.0, 1.4, {0.0, 5.0, 0.0});  // would be a fall if it were believed
    switch (i % 6) {
      case 0:
        in.torsoAngle.x() = nan;
        break;
      case 1:
        in.gyro.z() = inf;
        break;
      case 2:
        in.accelerometer.y() = -inf;
        break;
      case 3:
        in.leftFootLoad = nan;
        break;
      case 4:
        in.time = nan;
        break;
      default:
        in.rightFootLoad = inf;
        break;
    }
    EXPECT_NO_THROW(d.update(in));
    ASSERT_EQ(d.state(), FallState::Upright);
  }
  EXPECT_EQ(d.status().since, before.since);
  // Samples out of time order are dropped too.
  d.update(sample(t, 0.0, 0.0));
  d.update(sample(t - 1.0, 0.0, 1.4, {0.0, 5.0, 0.0}));
  d.update(sample(t - 0.5, 0.0, 1.4, {0.0, 5.0, 0.0}));
  EXPECT_EQ(d.state(), FallState::Upright);
  // And valid samples afterwards still work.
  FallDirection dir = FallDirection::None;
  FallDetector fresh;
  EXPECT_FALSE(std::isnan(fallAndDetect(fresh, 1, 1.0, 10.0, M_PI / 2, &dir)));
}

TEST(FallDetector, ParametersAreValidatedByName) {
  EXPECT_NO_THROW(FallDetectorParams{}.validate());
  auto message = [](const FallDetectorParams& p) -> std::string {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  FallDetectorParams p;
  p.restTime = -1.0;
  EXPECT_NE(message(p).find("restTime"), std::string::npos);
  p = {};
  p.criticalAngle = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(p).find("criticalAngle"), std::string::npos);
  p = {};
  p.uprightAngle = 0.5;  // above unstableAngle: no hysteresis band
  EXPECT_NE(message(p).find("uprightAngle"), std::string::npos);
  p = {};
  p.confirmSamples = 0;
  EXPECT_NE(message(p).find("confirmSamples"), std::string::npos);
  p = {};
  p.gravity = 0.0;
  EXPECT_NE(message(p).find("gravity"), std::string::npos);
  p = {};
  p.fallenAngle = 4.0;
  EXPECT_NE(message(p).find("fallenAngle"), std::string::npos);
  EXPECT_THROW(FallDetector{p}, std::invalid_argument);
}

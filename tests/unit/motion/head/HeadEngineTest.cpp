#include "motion/head/HeadEngine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/Random.h"
#include "motion/head/HeadScan.h"
#include "motion/kinematics/HeadKinematics.h"
#include "tests/unit/motion/kinematics/NaoModel.h"

namespace splkit::motion {
namespace {

constexpr double kDt = 0.012;  // the NAO's body cycle

// FACTS.md 1 mounts in the HeadPitch frame (perception/vision/CameraMounts.h has the same numbers).
Eigen::Isometry3d headEngineMount(const Eigen::Vector3d& at, double pitchDown) {
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.translation() = at;
  c.linear() = Eigen::AngleAxisd(pitchDown, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return c;
}
std::array<Eigen::Isometry3d, 2> headEngineMounts() {
  return {headEngineMount({0.05871, 0, 0.06364}, 0.0209), headEngineMount({0.05071, 0, 0.01774}, 0.6929)};
}
HeadEngine naoHeadEngine(HeadEngineParameters p = {}) {
  return HeadEngine(test::nao(), p, headEngineMounts(), fieldScan());
}
// The robot frame in the torso frame for a torso 0.3 m above the ground, upright.
Eigen::Isometry3d standingRobotToTorso() {
  return Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.3));
}
HeadRequest anglesRequest(double yaw, double pitch) {
  HeadRequest r;
  r.mode = HeadRequest::Mode::Angles;
  r.angles = {static_cast<float>(yaw), static_cast<float>(pitch)};
  return r;
}

TEST(HeadEngine, RandomRequestsKeepLimitsSpeedAndAcceleration) {
  HeadEngineParameters p;
  HeadEngine engine = naoHeadEngine(p);
  Random random(22);
  HeadAngles head;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  HeadRequest request;
  int stoppedByTheLimit = 0;
  for (int n = 0; n < 20000; ++n) {
    if (n % 40 == 0) {
      const int kind = static_cast<int>(random.uniform() * 3.0);
      request = kind == 0 ? anglesRequest(random.uniform(-3, 3), random.uniform(-1, 1)) : HeadRequest{};
      if (kind == 1) {
        request.mode = HeadRequest::Mode::LookAt;
        request.target = {static_cast<float>(random.uniform(-4, 4)),
                          static_cast<float>(random.uniform(-4, 4)), 0};
        request.camera = random.uniform() < 0.5 ? 0 : 1;
      } else if (kind == 2) {
        request.mode = HeadRequest::Mode::Scan;
      }
    }
    const HeadAngles next = engine.cycle(request, head, standingRobotToTorso(), kDt);
    ASSERT_LE(std::abs(next.yaw), 2.0857 + 1e-12);
    ASSERT_GE(next.pitch, headPitchLower(next.yaw) - 1e-12);
    ASSERT_LE(next.pitch, headPitchUpper(next.yaw) + 1e-12);
    const Eigen::Vector2d v{(next.yaw - head.yaw) / kDt, (next.pitch - head.pitch) / kDt};
    ASSERT_LE(v.cwiseAbs().maxCoeff(), p.maxSpeed + 1e-9) << "cycle " << n;
    const Eigen::Vector2d acceleration = (v - velocity).cwiseAbs() / kDt;
    ASSERT_LE(acceleration.x(), p.maxAcceleration + 1e-6) << "cycle " << n;
    // The limits win: a pitch still moving when the range that narrows with the yaw closes on it stops
    // at the limit (rarely, after a request that reversed the head).
    const bool atPitchLimit = std::abs(next.pitch - headPitchLower(next.yaw)) < 1e-9 ||
                              std::abs(next.pitch - headPitchUpper(next.yaw)) < 1e-9;
    if (acceleration.y() > p.maxAcceleration + 1e-6) {
      ASSERT_TRUE(atPitchLimit) << "cycle " << n;
      ++stoppedByTheLimit;
    }
    velocity = v;
    head = next;
  }
  EXPECT_EQ(engine.rejected(), 0u);
  EXPECT_LT(stoppedByTheLimit, 20) << "of 20000 cycles";
}

TEST(HeadEngine, AnglesAreReachedAndClampedToTheLimits) {
  HeadEngine engine = naoHeadEngine();
  HeadAngles head;
  for (int n = 0; n < 300; ++n)
    head = engine.cycle(anglesRequest(3.0, 0.5), head, standingRobotToTorso(), kDt);
  EXPECT_DOUBLE_EQ(head.yaw, 2.0857);
  EXPECT_NEAR(head.pitch, headPitchUpper(2.0857), 1e-12) << "the pitch range narrows at the side";
}

TEST(HeadEngine, ARequestedSpeedBelowTheLimitIsKept) {
  HeadEngine engine = naoHeadEngine();
  HeadRequest slow = anglesRequest(1.5, 0.0);
  slow.maxSpeed = 0.5f;
  HeadAngles head;
  double fastest = 0.0;
  for (int n = 0; n < 400; ++n) {
    const HeadAngles next = engine.cycle(slow, head, standingRobotToTorso(), kDt);
    fastest = std::max(fastest, std::abs(next.yaw - head.yaw) / kDt);
    head = next;
  }
  EXPECT_NEAR(fastest, 0.5, 1e-6);
  EXPECT_NEAR(head.yaw, 1.5, 1e-6);
}

TEST(HeadEngine, LookAtPutsTheTargetOnTheCameraAxis) {
  HeadEngine engine = naoHeadEngine();
  const Eigen::Isometry3d robotToTorso = standingRobotToTorso();
  for (std::uint8_t camera : {std::uint8_t{0}, std::uint8_t{1}}) {
    HeadRequest look;
    look.mode = HeadRequest::Mode::LookAt;
    look.camera = camera;
    look.target = camera == 0 ? Eigen::Vector3f(2.0f, 1.0f, 0.05f) : Eigen::Vector3f(0.5f, -0.2f, 0.0f);
    HeadAngles head;
    engine.reset();
    for (int n = 0; n < 200; ++n)
      head = engine.cycle(look, head, robotToTorso, kDt);
    const Eigen::Vector3d seen =
        cameraInTorso(test::nao(), head.yaw, head.pitch, headEngineMounts()[camera]).inverse() *
        (robotToTorso * look.target.cast<double>());
    EXPECT_GT(seen.x(), 0.0);
    EXPECT_LT(std::hypot(seen.y(), seen.z()) / seen.x(), 1e-6) << "camera " << int{camera};
  }
}

TEST(HeadEngine, NonFiniteRequestsHoldTheHeadAndAreCounted) {
  HeadEngine engine = naoHeadEngine();
  const HeadAngles held{0.4, 0.1};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  HeadRequest look;
  look.mode = HeadRequest::Mode::LookAt;
  look.target = {1.0f, static_cast<float>(nan), 0.0f};
  HeadRequest speed = anglesRequest(1.0, 0.0);
  speed.maxSpeed = std::numeric_limits<float>::infinity();
  HeadRequest camera = look;
  camera.target = {1, 0, 0};
  camera.camera = 7;
  for (const HeadRequest& r : {anglesRequest(nan, 0.2), look, speed, camera}) {
    const HeadAngles out = engine.cycle(r, held, standingRobotToTorso(), kDt);
    EXPECT_DOUBLE_EQ(out.yaw, held.yaw);
    EXPECT_DOUBLE_EQ(out.pitch, held.pitch);
  }
  const HeadAngles out = engine.cycle(anglesRequest(1, 0), {nan, 0.0}, standingRobotToTorso(), kDt);
  EXPECT_TRUE(std::isfinite(out.yaw) && std::isfinite(out.pitch));
  EXPECT_EQ(engine.rejected(), 5u);
}

TEST(HeadEngine, ScanVisitsEveryWaypointInTurn) {
  const std::vector<HeadAngles> scan = fieldScan();
  HeadEngine engine = naoHeadEngine();
  HeadRequest request;
  request.mode = HeadRequest::Mode::Scan;
  HeadAngles head{-1.8, 0.05};  // at the first waypoint
  std::vector<int> visits(scan.size(), 0);
  std::size_t last = engine.scanIndex();
  for (int n = 0; n < 3000; ++n) {
    head = engine.cycle(request, head, standingRobotToTorso(), kDt);
    if (engine.scanIndex() != last) ++visits[last], last = engine.scanIndex();
  }
  for (std::size_t i = 0; i < scan.size(); ++i)
    EXPECT_GE(visits[i], 1) << "waypoint " << i;
}

TEST(HeadScan, TheFieldScanCoversTheWholeYawRange) {
  const double hfov = 60.9 * M_PI / 180.0;  // perception/vision/CameraMounts.h
  const std::vector<HeadAngles> scan = fieldScan(1.8);
  const double reach = 1.8 + hfov / 2;
  EXPECT_GE(yawCoverage(scan, hfov, -reach, reach), 0.95);
  for (const HeadAngles& w : scan) {
    EXPECT_LE(std::abs(w.yaw), 1.8 + 1e-12);
    EXPECT_GE(w.pitch, headPitchLower(w.yaw));
    EXPECT_LE(w.pitch, headPitchUpper(w.yaw)) << "every waypoint is within the head's range";
  }
}

TEST(HeadScan, CoverageCountsOnlyWhatTheImagesSee) {
  EXPECT_DOUBLE_EQ(yawCoverage({{0.0, 0.0}}, 1.0, -1.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(yawCoverage({{0.0, 0.0}, {0.2, 0.3}}, 1.0, -1.0, 1.0), 0.6) << "overlaps count once";
  EXPECT_DOUBLE_EQ(yawCoverage({}, 1.0, -1.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(yawCoverage({{0.0, 0.0}}, 1.0, 1.0, -1.0), 0.0);
  EXPECT_EQ(fieldScan(std::numeric_limits<double>::quiet_NaN()).size(), 1u);
}

}  // namespace
}  // namespace splkit::motion

// The camera model against hand-computed geometry, and projection round trips over the image.

#include <gtest/gtest.h>

#include <cmath>

#include "perception/vision/CameraModel.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/Percepts.h"

namespace splkit::vision {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A camera 0.5 m above the ground looking straight ahead, pitched down by `pitch`.
CameraModel levelCamera(double pitch, int w = 640, int h = 480) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, 0.5);
  pose.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return CameraModel(CameraIntrinsics::fromFieldOfView(w, h, 60.9 * kPi / 180, 47.6 * kPi / 180), pose);
}

TEST(CameraModelTest, IntrinsicsFromFieldOfView) {
  const CameraIntrinsics k = CameraIntrinsics::fromFieldOfView(640, 480, kPi / 2, kPi / 2);
  EXPECT_NEAR(k.fx, 320.0, 1e-9);
  EXPECT_NEAR(k.fy, 240.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 320.0);
  EXPECT_DOUBLE_EQ(k.cy, 240.0);
  const CameraIntrinsics half = k.scaled(320, 240);
  EXPECT_NEAR(half.fx, 160.0, 1e-9);
  EXPECT_NEAR(half.cy, 120.0, 1e-9);
  EXPECT_TRUE(k.valid());
  CameraIntrinsics bad = k;
  bad.fx = std::nan("");
  EXPECT_FALSE(bad.valid());
}

TEST(CameraModelTest, OpticalCentreLooksAlongThePitch) {
  // Pitched down 45 degrees from 0.5 m: the optical centre meets the ground 0.5 m ahead.
  const CameraModel cam = levelCamera(kPi / 4);
  const auto g = cam.pixelToGround({320, 240});
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->x(), 0.5, 1e-12);
  EXPECT_NEAR(g->y(), 0.0, 1e-12);
  // A pixel right of the centre looks to the right (negative y).
  const auto right = cam.pixelToGround({400, 240});
  ASSERT_TRUE(right);
  EXPECT_LT(right->y(), 0.0);
  // A pixel below the centre looks nearer.
  const auto below = cam.pixelToGround({320, 300});
  ASSERT_TRUE(below);
  EXPECT_LT(below->x(), 0.5);
}

TEST(CameraModelTest, HorizonOfALevelCameraIsTheCentreRow) {
  const CameraModel cam = levelCamera(0.0);
  EXPECT_NEAR(cam.horizonV(0), 240.0, 1e-9);
  EXPECT_NEAR(cam.horizonV(639), 240.0, 1e-9);
  EXPECT_FALSE(cam.pixelToGround({320, 200}));  // above the horizon: the sky
  EXPECT_TRUE(cam.pixelToGround({320, 260}));
  // Pitched down by a, the horizon moves up by fy tan(a).
  const CameraModel down = levelCamera(0.1);
  EXPECT_NEAR(down.horizonV(320), 240.0 - down.intrinsics().fy * std::tan(0.1), 1e-9);
}

TEST(CameraModelTest, RoundTripsOverTheImage) {
  for (const double pitch : {0.05, 0.3, 0.7}) {
    const CameraModel cam = levelCamera(pitch);
    const Eigen::Matrix3d H = cam.groundToImage();
    double worst = 0;
    for (int v = 0; v < 480; v += 7) {
      for (int u = 0; u < 640; u += 9) {
        const Eigen::Vector2d px(u + 0.5, v + 0.5);
        const auto g = cam.pixelToGround(px);
        if (!g) {
          EXPECT_LT(v, cam.horizonV(px.x()) + 1);
          continue;
        }
        const auto back = cam.pointToPixel({g->x(), g->y(), 0.0});
        ASSERT_TRUE(back);
        worst = std::max(worst, (*back - px).norm());
        const Eigen::Vector3d h = H * Eigen::Vector3d(g->x(), g->y(), 1.0);
        worst = std::max(worst, (h.head<2>() / h.z() - px).norm());
      }
    }
    EXPECT_LT(worst, 1e-6) << "pitch " << pitch;
  }
}

TEST(CameraModelTest, PointsBehindTheCameraHaveNoPixel) {
  const CameraModel cam = levelCamera(0.2);
  EXPECT_FALSE(cam.pointToPixel({-1.0, 0.0, 0.0}));
  EXPECT_TRUE(cam.pointToPixel({2.0, 0.0, 0.0}));
  EXPECT_TRUE(cam.inImage(*cam.pointToPixel({2.0, 0.0, 0.0})));
  EXPECT_FALSE(cam.inImage(*cam.pointToPixel({2.0, 5.0, 0.0})));
}

TEST(CameraModelTest, PlanesAboveTheGround) {
  // A point at ball height: back-projection onto z = 0.05 recovers it.
  const CameraModel cam = levelCamera(0.4);
  const Eigen::Vector3d ball(1.7, -0.3, 0.05);
  const auto px = cam.pointToPixel(ball);
  ASSERT_TRUE(px);
  const auto g = cam.pixelToGround(*px, 0.05);
  ASSERT_TRUE(g);
  EXPECT_NEAR((*g - ball.head<2>()).norm(), 0.0, 1e-9);
  // The plane above the camera is never met by a ray looking down.
  EXPECT_FALSE(cam.pixelToGround({320, 400}, 1.0));
}

TEST(CameraModelTest, SphereRadiusShrinksWithDistance) {
  const CameraModel cam = levelCamera(0.3);
  const double near = cam.sphereRadiusPixels({1.0, 0.0}, 0.05);
  const double far = cam.sphereRadiusPixels({4.0, 0.0}, 0.05);
  EXPECT_GT(near, 3.5 * far);
  // At 4 m the ball (0.1 m) spans about f * 0.1 / 4 pixels.
  const double f = cam.intrinsics().fx;
  EXPECT_NEAR(2 * far, f * 0.1 / std::hypot(4.0, 0.45), 0.5);
  EXPECT_EQ(cam.sphereRadiusPixels({-2.0, 0.0}, 0.05), 0.0);
}

TEST(CameraModelTest, GroundCovarianceGrowsWithDistance) {
  const CameraModel cam = levelCamera(0.3);
  const auto pNear = cam.pointToPixel({1.0, 0.0, 0.0});
  const auto pFar = cam.pointToPixel({4.0, 0.0, 0.0});
  ASSERT_TRUE(pNear && pFar);
  const Eigen::Matrix2d cNear = cam.groundCovariance(*pNear, 1.0, 0.01);
  const Eigen::Matrix2d cFar = cam.groundCovariance(*pFar, 1.0, 0.01);
  EXPECT_GT(cFar(0, 0), 10 * cNear(0, 0));
  // Along the viewing direction the error is larger than across it.
  EXPECT_GT(cFar(0, 0), cFar(1, 1));
  EXPECT_NEAR(cFar(0, 1), cFar(1, 0), 1e-12);
}

TEST(CameraModelTest, StandingNaoCameras) {
  const CameraModel top = standingCamera(Camera::Top, 640, 480);
  const CameraModel bottom = standingCamera(Camera::Bottom, 320, 240);
  // Heights from FACTS 1: torso 0.32 + neck 0.1265 + mount.
  EXPECT_NEAR(top.position().z(), 0.32 + 0.1265 + 0.06364, 1e-9);
  EXPECT_NEAR(bottom.position().z(), 0.32 + 0.1265 + 0.01774, 1e-9);
  // The bottom camera looks steeply down: its centre meets the ground within a metre.
  const auto g = bottom.pixelToGround({160, 120});
  ASSERT_TRUE(g);
  EXPECT_GT(g->x(), 0.3);
  EXPECT_LT(g->x(), 1.0);
  // Yawing the head turns the view.
  const CameraModel left = standingCamera(Camera::Top, 640, 480, 0.5, 0.3);
  const auto gl = left.pixelToGround({320, 240});
  ASSERT_TRUE(gl);
  EXPECT_NEAR(std::atan2(gl->y(), gl->x()), 0.5, 0.05);
}

// Percepts record the camera that took them (recordView), and viewOf() gives it back; what was never
// recorded, or is no camera, gives nothing.
TEST(CameraModelTest, PerceptsRecordTheirCamera) {
  const CameraModel camera = levelCamera(0.3);
  CameraPercepts p;
  EXPECT_FALSE(viewOf(p).has_value());  // nothing recorded
  recordView(p, camera);
  EXPECT_EQ(p.width, 640);
  const std::optional<CameraModel> back = viewOf(p);
  ASSERT_TRUE(back.has_value());
  const auto a = camera.pointToPixel({2.0, 0.3, 0.05}), b = back->pointToPixel({2.0, 0.3, 0.05});
  ASSERT_TRUE(a && b);
  EXPECT_NEAR((*a - *b).norm(), 0.0, 1e-9);
  CameraPercepts scaled = p, nan = p, negative = p;
  scaled.cameraToRobot(0, 0) = 2.0;  // no rotation
  nan.cameraToRobot(1, 3) = std::nan("");
  negative.intrinsics[0] = -500;
  for (const CameraPercepts* bad : {&scaled, &nan, &negative})
    EXPECT_FALSE(viewOf(*bad).has_value());
}

}  // namespace
}  // namespace splkit::vision

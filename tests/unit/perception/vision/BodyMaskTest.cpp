// The body mask against hand-placed boxes, and its exact test against ray casting through the boxes.

#include "perception/vision/BodyMask.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "perception/vision/CameraMounts.h"
#include "perception/vision/VisionPipeline.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

constexpr double kPiOver2 = 1.57079632679489661923;

BodyBox boxAt(const Eigen::Vector3d& centre, const Eigen::Vector3d& halfSize, double yaw = 0.0) {
  BodyBox b;
  b.pose.translation() = centre;
  b.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.halfSize = halfSize;
  return b;
}

// A NAO's bottom camera with the head pitched 0.5 rad down (the optical axis 68 degrees below the
// horizon; the image's bottom row looks 2 degrees past straight down), torso 0.314 m up (the stand).
CameraModel bottomCamera() {
  return standingCamera(Camera::Bottom, 640, 480, 0.0, 0.5, 0.314);
}

// Does the ray through an image point meet the box in front of the camera? (Slab test in the box's
// frame: the independent answer.)
bool rayHitsBox(const CameraModel& camera, const BodyBox& box, const Eigen::Vector2d& pixel) {
  const Eigen::Isometry3d toBox = box.pose.inverse();
  const Eigen::Vector3d o = toBox * camera.position();
  const Eigen::Vector3d d = toBox.linear() * camera.groundRay(pixel);
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(o[i]) > box.halfSize[i]) return false;
      continue;
    }
    double a = (-box.halfSize[i] - o[i]) / d[i], b = (box.halfSize[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

// The same through pixel (u, v)'s centre: what masked() must say.
bool rayHitsBox(const CameraModel& camera, const BodyBox& box, int u, int v) {
  return rayHitsBox(camera, box, {u + 0.5, v + 0.5});
}

TEST(BodyMask, ABoxStraightBelowTheBottomCameraCoversTheBottomRows) {
  const CameraModel camera = bottomCamera();
  const Eigen::Vector3d c = camera.position();
  // 30 x 30 cm, 4 cm high, on the ground under the camera.
  const BodyBox box = boxAt({c.x(), c.y(), 0.02}, {0.15, 0.15, 0.02});
  BodyMask mask;
  ASSERT_TRUE(mask.compute(camera, std::span<const BodyBox>(&box, 1)));
  EXPECT_EQ(mask.width(), 640);
  EXPECT_EQ(mask.height(), 480);
  EXPECT_FALSE(mask.empty());
  EXPECT_EQ(mask.partCount(), 1u);
  for (int u = 200; u < 440; u += 10) {
    EXPECT_TRUE(mask.masked(u, 479)) << u;
    EXPECT_LT(mask.firstMaskedRow(u), 470) << u;
    EXPECT_FALSE(mask.masked(u, 0)) << u;
    EXPECT_GT(mask.firstMaskedRow(u), 0) << u;
  }
  EXPECT_FALSE(mask.masked(-1, 479));
  EXPECT_FALSE(mask.masked(320, 480));
  EXPECT_EQ(mask.firstMaskedRow(-1), 480);
  EXPECT_EQ(mask.firstMaskedRow(640), 480);
}

TEST(BodyMask, ABoxBehindTheCameraMasksNothing) {
  const CameraModel camera = standingCamera(Camera::Top, 640, 480);
  const BodyBox behind = boxAt({-0.5, 0.0, 0.3}, {0.1, 0.1, 0.1});
  BodyMask mask;
  ASSERT_TRUE(mask.compute(camera, std::span<const BodyBox>(&behind, 1)));
  EXPECT_TRUE(mask.empty());
  EXPECT_EQ(mask.partCount(), 0u);
  for (int u = 0; u < 640; ++u)
    ASSERT_EQ(mask.firstMaskedRow(u), 480) << u;
  // Outside the image to the side: nothing either.
  ASSERT_TRUE(mask.compute(camera, std::vector<BodyBox>{boxAt({1.0, 3.0, 0.3}, {0.1, 0.1, 0.1})}));
  EXPECT_TRUE(mask.empty());
}

TEST(BodyMask, APartPartlyBehindTheCameraIsClippedNotInverted) {
  // A strip on the ground along the heading, from 1 m behind the top camera to 2 m ahead, 10 cm wide.
  const CameraModel camera = standingCamera(Camera::Top, 640, 480);
  const double camZ = camera.position().z();  // 0.32 + 0.1265 + 0.06364 (CameraMounts)
  const BodyBox strip = boxAt({0.5, 0.0, 0.0}, {1.5, 0.05, 0.001});
  BodyMask mask;
  ASSERT_TRUE(mask.compute(camera, std::span<const BodyBox>(&strip, 1)));
  // Its far end, 2 m ahead (1.94 m from the camera), is the highest point of its image: 0.0209 rad of
  // camera pitch plus atan(camZ / 1.94) below the axis.
  const double fy = camera.intrinsics().fy;
  const double farV = 240 + fy * std::tan(std::atan(camZ / (2.0 - camera.position().x())) - 0.0209);
  EXPECT_NEAR(mask.firstMaskedRow(320), farV, 2.0);
  EXPECT_TRUE(mask.masked(320, 479));
  EXPECT_TRUE(mask.masked(310, 479));
  EXPECT_FALSE(mask.masked(360, 479));  // the strip is ~20 px either side of the centre at the bottom row
  // The part behind the camera does not come back inverted above the horizon or elsewhere.
  for (int u = 0; u < 640; ++u)
    ASSERT_GE(mask.firstMaskedRow(u), farV - 2.0) << u;
  for (int u = 0; u < 640; u += 4)
    for (int v = 0; v < 480; v += 4)
      ASSERT_EQ(mask.masked(u, v), rayHitsBox(camera, strip, u, v)) << u << "," << v;
}

TEST(BodyMask, ExactTestAgreesWithRayCastingAndTheContourIsConservative) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> pos(-0.6, 0.6), size(0.01, 0.3), angle(-3.14, 3.14);
  std::uniform_real_distribution<double> headYaw(-1.0, 1.0), headPitch(-0.6, 0.5);
  BodyMask mask;  // reused: every frame's reset must forget the last
  int pixels = 0, mismatches = 0, maskedPixels = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const CameraModel camera = standingCamera(trial % 2 ? Camera::Top : Camera::Bottom, 320, 240,
                                              headYaw(rng), headPitch(rng), 0.32);
    std::vector<BodyBox> boxes;
    while (boxes.size() < 4) {
      BodyBox b = boxAt(camera.position() + Eigen::Vector3d(pos(rng), pos(rng), pos(rng)),
                        {size(rng), size(rng), size(rng)}, angle(rng));
      b.pose.rotate(Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()));
      // Not around the camera itself (points within 1 mm of its plane are cut off).
      const Eigen::Vector3d local = b.pose.inverse() * camera.position();
      if ((local.cwiseAbs() - b.halfSize).maxCoeff() < 0.05) continue;
      boxes.push_back(b);
    }
    ASSERT_TRUE(mask.compute(camera, boxes));
    for (int u = 0; u < 320; ++u) {
      for (int v = 0; v < 240; ++v) {
        bool hit = false;
        for (const BodyBox& b : boxes)
          hit = hit || rayHitsBox(camera, b, u, v);
        const bool m = mask.masked(u, v);
        ++pixels;
        maskedPixels += m;
        mismatches += m != hit;
        if (m) {
          ASSERT_GE(v, mask.firstMaskedRow(u)) << "trial " << trial << " pixel " << u << "," << v;
        }
        // The contour holds what a part covers anywhere in the pixel, not only at its centre: try the
        // pixel's top corners.
        if (v >= mask.firstMaskedRow(u) || (u + v) % 3 != 0) continue;
        for (const BodyBox& b : boxes) {
          ASSERT_FALSE(rayHitsBox(camera, b, {u + 0.01, v + 0.01}) ||
                       rayHitsBox(camera, b, {u + 0.99, v + 0.01}))
              << "trial " << trial << " pixel " << u << "," << v << " above the contour";
        }
      }
    }
  }
  EXPECT_GT(maskedPixels, pixels / 20);  // the trials do mask something
  // Only pixels whose centre lies on an outline within rounding may disagree.
  EXPECT_LE(mismatches, pixels / 100000) << mismatches << " of " << pixels;
}

TEST(BodyMask, PointSetsAndBadParts) {
  const CameraModel camera = bottomCamera();
  BodyMask mask;
  const std::vector<Eigen::Vector3d> none;
  EXPECT_FALSE(mask.addPart(none)) << "before reset: no image";
  ASSERT_TRUE(mask.reset(camera));
  EXPECT_FALSE(mask.addPart(none));
  std::vector<Eigen::Vector3d> many(BodyMask::kMaxPartPoints + 1, Eigen::Vector3d(0.2, 0, 0));
  EXPECT_FALSE(mask.addPart(many));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(mask.addPart(std::vector<Eigen::Vector3d>{{0.2, 0, 0}, {nan, 0, 0}}));
  EXPECT_TRUE(mask.empty());
  // A triangle on the ground in front of the feet: its hull, with the test at the pixel centres.
  const std::vector<Eigen::Vector3d> triangle{{0.15, -0.05, 0}, {0.15, 0.05, 0}, {0.25, 0, 0}};
  ASSERT_TRUE(mask.addPart(triangle));
  ASSERT_EQ(mask.partCount(), 1u);
  EXPECT_EQ(mask.outline(0).size(), 3u);
  EXPECT_TRUE(mask.outline(1).empty());
  const auto apex = camera.pointToPixel(triangle[2]);
  const auto left = camera.pointToPixel(triangle[1]);
  ASSERT_TRUE(apex && left);
  const Eigen::Vector2d inside = (*apex + *left + *camera.pointToPixel(triangle[0])) / 3.0;
  EXPECT_TRUE(mask.masked(static_cast<int>(inside.x()), static_cast<int>(inside.y())));
  EXPECT_FALSE(mask.masked(static_cast<int>(apex->x()), static_cast<int>(apex->y()) - 3));
  EXPECT_FALSE(mask.masked(static_cast<int>(left->x()) - 3, static_cast<int>(left->y())));
  // A bad camera: no image, every part refused.
  CameraIntrinsics bad = camera.intrinsics();
  bad.fx = 0;
  EXPECT_FALSE(mask.reset(CameraModel(bad, camera.cameraToGround())));
  EXPECT_FALSE(mask.addPart(triangle));
  EXPECT_EQ(mask.width(), 0);
}

// The pipeline with a mask: the field features and robots are not looked for below its contour.
TEST(BodyMask, ThePipelineLooksForNothingInTheMask) {
  // 1.5 m behind the halfway line, facing it: the line, the circle and the far half in view.
  CameraRenderer renderer(visiontest::standardField());
  RenderScene scene;
  scene.field = &visiontest::standardField();
  scene.robots.push_back(visiontest::standingRobot({-0.5, 0.4}, kPiOver2, JerseyColour::Blue));
  visiontest::View view;
  view.robot = Eigen::Vector3d(-1.5, 0.0, 0.0);
  const visiontest::Frame frame = visiontest::render(renderer, scene, view);
  // A flat "body" on the ground from 0.2 to 2.0 m ahead, 6 m wide: the lower part of the image.
  const BodyBox body = boxAt({1.1, 0.0, 0.005}, {0.9, 3.0, 0.005});
  BodyMask mask;
  ASSERT_TRUE(mask.compute(frame.robotCamera, std::span<const BodyBox>(&body, 1)));
  const int contour = mask.firstMaskedRow(320);
  ASSERT_GT(contour, 300);
  ASSERT_LT(contour, 400);
  const auto lowest = [](const CameraPercepts& p) {
    double v = 0;
    for (const LinePercept& l : p.lines)
      v = std::max({v, l.pixelFrom.y(), l.pixelTo.y()});
    for (const RobotPercept& r : p.robots)
      v = std::max(v, r.pixelFoot.y());
    return v;
  };
  VisionPipeline plain, masked;
  const CameraPercepts without = plain.process(frame.view(), frame.robotCamera);
  ASSERT_FALSE(without.lines.empty());
  ASSERT_FALSE(without.robots.empty());
  EXPECT_GT(lowest(without), contour + 10) << "the unmasked frame has lines and the robot in the masked part";
  VisionDebug debug;
  const CameraPercepts with = masked.process(frame.view(), frame.robotCamera, &debug, &mask);
  EXPECT_FALSE(with.lines.empty()) << "the far lines above the mask are still found";
  EXPECT_LE(lowest(with), contour + 3);
  EXPECT_EQ(debug.bodyMask.firstMaskedRow(320), contour) << "kept for annotation";
  // A mask of another size is an error, as a camera of another size is.
  BodyMask small;
  ASSERT_TRUE(small.reset(standingCamera(Camera::Top, 320, 240)));
  EXPECT_THROW(masked.process(frame.view(), frame.robotCamera, nullptr, &small), ImageError);
}

}  // namespace
}  // namespace splkit::vision

#include "modules/sim/CameraRenderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit {
namespace {

// Not `Frame`: a unity batch of this binary meets framework/Memory.h after this file, and its
// splkit::Frame must stay unambiguous.
using RenderedFrame = visiontest::Frame;
using visiontest::View;

struct Yuv {
  int y, u, v;
};

Yuv pixelAt(const RenderedFrame& f, const Eigen::Vector2d& px) {
  const int u = static_cast<int>(px.x()), v = static_cast<int>(px.y());
  const auto view = f.view();
  return {view.y(u, v), view.cb(u, v), view.cr(u, v)};
}

Yuv pixelOfPoint(const RenderedFrame& f, const Eigen::Vector3d& fieldPoint) {
  const auto px = f.fieldCamera.pointToPixel(fieldPoint);
  const bool seen = px && f.fieldCamera.inImage(*px);
  EXPECT_TRUE(seen) << "point " << fieldPoint.transpose() << " not in the image";
  return seen ? pixelAt(f, *px) : Yuv{-1, -1, -1};
}

bool isGreen(const Yuv& c) {
  return c.u < 118 && c.v < 116 && c.y < 160;
}

double meanOf(const RenderedFrame& f, int channel) {  // 0: Y, 1: U, 2: V
  const auto view = f.view();
  double sum = 0;
  for (int v = 0; v < view.height; ++v)
    for (int u = 0; u < view.width; ++u)
      sum += channel == 0 ? view.y(u, v) : channel == 1 ? view.cb(u, v) : view.cr(u, v);
  return sum / (view.width * view.height);
}

ImagingSettings clean() {
  ImagingSettings im;
  im.noiseSigma = 0;
  return im;
}

// A robot standing at (-2, 0) facing +x, as in the benchmark's typical frame.
View typicalView() {
  View view;
  view.robot = Eigen::Vector3d(-2, 0, 0);
  return view;
}

RenderRobot robotAt(double x, double y, double heading, vision::JerseyColour jersey) {
  RenderRobot r;
  r.torsoToField.translation() = Eigen::Vector3d(x, y, 0.32);
  r.torsoToField.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.torsoHeight = 0.32;
  r.jersey = jersey;
  return r;
}

// One renderer for all tests: its texture takes a while to build, and render() is const.
CameraRenderer& sharedRenderer() {
  static CameraRenderer renderer(visiontest::standardField());
  return renderer;
}

class CameraRendererTest : public ::testing::Test {
 protected:
  CameraRenderer& renderer = sharedRenderer();
};

TEST_F(CameraRendererTest, OutputSizeFollowsTheIntrinsics) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  for (const auto& [w, h] :
       {std::pair{640, 480}, std::pair{320, 240}, std::pair{1280, 960}, std::pair{102, 50}}) {
    View view = typicalView();
    view.width = w, view.height = h;
    const RenderedFrame f = visiontest::render(renderer, scene, view);
    EXPECT_EQ(f.yuyv.size(), static_cast<std::size_t>(w) * h * 2) << w << "x" << h;
  }
}

TEST_F(CameraRendererTest, LinesAreWhiteAndTheCarpetGreen) {
  RenderScene scene;
  scene.field = &visiontest::standardField();
  const RenderedFrame f = visiontest::render(renderer, scene, typicalView(), clean());
  // On the halfway line outside the centre circle, and on the centre circle.
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0.9, 0), Eigen::Vector3d(0, -1.0, 0),
        Eigen::Vector3d(-visiontest::standardField().centreCircleRadius(), 0, 0)}) {
    const Yuv c = pixelOfPoint(f, p);
    EXPECT_GT(c.y, 190) << p.transpose();
    EXPECT_NEAR(c.u, 128, 12) << p.transpose();
    EXPECT_NEAR(c.v, 128, 12) << p.transpose();
  }
  // Between lines.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-0.2, 0.4, 0), Eigen::Vector3d(1.5, -1.0, 0)}) {
    const Yuv c = pixelOfPoint(f, p);
    EXPECT_TRUE(isGreen(c)) << p.transpose() << ": " << c.y << " " << c.u << " " << c.v;
  }
}

TEST_F(CameraRendererTest, NothingGreenWellAboveTheHorizon) {
  RenderScene scene;
  scene.field = &visiontest::standardField();
  const RenderedFrame f = visiontest::render(renderer, scene, typicalView(), clean());
  const auto view = f.view();
  int green = 0, total = 0;
  for (int u = 0; u < view.width; u += 4) {
    const int top = static_cast<int>(f.fieldCamera.horizonV(u + 0.5)) - 10;
    for (int v = 0; v < std::min(top, view.height); v += 2, ++total)
      green += isGreen({view.y(u, v), view.cb(u, v), view.cr(u, v)});
  }
  ASSERT_GT(total, 1000);
  EXPECT_LT(green, total / 100);
}

TEST_F(CameraRendererTest, BallShowsBlackAndWhitePrint) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  const RenderedFrame f = visiontest::render(renderer, scene, typicalView(), clean());
  const auto centre = f.fieldCamera.pointToPixel(scene.balls[0].centre);
  ASSERT_TRUE(centre);
  EXPECT_FALSE(isGreen(pixelAt(f, *centre)));
  const double radius = f.fieldCamera.sphereRadiusPixels({0, 0}, 0.05);
  ASSERT_GT(radius, 5);
  int bright = 0, dark = 0, green = 0;
  const auto view = f.view();
  for (int v = static_cast<int>(centre->y() - radius); v <= centre->y() + radius; ++v)
    for (int u = static_cast<int>(centre->x() - radius); u <= centre->x() + radius; ++u) {
      if (std::hypot(u + 0.5 - centre->x(), v + 0.5 - centre->y()) > 0.8 * radius) continue;
      const Yuv c{view.y(u, v), view.cb(u, v), view.cr(u, v)};
      bright += c.y > 180;
      dark += c.y < 70;
      green += isGreen(c);
    }
  EXPECT_GT(bright, 5);
  EXPECT_GT(dark, 5);
  EXPECT_EQ(green, 0);
}

TEST_F(CameraRendererTest, BallRollingTurnsItsPrint) {
  RenderScene a = visiontest::sceneWithBall({0, 0}), b = a;
  b.balls[0].orientation = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const RenderedFrame fa = visiontest::render(renderer, a, typicalView(), clean());
  const RenderedFrame fb = visiontest::render(renderer, b, typicalView(), clean());
  EXPECT_NE(fa.yuyv, fb.yuyv);
}

TEST_F(CameraRendererTest, RobotHidesTheBallBehindIt) {
  RenderScene scene = visiontest::sceneWithBall({0, 0});
  const RenderedFrame open = visiontest::render(renderer, scene, typicalView(), clean());
  scene.robots.push_back(robotAt(-1.0, 0.0, M_PI, vision::JerseyColour::Red));
  const RenderedFrame hidden = visiontest::render(renderer, scene, typicalView(), clean());
  const Yuv seen = pixelOfPoint(open, scene.balls[0].centre);
  const Yuv behind = pixelOfPoint(hidden, scene.balls[0].centre);
  EXPECT_LT(seen.v, 150);
  EXPECT_GT(behind.v, 165) << "the red jersey should cover the ball";
  // And the ball in front of a robot covers it.
  RenderScene front = visiontest::sceneWithBall({-0.5, 0.0});
  front.robots.push_back(robotAt(0.5, 0.0, M_PI, vision::JerseyColour::Blue));
  const RenderedFrame f = visiontest::render(renderer, front, typicalView(), clean());
  const Yuv c = pixelOfPoint(f, front.balls[0].centre);
  EXPECT_NEAR(c.u, 128, 15);
  EXPECT_NEAR(c.v, 128, 15);
}

TEST_F(CameraRendererTest, JerseyColoursShowOnTheTorso) {
  RenderScene scene;
  scene.field = &visiontest::standardField();
  scene.robots.push_back(robotAt(0.0, 0.4, M_PI, vision::JerseyColour::Blue));
  scene.robots.push_back(robotAt(0.0, -0.4, M_PI, vision::JerseyColour::Yellow));
  const RenderedFrame f = visiontest::render(renderer, scene, typicalView(), clean());
  const Yuv blue = pixelOfPoint(f, {0.0, 0.4, 0.36});
  const Yuv yellow = pixelOfPoint(f, {0.0, -0.4, 0.36});
  EXPECT_GT(blue.u, 160);
  EXPECT_LT(yellow.u, 90);
  EXPECT_GT(yellow.y, 130);
  // The head above the torso is light grey.
  const Yuv head = pixelOfPoint(f, {0.0, 0.4, 0.32 + 0.1265 + 0.1});
  EXPECT_GT(head.y, 120);
  EXPECT_NEAR(head.u, 128, 12);
}

TEST_F(CameraRendererTest, LyingRobotFollowsItsTorso) {
  RenderScene scene;
  scene.field = &visiontest::standardField();
  RenderRobot r = robotAt(0.0, 0.0, 0.0, vision::JerseyColour::Red);
  r.torsoToField.translation().z() = 0.06;
  r.torsoToField.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.robots.push_back(r);
  const RenderedFrame f = visiontest::render(renderer, scene, typicalView(), clean());
  // Torso lies on its front with the legs pointing towards -x: the jersey is near the ground at the
  // torso origin, and nothing stands up at the standing torso height.
  EXPECT_GT(pixelOfPoint(f, {0.0, 0.0, 0.1}).v, 165);
  EXPECT_LT(pixelOfPoint(f, {0.0, 0.0, 0.45}).v, 150);
}

TEST_F(CameraRendererTest, GoalPostIsWhiteAndAboveTheHorizon) {
  RenderScene scene;
  scene.field = &visiontest::standardField();
  View view;
  view.robot = Eigen::Vector3d(2.5, 0.5, 0.0);
  const RenderedFrame f = visiontest::render(renderer, scene, view, clean());
  const auto& field = visiontest::standardField();
  const double r = field.goal.postDiameter / 2;
  const Eigen::Vector3d post(field.length / 2 + r, field.goal.innerWidth / 2 + r, 0.7);
  const auto px = f.fieldCamera.pointToPixel(post);
  ASSERT_TRUE(px && f.fieldCamera.inImage(*px));
  const Yuv c = pixelAt(f, *px);
  EXPECT_GT(c.y, 170);
  EXPECT_NEAR(c.u, 128, 12);
  EXPECT_NEAR(c.v, 128, 12);
  EXPECT_LT(px->y(), f.fieldCamera.horizonV(px->x()));
  // Between the posts below the crossbar the net does not look like a solid white wall.
  const auto view2 = f.view();
  const auto inGoal = f.fieldCamera.pointToPixel({field.length / 2 + field.goal.depth, 0.0, 0.4});
  ASSERT_TRUE(inGoal);
  int white = 0, n = 0;
  for (int dv = -6; dv <= 6; ++dv)
    for (int du = -6; du <= 6; ++du, ++n)
      white += view2.y(static_cast<int>(inGoal->x()) + du, static_cast<int>(inGoal->y()) + dv) > 190;
  EXPECT_LT(white, n * 3 / 4);
}

TEST_F(CameraRendererTest, SameSeedSameBytesOtherSeedOtherNoise) {
  RenderScene scene = visiontest::sceneWithBall({0, 0});
  scene.robots.push_back(robotAt(1.0, 0.8, M_PI, vision::JerseyColour::Red));
  ImagingSettings im;
  im.seed = 7;
  const RenderedFrame a = visiontest::render(renderer, scene, typicalView(), im);
  const RenderedFrame b = visiontest::render(renderer, scene, typicalView(), im);
  EXPECT_EQ(a.yuyv, b.yuyv);
  im.seed = 8;
  const RenderedFrame c = visiontest::render(renderer, scene, typicalView(), im);
  EXPECT_NE(a.yuyv, c.yuyv);
  // The noise has about the configured sigma on Y.
  const RenderedFrame d = visiontest::render(renderer, scene, typicalView(), clean());
  double sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < a.yuyv.size(); i += 2) {
    const int diff = a.yuyv[i] - d.yuyv[i];
    if (d.yuyv[i] > 20 && d.yuyv[i] < 235) sum2 += diff * diff, ++n;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), im.noiseSigma, 0.3);
}

TEST_F(CameraRendererTest, RendersFromSeveralThreadsAlike) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  const RenderedFrame reference = visiontest::render(renderer, scene, typicalView());
  RenderedFrame a, b;
  std::thread ta([&] { a = visiontest::render(renderer, scene, typicalView()); });
  std::thread tb([&] { b = visiontest::render(renderer, scene, typicalView()); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.yuyv, reference.yuyv);
  EXPECT_EQ(b.yuyv, reference.yuyv);
}

TEST_F(CameraRendererTest, ExposureScalesTheLight) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  ImagingSettings im = clean();
  const double normal = meanOf(visiontest::render(renderer, scene, typicalView(), im), 0);
  im.exposure = 0.5;
  const double dark = meanOf(visiontest::render(renderer, scene, typicalView(), im), 0);
  EXPECT_NEAR(dark, 0.5 * normal, 0.05 * normal);
}

TEST_F(CameraRendererTest, ColourTemperatureShiftsChroma) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  ImagingSettings im = clean();
  const RenderedFrame neutral = visiontest::render(renderer, scene, typicalView(), im);
  im.colourTemperature = 3000;
  const RenderedFrame warm = visiontest::render(renderer, scene, typicalView(), im);
  im.colourTemperature = 9000;
  const RenderedFrame cool = visiontest::render(renderer, scene, typicalView(), im);
  EXPECT_LT(meanOf(warm, 1), meanOf(neutral, 1) - 5);  // less blue
  EXPECT_GT(meanOf(warm, 2), meanOf(neutral, 2) + 5);  // more red
  EXPECT_GT(meanOf(cool, 1), meanOf(neutral, 1) + 3);
  EXPECT_LT(meanOf(cool, 2), meanOf(neutral, 2) - 3);
  EXPECT_NEAR(meanOf(warm, 0), meanOf(neutral, 0), 12);  // about the same brightness
}

TEST_F(CameraRendererTest, BlurSoftensEdges) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  ImagingSettings im = clean();
  auto roughness = [](const RenderedFrame& f) {
    const auto view = f.view();
    double sum = 0;
    for (int v = 0; v < view.height; ++v)
      for (int u = 1; u < view.width; ++u)
        sum += std::abs(view.y(u, v) - view.y(u - 1, v));
    return sum;
  };
  const RenderedFrame sharp = visiontest::render(renderer, scene, typicalView(), im);
  im.blur = 1.0;
  const RenderedFrame soft = visiontest::render(renderer, scene, typicalView(), im);
  EXPECT_LT(roughness(soft), 0.8 * roughness(sharp));
  EXPECT_NEAR(meanOf(soft, 0), meanOf(sharp, 0), 1.0);
}

TEST_F(CameraRendererTest, BadInputThrows) {
  const RenderScene scene = visiontest::sceneWithBall({0, 0});
  std::vector<std::uint8_t> out;
  const Eigen::Isometry3d pose = visiontest::robotToField(Eigen::Vector3d(-2, 0, 0)) *
                                 vision::standingCamera(vision::Camera::Top, 640, 480).cameraToGround();
  vision::CameraIntrinsics k = vision::cameraIntrinsics(640, 480);
  vision::CameraIntrinsics bad = k;
  bad.fx = 0;
  EXPECT_THROW(renderer.render(scene, vision::CameraModel(bad, pose), {}, out), std::invalid_argument);
  bad = k;
  bad.width = 641;
  EXPECT_THROW(renderer.render(scene, vision::CameraModel(bad, pose), {}, out), std::invalid_argument);
  bad = k;
  bad.height = 0;
  EXPECT_THROW(renderer.render(scene, vision::CameraModel(bad, pose), {}, out), std::invalid_argument);
  ImagingSettings im;
  im.blur = 2;
  EXPECT_THROW(renderer.render(scene, vision::CameraModel(k, pose), im, out), std::invalid_argument);
  im = {};
  im.exposure = -1;
  EXPECT_THROW(renderer.render(scene, vision::CameraModel(k, pose), im, out), std::invalid_argument);
  RenderScene badScene = scene;
  badScene.balls[0].centre.x() = std::nan("");
  EXPECT_THROW(renderer.render(badScene, vision::CameraModel(k, pose), {}, out), std::invalid_argument);
  badScene = scene;
  badScene.robots.push_back(robotAt(0, 0, 0, vision::JerseyColour::Red));
  badScene.robots[0].torsoHeight = -1;
  EXPECT_THROW(renderer.render(badScene, vision::CameraModel(k, pose), {}, out), std::invalid_argument);
  try {
    bad = k;
    bad.width = 641;
    renderer.render(scene, vision::CameraModel(bad, pose), {}, out);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
  }
}

TEST_F(CameraRendererTest, CameraInsideARobotOrLookingUpDoesNotCrash) {
  RenderScene scene = visiontest::sceneWithBall({-2.0, 0.0});
  scene.robots.push_back(robotAt(-2.0, 0.0, 0.0, vision::JerseyColour::Black));
  View view = typicalView();
  view.headPitch = -0.67;
  const RenderedFrame f = visiontest::render(renderer, scene, view);
  EXPECT_EQ(f.yuyv.size(), 640u * 480 * 2);
  vision::CameraModel up(vision::cameraIntrinsics(320, 240),
                         Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.5) *
                                           Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY())));
  std::vector<std::uint8_t> out;
  renderer.render(scene, up, {}, out);
  EXPECT_EQ(out.size(), 320u * 240 * 2);
}

// The ground and the hall are drawn in runs per row (carpet by mip level, hall floor, walls, and an exact
// path where each ends): from any pose, however tilted, rolled, high, low or far outside the hall, every
// pixel must be written by one of them. The buffer starts as a pattern (Y 1) no renderer colour makes.
TEST_F(CameraRendererTest, EveryPixelIsWrittenFromAnyPose) {
  RenderScene scene = visiontest::sceneWithBall({0.5, 0.3});
  scene.robots.push_back(robotAt(1.5, -0.5, 2.0, vision::JerseyColour::Red));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int poses = 0;
  for (int i = 0; i < 60; ++i) {
    const double reach = i % 5 == 4 ? 30.0 : 6.0;  // some cameras far outside the hall
    const Eigen::Vector3d at(reach * (2 * unit(rng) - 1), reach * (2 * unit(rng) - 1),
                             i % 7 == 0 ? 0.002 : 0.05 + 5.0 * unit(rng) * unit(rng));
    const Eigen::Matrix3d turn =
        (Eigen::AngleAxisd(2 * M_PI * unit(rng), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(M_PI * (unit(rng) - 0.5), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(i % 3 == 0 ? M_PI * (2 * unit(rng) - 1) : 0.0, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = at;
    pose.linear() = turn;
    const int w = i % 2 == 0 ? 320 : 102, h = i % 2 == 0 ? 240 : 76;
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 2, 1);
    renderer.render(scene, vision::CameraModel(vision::cameraIntrinsics(w, h), pose), clean(), out);
    int unwritten = 0;
    for (std::size_t k = 0; k < out.size(); k += 2)
      unwritten += out[k] == 1;
    EXPECT_EQ(unwritten, 0) << "pose " << i << " at " << at.transpose();
    ++poses;
  }
  EXPECT_EQ(poses, 60);
}

}  // namespace
}  // namespace splkit

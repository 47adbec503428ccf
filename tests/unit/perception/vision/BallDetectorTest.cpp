#include "perception/vision/BallDetector.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/vision/CameraMounts.h"
#include "perception/vision/FieldColour.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

// A synthetic scene drawn with OpenCV: a green carpet, white lines, balls with a black print; the field
// colour classes set by hand from the carpet's colour.
struct Synthetic {
  CameraModel camera;
  cv::Mat bgr;
  FieldColour colour;
  std::vector<std::uint8_t> yuyv;
  YuyvView view() { return YuyvView(yuyv.data(), bgr.cols, bgr.rows); }
  void finish() { yuyv = yuyvFromBgr(bgr); }
};

FieldColour handColour(const cv::Vec3b& green) {
  int y, u, v;
  bgrToYuv(green[0], green[1], green[2], y, u, v);
  FieldColour c;
  c.valid = true;
  c.uPeak = u, c.vPeak = v, c.chromaRadius = 22;
  c.yMin = std::max(0, y - 60), c.yMax = std::min(255, y + 60), c.yMean = y;
  c.whiteY = y + 40, c.whiteMaxChroma = 40, c.blackY = std::max(0, y - 50);
  return c;
}

Synthetic carpet(int w, int h, Camera cam = Camera::Top, bool noise = true) {
  Synthetic s;
  s.camera = standingCamera(cam, w, h);
  const cv::Vec3b green(40, 140, 50);
  s.bgr = cv::Mat(h, w, CV_8UC3, cv::Scalar(green[0], green[1], green[2]));
  // Above the horizon: a grey hall.
  const int horizon = static_cast<int>(s.camera.horizonV(w / 2.0));
  if (horizon > 0) s.bgr(cv::Rect(0, 0, w, std::min(h, horizon))).setTo(cv::Scalar(120, 120, 120));
  if (noise) {
    cv::Mat n(h, w, CV_8UC3);
    cv::RNG rng(7);
    rng.fill(n, cv::RNG::NORMAL, 0, 3);
    cv::add(s.bgr, n, s.bgr, cv::noArray(), CV_8UC3);
  }
  s.colour = handColour(green);
  return s;
}

cv::Point2d toCv(const Eigen::Vector2d& p) {
  return {p.x(), p.y()};
}

// A white ground line between two robot-frame points, 5 cm wide.
void drawLine(Synthetic& s, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized(), n(-d.y(), d.x());
  std::vector<cv::Point> poly;
  const Eigen::Vector2d corners[] = {a + 0.025 * n, b + 0.025 * n, b - 0.025 * n, a - 0.025 * n};
  for (const Eigen::Vector2d& q : corners) {
    const auto p = s.camera.pointToPixel({q.x(), q.y(), 0});
    if (!p) return;
    poly.emplace_back(static_cast<int>(std::lround(p->x())), static_cast<int>(std::lround(p->y())));
  }
  cv::fillConvexPoly(s.bgr, poly, cv::Scalar(235, 235, 235), cv::LINE_AA);
}

// A ball on the ground at a robot-frame point: white disk, black patches, faint shading.
Eigen::Vector2d drawBall(Synthetic& s, const Eigen::Vector2d& at, double* radiusOut = nullptr) {
  const auto p = s.camera.pointToPixel({at.x(), at.y(), 0.05});
  const double r = s.camera.sphereRadiusPixels(at, 0.05);
  const cv::Point2d c = toCv(*p);
  const int shift = 4;
  const auto fp = [&](cv::Point2d q) {
    return cv::Point(static_cast<int>(std::lround(q.x * 16)), static_cast<int>(std::lround(q.y * 16)));
  };
  cv::circle(s.bgr, fp(c), static_cast<int>(std::lround(r * 16)), cv::Scalar(225, 225, 225), cv::FILLED,
             cv::LINE_AA, shift);
  cv::circle(s.bgr, fp(c), static_cast<int>(std::lround(r * 0.3 * 16)), cv::Scalar(25, 25, 25), cv::FILLED,
             cv::LINE_AA, shift);
  for (int i = 0; i < 5; ++i) {
    const double a = 2 * 3.14159265358979 * i / 5 + 0.3;
    cv::circle(s.bgr, fp(c + cv::Point2d(0.75 * r * std::cos(a), 0.75 * r * std::sin(a))),
               static_cast<int>(std::lround(r * 0.22 * 16)), cv::Scalar(25, 25, 25), cv::FILLED, cv::LINE_AA,
               shift);
  }
  if (radiusOut) *radiusOut = r;
  return *p;
}

std::vector<BallPercept> detect(Synthetic& s, const BallDetector& d = BallDetector()) {
  s.finish();
  return d.detect(s.view(), s.camera, s.colour, FieldBoundaryPercept{});
}

TEST(BallDetectorSynthetic, FindsBallAtOneTwoFourMetres) {
  for (double x : {1.0, 2.0, 4.0}) {
    for (int w : {640, 320}) {
      // The top camera sees the ground from about 1.1 m on.
      Synthetic s = carpet(w, w * 3 / 4, x < 1.5 ? Camera::Bottom : Camera::Top);
      const Eigen::Vector2d truth(x, x < 1.5 ? 0.1 : 0.3);
      drawBall(s, truth);
      drawLine(s, {x + 0.3, -3}, {x + 0.3, 3});
      const auto balls = detect(s);
      ASSERT_FALSE(balls.empty()) << "x " << x << " width " << w;
      EXPECT_LT((balls.front().position - truth).norm(), 0.05 * x) << "x " << x << " width " << w;
      EXPECT_EQ(balls.size(), 1u);
      EXPECT_FALSE(balls.front().tracked);
      EXPECT_GT(balls.front().confidence, 0.5);
    }
  }
}

TEST(BallDetectorSynthetic, FindsFarBall) {
  for (int w : {640}) {
    Synthetic s = carpet(w, w * 3 / 4);
    const Eigen::Vector2d truth(5.0, -0.4);
    drawBall(s, truth);
    const auto balls = detect(s);
    ASSERT_FALSE(balls.empty()) << w;
    EXPECT_LT((balls.front().position - truth).norm(), 0.05 * 5.0) << w;
  }
}

TEST(BallDetectorSynthetic, FindsCloseBallAboveATooLowBoundary) {
  // A ball 0.3 m ahead in the bottom camera, with a boundary far below it (a line across a close view
  // taken for the carpet's edge): the top of the green overrules it.
  Synthetic s = carpet(640, 480, Camera::Bottom);
  s.camera = standingCamera(Camera::Bottom, 640, 480, 0.0, 0.3);  // head down: the ball fully in view
  const Eigen::Vector2d truth(0.3, 0.05);
  double r = 0;
  const Eigen::Vector2d px = drawBall(s, truth, &r);
  ASSERT_TRUE(s.camera.inImage(px, r + 2));
  drawLine(s, {0.45, -1}, {0.45, 1});
  s.finish();
  FieldBoundaryPercept low;
  low.points = {{0.0, px.y() + 2.0 * r}, {640.0, px.y() + 2.0 * r}};
  const auto balls = BallDetector().detect(s.view(), s.camera, s.colour, low);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_LT((balls.front().position - truth).norm(), 0.02);
}

TEST(BallDetectorSynthetic, FindsCloseBallOnASlantedLine) {
  // The line runs under the ball at a slant, so that scans into it run on past the outline on two
  // opposite sides: the circle of the expected radius is found from the points on the rest of it.
  for (const double slant : {0.5, -0.5, 1.0}) {
    Synthetic s = carpet(640, 480, Camera::Bottom);
    s.camera = standingCamera(Camera::Bottom, 640, 480, 0.0, 0.3);
    const Eigen::Vector2d truth(0.3, 0.0);
    drawLine(s, truth - Eigen::Vector2d(1.0, slant), truth + Eigen::Vector2d(1.0, slant));
    drawBall(s, truth);
    const auto balls = detect(s);
    ASSERT_FALSE(balls.empty()) << "slant " << slant;
    EXPECT_LT((balls.front().position - truth).norm(), 0.02) << "slant " << slant;
    EXPECT_GT(balls.front().confidence, 0.5) << "slant " << slant;
  }
}

TEST(BallDetectorSynthetic, NoBallOnLinesAndPenaltyMark) {
  Synthetic s = carpet(640, 480);
  drawLine(s, {1.0, -3}, {1.0, 3});
  drawLine(s, {0.5, 0.5}, {5.0, 0.5});
  drawLine(s, {1.6, -0.05}, {1.6, 0.05});  // a penalty mark's cross
  drawLine(s, {1.55, 0.0}, {1.65, 0.0});
  EXPECT_TRUE(detect(s).empty());
}

// Rendered frames: a robot at (-2, 0) looking along +x, unless a test says otherwise.
struct Rendered {
  visiontest::Frame frame;
  FieldColour colour;
  std::vector<BallPercept> balls;
};

Rendered renderAndDetect(const RenderScene& scene, const visiontest::View& view,
                         const ImagingSettings& imaging = {}) {
  static const CameraRenderer renderer(visiontest::standardField());
  CameraRenderer r = renderer;
  Rendered out;
  out.frame = visiontest::render(r, scene, view, imaging);
  out.colour = estimateFieldColour(out.frame.view(), out.frame.robotCamera, FieldColourParameters{});
  out.balls = BallDetector().detect(out.frame.view(), out.frame.robotCamera, out.colour, {});
  return out;
}

visiontest::View viewFrom(const Eigen::Vector3d& pose, Camera camera = Camera::Top, int width = 640) {
  visiontest::View v;
  v.robot = pose;
  v.camera = camera;
  v.width = width;
  v.height = width * 3 / 4;
  return v;
}

TEST(BallDetectorRendered, FindsBallAtOneTwoFourMetres) {
  const Eigen::Vector3d pose(-2.0, 0.5, 0.0);
  for (double d : {1.0, 2.0, 4.0}) {
    for (int w : {640, 320}) {
      const Eigen::Vector2d field(pose.x() + d, pose.y() - 0.2);
      const Rendered r = renderAndDetect(visiontest::sceneWithBall(field),
                                         viewFrom(pose, d < 1.5 ? Camera::Bottom : Camera::Top, w));
      const Eigen::Vector2d truth = visiontest::toRobot(pose, field);
      ASSERT_EQ(r.balls.size(), 1u) << "d " << d << " width " << w;
      EXPECT_LT((r.balls.front().position - truth).norm(), 0.05 * d) << "d " << d << " width " << w;
      EXPECT_GT(r.balls.front().confidence, 0.5);
      // The covariance grows with the distance and is positive definite.
      EXPECT_GT(r.balls.front().covariance.determinant(), 0.0);
    }
  }
}

TEST(BallDetectorRendered, FindsBallFiveMetresAway) {
  const Eigen::Vector3d pose(-1.0, -0.5, 0.1);
  for (int w : {640, 320}) {
    const Eigen::Vector2d field(3.9, 0.0);
    const Rendered r = renderAndDetect(visiontest::sceneWithBall(field), viewFrom(pose, Camera::Top, w));
    const Eigen::Vector2d truth = visiontest::toRobot(pose, field);
    ASSERT_GT(truth.norm(), 4.9);
    ASSERT_FALSE(r.balls.empty()) << w;
    EXPECT_LT((r.balls.front().position - truth).norm(), 0.05 * truth.norm()) << w;
  }
}

TEST(BallDetectorRendered, FindsBallCutByTheImageBorder) {
  const Eigen::Vector3d pose(-2.0, 0.0, 0.0);
  const CameraModel cam = standingCamera(Camera::Top, 640, 480);
  // Bearing of the left image border at 2 m: the ball's centre right on it.
  const auto g = cam.pixelToGround({0.0, 330.0}, 0.05);
  ASSERT_TRUE(g);
  const Eigen::Vector2d robotFrame = *g;
  const Eigen::Vector2d field =
      (visiontest::robotToField(pose) * Eigen::Vector3d(robotFrame.x(), robotFrame.y(), 0)).head<2>();
  const Rendered r = renderAndDetect(visiontest::sceneWithBall(field), viewFrom(pose));
  ASSERT_FALSE(r.balls.empty());
  EXPECT_LT((r.balls.front().position - robotFrame).norm(), 0.05 * robotFrame.norm());
  EXPECT_LT(r.balls.front().pixel.x(), 4.0);
}

TEST(BallDetectorRendered, FindsCloseBallOnASlantedLine) {
  // A bench frame: a ball 0.3 m ahead in the bottom camera, resting on a line that crosses under it at a
  // slant; scans into the line run on past the outline on two opposite sides.
  const Eigen::Vector3d pose(-0.19697, 2.369758, 0.677911);
  const Eigen::Vector2d field(0.03107, 2.564688);
  visiontest::View view = viewFrom(pose, Camera::Bottom);
  view.headYaw = 0.196402;
  view.headPitch = 0.411352;
  const Rendered r = renderAndDetect(visiontest::sceneWithBall(field), view);
  const Eigen::Vector2d truth = visiontest::toRobot(pose, field);
  ASSERT_NEAR(truth.norm(), 0.3, 0.01);
  ASSERT_FALSE(r.balls.empty());
  EXPECT_LT((r.balls.front().position - truth).norm(), 0.03);
}

TEST(BallDetectorRendered, FindsBallPartlyHiddenByARobot) {
  const Eigen::Vector3d pose(-2.0, 0.0, 0.0);
  // A robot 1.5 m ahead; the ball 2.5 m ahead, a third of it behind the robot's leg.
  RenderScene scene = visiontest::sceneWithBall({0.5, 0.21});
  scene.robots.push_back(visiontest::standingRobot({-0.5, 0.0}, 3.14159, JerseyColour::Red));
  const Rendered r = renderAndDetect(scene, viewFrom(pose));
  ASSERT_FALSE(r.balls.empty());
  EXPECT_LT((r.balls.front().position - Eigen::Vector2d(2.5, 0.21)).norm(), 0.05 * 2.5);
}

TEST(BallDetectorRendered, NoBallAmongLinesMarksRobotsAndPosts) {
  // Views of the penalty mark, the goal, the centre circle and robots, without a ball.
  const Eigen::Vector3d poses[] = {{1.5, 0.3, 0.0}, {2.8, -0.6, 0.2}, {-1.5, 0.5, -0.2}, {-3.0, 1.0, 3.0}};
  int frame = 0;
  for (const Eigen::Vector3d& pose : poses) {
    for (Camera cam : {Camera::Top, Camera::Bottom}) {
      RenderScene scene;
      scene.field = &visiontest::standardField();
      const Eigen::Vector2d ahead(pose.x() + 2.0 * std::cos(pose.z()), pose.y() + 2.0 * std::sin(pose.z()));
      scene.robots.push_back(
          visiontest::standingRobot(ahead + Eigen::Vector2d(0.0, 0.4), 1.0, JerseyColour::Blue));
      scene.robots.push_back(
          visiontest::standingRobot(ahead + Eigen::Vector2d(1.0, -0.6), 2.0, JerseyColour::Black));
      ImagingSettings imaging;
      imaging.seed = ++frame;
      const Rendered r = renderAndDetect(scene, viewFrom(pose, cam), imaging);
      EXPECT_TRUE(r.balls.empty())
          << "pose " << pose.transpose() << " camera " << cameraName(cam) << " ball at "
          << (r.balls.empty() ? Eigen::Vector2d::Zero() : r.balls[0].pixel).transpose();
    }
  }
}

TEST(BallDetectorRendered, NoisyAndDarkFramesStillFindTheBall) {
  const Eigen::Vector3d pose(-2.0, 0.0, 0.0);
  ImagingSettings noisy;
  noisy.noiseSigma = 8.0;
  ImagingSettings dark;
  dark.exposure = 0.4;
  for (const ImagingSettings& imaging : {noisy, dark}) {
    const Rendered r = renderAndDetect(visiontest::sceneWithBall({1.0, 0.3}), viewFrom(pose), imaging);
    ASSERT_FALSE(r.balls.empty()) << "exposure " << imaging.exposure << " noise " << imaging.noiseSigma;
    EXPECT_LT((r.balls.front().position - Eigen::Vector2d(3.0, 0.3)).norm(), 0.05 * 3.0);
  }
}

TEST(BallDetectorRendered, GreenTopBoundaryBridgesARobot) {
  const Eigen::Vector3d pose(-2.0, 0.0, 0.0);
  RenderScene scene;
  scene.field = &visiontest::standardField();
  scene.robots.push_back(visiontest::standingRobot({0.0, 0.0}, 3.14159, JerseyColour::Blue));
  const Rendered r = renderAndDetect(scene, viewFrom(pose));
  const FieldBoundaryPercept b = greenTopBoundary(r.frame.view(), r.frame.robotCamera, r.colour);
  ASSERT_GE(b.points.size(), 2u);
  // The carpet's far edge (6.7 m away, level camera) lies just below the horizon; the robot in front of it
  // must not pull the boundary down to its feet.
  const auto edge = r.frame.robotCamera.pointToPixel({7.2, 0.0, 0.0});
  ASSERT_TRUE(edge);
  EXPECT_NEAR(b.vAt(320.0), edge->y(), 6.0);
}

TEST(BallDetectorSynthetic, BadInputIsAnError) {
  Synthetic s = carpet(640, 480);
  s.finish();
  const BallDetector d;
  EXPECT_THROW(d.detect(YuyvView(), s.camera, s.colour, {}), ImageError);
  EXPECT_THROW(d.detect(YuyvView(s.yuyv.data(), 320, 240), s.camera, s.colour, {}), ImageError);
  FieldColour invalid;
  EXPECT_TRUE(d.detect(s.view(), s.camera, invalid, {}).empty());
}

}  // namespace
}  // namespace splkit::vision

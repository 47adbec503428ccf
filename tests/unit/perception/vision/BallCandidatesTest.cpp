#include "perception/vision/BallCandidates.h"

#include <gtest/gtest.h>

#include "perception/vision/BallPatch.h"
#include "tests/unit/perception/vision/VisionFixture.h"

namespace splkit::vision {
namespace {

struct RenderedBall {
  visiontest::Frame frame;
  Eigen::Vector2d pixel;
  double radius = 0;
};

RenderedBall renderedBall(const Eigen::Vector2d& ball, ImagingSettings imaging = {}) {
  static const CameraRenderer renderer(visiontest::standardField());
  visiontest::View view;
  view.robot = Eigen::Vector3d(-2.0, 0.0, 0.0);
  RenderedBall s;
  s.frame = visiontest::render(renderer, visiontest::sceneWithBall(ball), view, imaging);
  const Eigen::Vector2d g = visiontest::toRobot(view.robot, ball);
  s.pixel = *s.frame.robotCamera.pointToPixel({g.x(), g.y(), 0.05});
  s.radius = s.frame.robotCamera.sphereRadiusPixels(g, 0.05);
  return s;
}

bool hasCandidateOn(const std::vector<BallCandidate>& c, const RenderedBall& s) {
  return std::any_of(c.begin(), c.end(), [&](const BallCandidate& k) {
    // Candidates are loose about size (the print's contrast peaks in a window smaller than the ball):
    // the classifier, trained on candidates like these, judges them.
    return (k.centre - s.pixel).norm() < 0.6 * s.radius + 1 && k.radius > s.radius / 2 &&
           k.radius < 2 * s.radius;
  });
}

TEST(BallCandidates, ARenderedBallIsACandidateWithOrWithoutThePose) {
  for (double x : {-0.5, 0.5, 1.5}) {  // 1.5, 2.5 and 3.5 m ahead
    const RenderedBall s = renderedBall({x, 0.2});
    const std::vector<BallCandidate> free = findBallCandidates(s.frame.view(), {});
    EXPECT_TRUE(hasCandidateOn(free, s)) << "ball at x = " << x << ", " << s.radius << " px";
    CandidateContext posed;
    const CameraModel& cam = s.frame.robotCamera;
    posed.expectedRadius = [&](double u, double v) {
      const auto g = cam.pixelToGround({u, v}, 0.05, 8.0);
      return g ? cam.sphereRadiusPixels(*g, 0.05) : 0.0;
    };
    const std::vector<BallCandidate> sized = findBallCandidates(s.frame.view(), {}, posed);
    EXPECT_TRUE(hasCandidateOn(sized, s)) << "ball at x = " << x;
    for (const BallCandidate& c : sized) {  // every one of them is about the size a ball has there
      const double e = posed.expectedRadius(s.frame.view().width / 2.0, c.centre.y());
      EXPECT_LE(std::abs(c.radius - e), 0.5 * e + 2.0);
    }
  }
}

TEST(BallCandidates, TheGreenOfTheCarpetDoesNotMatter) {
  ImagingSettings blue;
  blue.carpetHueShift = 0.6;  // a bluer carpet than the renderer's own
  blue.carpetBrightness = 0.7;
  const RenderedBall s = renderedBall({0.0, -0.3}, blue);
  EXPECT_TRUE(hasCandidateOn(findBallCandidates(s.frame.view(), {}), s));
}

TEST(BallCandidates, MaskAndUpperLimitKeepCandidatesOut) {
  const RenderedBall s = renderedBall({-0.5, 0.0});
  CandidateContext below;
  below.upperLimit = [&](double) { return s.pixel.y() + 3 * s.radius; };
  for (const BallCandidate& c : findBallCandidates(s.frame.view(), {}, below))
    EXPECT_GE(c.centre.y() + 2 * c.radius + 2, s.pixel.y() + 3 * s.radius);
  CandidateContext masked;
  masked.masked = [](int, int) { return true; };
  EXPECT_TRUE(findBallCandidates(s.frame.view(), {}, masked).empty());
}

TEST(BallCandidates, SameImageSameListAndTinyImagesGiveNone) {
  const RenderedBall s = renderedBall({0.5, 0.5});
  const auto a = findBallCandidates(s.frame.view(), {});
  const auto b = findBallCandidates(s.frame.view(), {});
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i].centre, b[i].centre);
  std::vector<std::uint8_t> tiny(4 * 4 * 2, 128);
  EXPECT_TRUE(findBallCandidates(YuyvView(tiny.data(), 4, 4), {}).empty());
  EXPECT_TRUE(findBallCandidates(YuyvView(), {}).empty());
}

TEST(BallPatch, FeaturesAreFiniteAndNormalisedAgainstExposure) {
  const RenderedBall s = renderedBall({0.0, 0.0});
  PatchFeatures f, brighter;
  ASSERT_TRUE(ballPatchFeatures(s.frame.view(), s.pixel, s.radius, f));
  for (float v : f)
    EXPECT_TRUE(std::isfinite(v));
  PatchSampling gain;
  gain.gain = 1.2;
  ASSERT_TRUE(ballPatchFeatures(s.frame.view(), s.pixel, s.radius, brighter, gain));
  for (int i = 0; i < kCoarseSide * kCoarseSide; ++i)
    EXPECT_NEAR(f[i], brighter[i], 0.15);  // normalised
  EXPECT_FALSE(ballPatchFeatures(s.frame.view(), s.pixel, 0.0, f));
  EXPECT_FALSE(ballPatchFeatures(YuyvView(), s.pixel, 5.0, f));
  // A ball cut by the border: the patch repeats the edge pixels instead of reading outside.
  EXPECT_TRUE(ballPatchFeatures(s.frame.view(), {0.0, 0.0}, 30.0, f));
}

}  // namespace
}  // namespace splkit::vision

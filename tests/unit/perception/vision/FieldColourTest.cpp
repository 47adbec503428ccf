#include "perception/vision/FieldColour.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/vision/CameraMounts.h"
#include "tests/support/RealNao.h"

namespace splkit::vision {
namespace {

// A synthetic frame: a hall wall above the horizon, a carpet of the given colour below it with white
// lines, a black-and-white blob for a ball, and some sensor noise (fixed seed).
struct SyntheticField {
  std::vector<std::uint8_t> yuyv;
  CameraModel camera;
  YuyvView view() const { return YuyvView(yuyv.data(), 640, 480); }
};

cv::Vec3b scaled(cv::Vec3b c, double gain) {
  return cv::Vec3b(cv::saturate_cast<std::uint8_t>(c[0] * gain), cv::saturate_cast<std::uint8_t>(c[1] * gain),
                   cv::saturate_cast<std::uint8_t>(c[2] * gain));
}

// `cast` multiplies the B, G, R channels: light of another colour temperature than the camera's white
// balance expects.
SyntheticField makeField(cv::Vec3b green, double gain, double noise = 3.0,
                         cv::Scalar cast = cv::Scalar(1, 1, 1)) {
  SyntheticField s;
  s.camera = standingCamera(Camera::Top, 640, 480, 0.0, 0.35);
  const int horizon = static_cast<int>(s.camera.horizonV(320));
  cv::Mat bgr(480, 640, CV_8UC3, scaled(cv::Vec3b(120, 110, 100), gain));
  cv::rectangle(bgr, cv::Rect(0, std::max(0, horizon), 640, 480), scaled(green, gain), cv::FILLED);
  const cv::Scalar white(scaled(cv::Vec3b(235, 235, 235), gain));
  cv::line(bgr, {0, 300}, {640, 260}, white, 8);
  cv::line(bgr, {320, 470}, {400, std::max(0, horizon) + 10}, white, 5);
  cv::circle(bgr, {150, 400}, 30, white, cv::FILLED);
  cv::circle(bgr, {150, 400}, 10, scaled(cv::Vec3b(20, 20, 20), gain), cv::FILLED);
  cv::multiply(bgr, cast, bgr);
  cv::Mat n(bgr.size(), CV_16SC3);
  cv::RNG rng(12345);
  rng.fill(n, cv::RNG::NORMAL, 0, noise);
  cv::Mat noisy;
  cv::add(bgr, n, noisy, cv::noArray(), CV_8UC3);
  s.yuyv = yuyvFromBgr(noisy);
  return s;
}

int yOf(cv::Vec3b c) {
  int y, u, v;
  bgrToYuv(c[0], c[1], c[2], y, u, v);
  return y;
}

void expectClasses(const FieldColour& c, cv::Vec3b green, double gain) {
  int y, u, v;
  const cv::Vec3b g = scaled(green, gain);
  bgrToYuv(g[0], g[1], g[2], y, u, v);
  EXPECT_TRUE(c.isGreen(y, u, v)) << "green " << y << " " << u << " " << v;
  EXPECT_TRUE(c.isGreen(y + 6, u + 2, v - 2));
  EXPECT_FALSE(c.isWhite(y, u, v));
  EXPECT_FALSE(c.isBlack(y, u, v));
  const cv::Vec3b w = scaled(cv::Vec3b(235, 235, 235), gain);
  bgrToYuv(w[0], w[1], w[2], y, u, v);
  EXPECT_TRUE(c.isWhite(y, u, v)) << "white " << y;
  EXPECT_FALSE(c.isGreen(y, u, v));
  const cv::Vec3b b = scaled(cv::Vec3b(20, 20, 20), gain);
  bgrToYuv(b[0], b[1], b[2], y, u, v);
  EXPECT_TRUE(c.isBlack(y, u, v)) << "black " << y << " blackY " << c.blackY;
  EXPECT_FALSE(c.isGreen(y, u, v));
  // The hall's grey wall is neither green nor white.
  const cv::Vec3b wall = scaled(cv::Vec3b(120, 110, 100), gain);
  bgrToYuv(wall[0], wall[1], wall[2], y, u, v);
  EXPECT_FALSE(c.isGreen(y, u, v));
}

TEST(FieldColourEstimate, FindsTheCarpetGreenAndItsWhiteLines) {
  const cv::Vec3b green(50, 140, 40);
  const SyntheticField s = makeField(green, 1.0);
  const FieldColour c = estimateFieldColour(s.view(), s.camera, {});
  ASSERT_TRUE(c.valid);
  int y, u, v;
  bgrToYuv(green[0], green[1], green[2], y, u, v);
  EXPECT_NEAR(c.uPeak, u, 3);
  EXPECT_NEAR(c.vPeak, v, 3);
  EXPECT_NEAR(c.yMean, y, 4);
  EXPECT_GE(c.chromaRadius, FieldColourParameters{}.minChromaRadius);
  EXPECT_LE(c.chromaRadius, FieldColourParameters{}.maxChromaRadius);
  expectClasses(c, green, 1.0);
}

TEST(FieldColourEstimate, FollowsExposureAndHue) {
  // Dark and bright exposures, a bluish and a yellowish carpet: the thresholds move with the image.
  for (const double gain : {0.4, 1.0, 1.5}) {
    for (const cv::Vec3b& green : {cv::Vec3b(50, 140, 40), cv::Vec3b(90, 150, 30), cv::Vec3b(30, 150, 90)}) {
      SCOPED_TRACE(::testing::Message() << "gain " << gain << " green " << green);
      const SyntheticField s = makeField(green, gain);
      const FieldColour c = estimateFieldColour(s.view(), s.camera, {});
      ASSERT_TRUE(c.valid);
      expectClasses(c, green, gain);
    }
  }
  // The same green at two exposures is judged by different Y ranges: not fixed thresholds.
  const SyntheticField darkFrame = makeField({50, 140, 40}, 0.4), brightFrame = makeField({50, 140, 40}, 1.5);
  const FieldColour dark = estimateFieldColour(darkFrame.view(), darkFrame.camera, {});
  const FieldColour bright = estimateFieldColour(brightFrame.view(), brightFrame.camera, {});
  EXPECT_LT(dark.yMax, bright.yMin);
  EXPECT_LT(dark.whiteY, bright.whiteY);
}

cv::Vec3b cast(cv::Vec3b c, cv::Scalar k) {
  return cv::Vec3b(cv::saturate_cast<std::uint8_t>(c[0] * k[0]), cv::saturate_cast<std::uint8_t>(c[1] * k[1]),
                   cv::saturate_cast<std::uint8_t>(c[2] * k[2]));
}

TEST(FieldColourEstimate, FollowsAWarmAndACoolColourCast) {
  // Warm light (more red, less blue) turns white cream and the carpet yellower; cool light turns white
  // bluish. The white point follows, so white is still white and green still green.
  for (const cv::Scalar& k : {cv::Scalar(0.65, 1.0, 1.25), cv::Scalar(1.35, 1.0, 0.7)}) {
    SCOPED_TRACE(::testing::Message() << "cast " << k);
    const cv::Vec3b green(50, 140, 40);
    const SyntheticField s = makeField(green, 1.0, 3.0, k);
    const FieldColour c = estimateFieldColour(s.view(), s.camera, {});
    ASSERT_TRUE(c.valid);
    int y, u, v;
    const cv::Vec3b g = cast(green, k);
    bgrToYuv(g[0], g[1], g[2], y, u, v);
    EXPECT_NEAR(c.uPeak, u, 3);
    EXPECT_NEAR(c.vPeak, v, 3);
    EXPECT_TRUE(c.isGreen(y, u, v));
    EXPECT_FALSE(c.isWhite(y, u, v));
    const cv::Vec3b w = cast(cv::Vec3b(235, 235, 235), k);
    bgrToYuv(w[0], w[1], w[2], y, u, v);
    // The cast moves white's chroma further from neutral than white's chroma limit allows...
    ASSERT_GT(std::abs(u - 128) + std::abs(v - 128), c.whiteMaxChroma);
    // ...and the white point follows it.
    EXPECT_NEAR(c.uWhite, u, 4);
    EXPECT_NEAR(c.vWhite, v, 4);
    EXPECT_TRUE(c.isWhite(y, u, v)) << "white " << y << " " << u << " " << v;
    EXPECT_FALSE(c.isGreen(y, u, v));
    const cv::Vec3b b = cast(cv::Vec3b(20, 20, 20), k);
    bgrToYuv(b[0], b[1], b[2], y, u, v);
    EXPECT_TRUE(c.isBlack(y, u, v));
    // Neutral white is no longer this frame's white under a strong cast... but a neutral grey is not green.
    EXPECT_FALSE(c.isGreen(120, 128, 128));
  }
}

TEST(FieldColourEstimate, WhiteThresholdFollowsADarkExposure) {
  // At a low exposure the field's mean Y is low: the white threshold lies closer above it, so that
  // dim white (a post's shaded side at 75 % of the line's brightness) still passes.
  const SyntheticField s = makeField({50, 140, 40}, 0.4);
  const FieldColour c = estimateFieldColour(s.view(), s.camera, {});
  ASSERT_TRUE(c.valid);
  int y, u, v;
  bgrToYuv(20, 56, 16, y, u, v);  // the carpet at 0.4
  const int fieldY = y;
  bgrToYuv(70, 70, 70, y, u, v);  // 235 at 0.4, shaded to 75 %
  EXPECT_GT(y, fieldY + 10);
  EXPECT_TRUE(c.isWhite(y, u, v)) << "dim white " << y << " whiteY " << c.whiteY;
  EXPECT_GT(c.yWhite, c.whiteY);
}

TEST(FieldColourEstimate, HeavyNoiseStillClassifies) {
  const cv::Vec3b green(50, 140, 40);
  const SyntheticField s = makeField(green, 1.0, 8.0);
  const FieldColour c = estimateFieldColour(s.view(), s.camera, {});
  ASSERT_TRUE(c.valid);
  expectClasses(c, green, 1.0);
}

TEST(FieldColourEstimate, NoFieldIsInvalid) {
  // A grey picture of the floor.
  cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(110, 115, 120));
  const auto bytes = yuyvFromBgr(grey);
  const CameraModel down = standingCamera(Camera::Top, 640, 480, 0.0, 0.4);
  EXPECT_FALSE(estimateFieldColour(YuyvView(bytes.data(), 640, 480), down, {}).valid);
  // Green above the horizon only (a camera looking at the sky sees no ground at all).
  cv::Mat sky(480, 640, CV_8UC3, cv::Scalar(50, 140, 40));
  const auto skyBytes = yuyvFromBgr(sky);
  const CameraModel up = standingCamera(Camera::Top, 640, 480, 0.0, -0.6);
  ASSERT_GT(up.horizonV(320), 480);
  const FieldColour c = estimateFieldColour(YuyvView(skyBytes.data(), 640, 480), up, {});
  EXPECT_FALSE(c.valid);
  EXPECT_FALSE(c.isGreen(100, 100, 100));
  // A red carpet is not green.
  cv::Mat red(480, 640, CV_8UC3, cv::Scalar(40, 40, 160));
  const auto redBytes = yuyvFromBgr(red);
  EXPECT_FALSE(estimateFieldColour(YuyvView(redBytes.data(), 640, 480), down, {}).valid);
}

TEST(FieldColourEstimate, SmoothsWithThePreviousFrame) {
  const SyntheticField a = makeField({50, 140, 40}, 0.6);
  const SyntheticField b = makeField({50, 140, 40}, 1.4);
  const FieldColour ca = estimateFieldColour(a.view(), a.camera, {});
  const FieldColour cb = estimateFieldColour(b.view(), b.camera, {});
  FieldColourParameters p;
  p.smoothing = 0.5;
  const FieldColour mixed = estimateFieldColour(b.view(), b.camera, p, &ca);
  ASSERT_TRUE(mixed.valid);
  EXPECT_GT(mixed.yMean, ca.yMean);
  EXPECT_LT(mixed.yMean, cb.yMean);
  EXPECT_NEAR(mixed.yMean, (ca.yMean + cb.yMean) / 2, 2);
  // An invalid previous estimate does not pull.
  const FieldColour none;
  EXPECT_EQ(estimateFieldColour(b.view(), b.camera, p, &none).yMean, cb.yMean);
  EXPECT_GT(yOf(cv::Vec3b(235, 235, 235)), cb.whiteY);
}

// Without a camera pose: a carpet of the given colour in the lower part, a bright neutral wall above
// it and a blue advertising board on the wall.
std::vector<std::uint8_t> hallWithoutPose(cv::Vec3b carpet, double gain) {
  cv::Mat bgr(480, 640, CV_8UC3, scaled(cv::Vec3b(245, 245, 245), std::max(1.0, gain)));
  cv::rectangle(bgr, cv::Rect(40, 60, 560, 110), scaled(cv::Vec3b(200, 60, 20), gain), cv::FILLED);
  cv::rectangle(bgr, cv::Rect(0, 200, 640, 280), scaled(carpet, gain), cv::FILLED);
  cv::line(bgr, {0, 330}, {640, 300}, scaled(cv::Vec3b(235, 235, 235), gain), 6);
  cv::Mat n(bgr.size(), CV_16SC3);
  cv::RNG rng(99);
  rng.fill(n, cv::RNG::NORMAL, 0, 3.0);
  cv::Mat noisy;
  cv::add(bgr, n, noisy, cv::noArray(), CV_8UC3);
  return yuyvFromBgr(noisy);
}

TEST(FieldColourEstimate, FindsABluerAndADarkerCarpetWithoutAPose) {
  // Teal (U above neutral, as in a dim hall) and a dark plain green; a white wall and a blue board fill
  // more than a third of the image.
  for (const auto& [carpet, gain] :
       {std::pair{cv::Vec3b(110, 130, 40), 1.0}, std::pair{cv::Vec3b(50, 140, 40), 0.35},
        std::pair{cv::Vec3b(120, 120, 30), 0.6}}) {
    SCOPED_TRACE(::testing::Message() << "carpet " << carpet << " gain " << gain);
    const std::vector<std::uint8_t> bytes = hallWithoutPose(carpet, gain);
    const FieldColour c = estimateFieldColour(YuyvView(bytes.data(), 640, 480), nullptr, {});
    ASSERT_TRUE(c.valid);
    int y, u, v;
    const cv::Vec3b g = scaled(carpet, gain);
    bgrToYuv(g[0], g[1], g[2], y, u, v);
    EXPECT_NEAR(c.uPeak, u, 3);
    EXPECT_NEAR(c.vPeak, v, 3);
    EXPECT_TRUE(c.isGreen(y, u, v));
    const cv::Vec3b board = scaled(cv::Vec3b(200, 60, 20), gain);
    bgrToYuv(board[0], board[1], board[2], y, u, v);
    EXPECT_FALSE(c.isGreen(y, u, v)) << "the blue board";
    EXPECT_FALSE(c.isGreen(245, 128, 128)) << "the white wall";
    const cv::Vec3b w = scaled(cv::Vec3b(235, 235, 235), gain);
    bgrToYuv(w[0], w[1], w[2], y, u, v);
    EXPECT_TRUE(c.isWhite(y, u, v)) << "the line";
  }
}

TEST(FieldColourEstimate, ABrightNeutralBackgroundOrABlueBoardAloneIsNoField) {
  cv::Mat bgr(480, 640, CV_8UC3, cv::Scalar(245, 245, 245));
  cv::rectangle(bgr, cv::Rect(0, 240, 640, 240), cv::Scalar(200, 60, 20), cv::FILLED);
  const auto bytes = yuyvFromBgr(bgr);
  EXPECT_FALSE(estimateFieldColour(YuyvView(bytes.data(), 640, 480), nullptr, {}).valid);
}

// The share of the pixels in `rows` (every 4th pixel of the YUYV image, as vision sees them: one
// chroma per pixel pair) that the colour calls green.
double greenShare(const YuyvView& im, const FieldColour& c, cv::Range rows) {
  int green = 0, n = 0;
  for (int r = rows.start; r < rows.end; r += 4) {
    for (int col = 0; col < im.width; col += 4, ++n)
      green += c.isGreen(im.y(col, r), im.cb(col, r), im.cr(col, r));
  }
  return static_cast<double>(green) / n;
}

struct RealCase {
  const char* file;
  cv::Range carpet, background;  // rows of carpet (few lines) and of hall, by eye
  double minCarpetShare;         // measured when written, less a margin
};

TEST(FieldColourEstimate, FindsTheCarpetInADimAndAnOverExposedRealHall) {
  SPLKIT_REQUIRE_REAL_NAO(dir);
  // HTWK 2015 (Hefei): a dim hall and a teal carpet (U about 126, above the old yellow-green-only
  // range); HULKs 00122 (held back: measured here, nothing was tuned on it) and 00254: over-exposed,
  // a white hall above a pale carpet.
  const RealCase cases[] = {
      {"images/htwk_ChinaTest2015GAB03B_AnyBallTest3_00049806_U.png", {200, 480}, {0, 50}, 0.6},
      {"images/hulks_seg_00122.png", {300, 480}, {0, 60}, 0.8},
      {"images/hulks_seg_00254.png", {340, 480}, {0, 150}, 0.8},
  };
  for (const RealCase& rc : cases) {
    SCOPED_TRACE(rc.file);
    const cv::Mat bgr = cv::imread((dir / rc.file).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty());
    const std::vector<std::uint8_t> bytes = yuyvFromBgr(bgr);
    const YuyvView view(bytes.data(), bgr.cols, bgr.rows);
    const FieldColour c = estimateFieldColour(view, nullptr, {});
    ASSERT_TRUE(c.valid);
    // The dim teal carpet's chroma spreads wider than a radius that keeps grey out (0.66 of it green;
    // none before: its U above neutral was not field-like). The boundary has its own carpet test.
    EXPECT_GT(greenShare(view, c, rc.carpet), rc.minCarpetShare);
    EXPECT_LT(greenShare(view, c, rc.background), 0.1);
  }
}

TEST(FieldColourEstimate, BadInputIsAClearError) {
  const CameraModel cam = standingCamera(Camera::Top, 640, 480);
  EXPECT_THROW(estimateFieldColour(YuyvView(), cam, {}), ImageError);
  std::vector<std::uint8_t> odd(641 * 480 * 2);
  EXPECT_THROW(estimateFieldColour(YuyvView(odd.data(), 641, 480), cam, {}), ImageError);
  const SyntheticField s = makeField({50, 140, 40}, 1.0);
  FieldColourParameters p;
  p.sampleStep = 0;
  EXPECT_THROW(estimateFieldColour(s.view(), s.camera, p), std::invalid_argument);
}

}  // namespace
}  // namespace splkit::vision

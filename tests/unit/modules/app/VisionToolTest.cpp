#include "modules/app/tools/VisionTool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "modules/app/tools/ImageInput.h"
#include "perception/vision/Yuyv.h"

namespace splkit {
namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int code = -1;
  std::string out, err;
};

class VisionToolChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("splkit_vision_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string writeBytes(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }
  ToolRun vision(const VisionToolOptions& o) const {
    std::ostringstream out, err;
    ToolRun r;
    r.code = runVision(o, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
  }
  ToolRun render(const RenderToolOptions& o) const {
    std::ostringstream out, err;
    ToolRun r;
    r.code = runRender(o, SPLKIT_CONFIG_DIR, out, err);
    r.out = out.str();
    r.err = err.str();
    return r;
  }
  // A rendered 640x480 scene with a ball, as a PNG in the test's folder.
  std::string renderedPng() const {
    RenderToolOptions o;
    o.out = path("scene.png");
    const ToolRun r = render(o);
    EXPECT_EQ(r.code, 0) << r.err;
    return o.out;
  }
  std::string loadError(const std::string& file, const std::string& size = "") const {
    try {
      loadVisionImage(file, size);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(accepted)";
  }

  fs::path dir_;
};

std::string sizeError(const std::string& text) {
  try {
    parseImageSize(text, "--size");
  } catch (const ToolUsageError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ImageSize, ParsesStrictly) {
  EXPECT_EQ(parseImageSize("640x480", "--size"), std::make_pair(640, 480));
  EXPECT_EQ(parseImageSize("4096x4096", "--size"), std::make_pair(4096, 4096));
  EXPECT_EQ(parseImageSize("2x2", "--size"), std::make_pair(2, 2));
  EXPECT_EQ(sizeError("0x0"), "--size: width '0' in '0x0' is out of range 2..4096");
  EXPECT_EQ(sizeError("99999999999x2"),
            "--size: width '99999999999' in '99999999999x2' is out of range 2..4096");
  EXPECT_EQ(
      sizeError("640x99999999999999999999999"),
      "--size: height '99999999999999999999999' in '640x99999999999999999999999' is out of range 2..4096");
  EXPECT_EQ(sizeError("641x480"), "--size: width 641 is odd; YUYV needs pixel pairs");
  for (const char* bad : {"-640x480", "640x", "x480", "abc", "", "640 x 480", "+640x480", "640x480x2",
                          "640X480", "6.4e2x480"}) {
    EXPECT_EQ(sizeError(bad),
              "--size: '" + std::string(bad) + "' is not a size like 640x480 (WxH, each side 2..4096)");
  }
}

TEST_F(VisionToolChecks, RawYuyvIsReadWithItsExactSizeAsTheLimit) {
  EXPECT_EQ(loadError("/dev/zero", "640x480"), "/dev/zero: is a character device, not a regular file");
  EXPECT_EQ(loadError(dir_.string(), "640x480"), dir_.string() + ": is a folder, not a file");
  const std::string small = writeBytes("small.yuv", std::string(1000, '\x80'));
  EXPECT_EQ(loadError(small, "640x480"), small + ": 1000 bytes, but YUYV at 640x480 needs 614400");
  const std::string large = writeBytes("large.yuv", std::string(614401, '\x80'));
  EXPECT_EQ(loadError(large, "640x480"), large + ": 614401 bytes, but YUYV at 640x480 needs 614400");
  EXPECT_EQ(loadError(small), small + ": a raw YUYV file needs --size WxH");
  const std::string exact = writeBytes("exact.yuv", std::string(320 * 240 * 2, '\x80'));
  const LoadedImage img = loadVisionImage(exact, "320x240");
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_EQ(img.yuyv.size(), 320u * 240u * 2u);
}

TEST_F(VisionToolChecks, ImagesAreCheckedBeforeTheyAreDecoded) {
  EXPECT_EQ(loadError(dir_.string()), dir_.string() + ": is a folder, not a file");
  EXPECT_EQ(loadError(path("missing.png")), path("missing.png") + ": no such file");
  const std::string text = writeBytes("text.png", "not an image at all\n");
  EXPECT_EQ(loadError(text), text + ": not a PNG or JPEG file");
  // A header claiming 100000x75000 pixels is refused from the header, before OpenCV sees it.
  std::string huge("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\x01\x24\xf8\x08\x02\0\0\0\0\0\0\0", 33);
  const std::string hugeFile = writeBytes("huge.png", huge);
  EXPECT_EQ(loadError(hugeFile),
            hugeFile +
                ": 100000x75000 pixels is over the limit for an image (sides up to 4096, "
                "16777216 pixels in all; docs/limits.md)");
}

TEST_F(VisionToolChecks, CorruptImagesSaySoInOurWords) {
  std::ifstream in(renderedPng(), std::ios::binary);
  const std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(png.size(), 1000u);
  const std::string cut = writeBytes("cut.png", png.substr(0, png.size() / 2));
  EXPECT_EQ(loadError(cut), cut + ": corrupt PNG data");
  std::string damaged = png;
  for (std::size_t i = 200; i < 260; ++i)
    damaged[i] = static_cast<char>(damaged[i] ^ 0x5A);
  const std::string bad = writeBytes("damaged.png", damaged);
  EXPECT_EQ(loadError(bad), bad + ": corrupt PNG data");

  std::vector<unsigned char> jpg;
  cv::imencode(".jpg", cv::imread(path("scene.png")), jpg);
  // Cut in the middle of the scan, with the end marker put back: libjpeg fills the rest in grey and warns.
  const std::string whole(jpg.begin(), jpg.end());
  const std::string jpeg = whole.substr(0, whole.size() / 2) + "\xFF\xD9";
  const std::string badJpeg = writeBytes("damaged.jpg", jpeg);
  EXPECT_EQ(loadError(badJpeg),
            badJpeg + ": corrupt JPEG data (the decoder had to skip or fill in damaged data)");
}

TEST_F(VisionToolChecks, GoodImagesStillLoad) {
  const LoadedImage img = loadVisionImage(renderedPng(), "");
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 480);
  EXPECT_EQ(img.bgr.channels(), 3);
  EXPECT_EQ(img.yuyv.size(), 640u * 480u * 2u);
}

TEST_F(VisionToolChecks, NumbersOutOfRangeAreUsageErrors) {
  VisionToolOptions o;
  o.image = renderedPng();
  o.headYaw = std::numeric_limits<double>::quiet_NaN();
  ToolRun r = vision(o);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "splkit vision: --head-yaw nan is not a finite number\n");
  o.headYaw = 0;
  o.torsoHeight = 1e300;
  r = vision(o);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "splkit vision: --torso-height 1e+300 is out of range 0.05..1 m above the ground\n");
  o.torsoHeight = 0.32;
  o.torsoPitch = -std::numeric_limits<double>::infinity();
  r = vision(o);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "splkit vision: --torso-pitch -inf is not a finite number\n");
}

TEST_F(VisionToolChecks, AFailedWriteIsAnErrorAndLeavesNoFile) {
  VisionToolOptions o;
  o.image = renderedPng();
  o.json = "/dev/full";
  ToolRun r = vision(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "splkit vision: /dev/full: write failed: No space left on device\n");
  o.json = path("no_folder/percepts.json");
  r = vision(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(o.json + ": cannot write"), std::string::npos) << r.err;
  o.json.clear();
  o.annotate = path("annotated.bmpx");
  r = vision(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "splkit vision: " + o.annotate + ": cannot encode an image as '.bmpx' (.png or .jpg expected)\n");
  EXPECT_FALSE(fs::exists(o.annotate));
  o.annotate = path("annotated.png");
  r = vision(o);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(o.annotate));
}

TEST_F(VisionToolChecks, RenderRefusesPositionsOffTheCarpetAndBadRobots) {
  RenderToolOptions o;
  o.out = path("x.png");
  o.robot = {1e9, 0, 0};
  ToolRun r = render(o);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "splkit render: --robot: x 1e+09 is out of range -10..10 m\n");
  o.robot = {0, 0, 10};
  r = render(o);
  EXPECT_EQ(r.err, "splkit render: --robot: heading 10 is out of range -6.28319..6.28319 rad\n");
  o.robot = {0, 0, 0};
  o.ball = {0, std::numeric_limits<double>::quiet_NaN()};
  r = render(o);
  EXPECT_EQ(r.err, "splkit render: --ball: y nan is not a finite number\n");
  o.ball = {0, 0};
  o.others = {"1,2,nan,red"};
  r = render(o);
  EXPECT_EQ(r.err, "splkit render: --other '1,2,nan,red': heading nan is not a finite number\n");
  o.others = {"1x,2,0,red"};
  r = render(o);
  EXPECT_EQ(r.err, "splkit render: --other '1x,2,0,red': x '1x' is not a number\n");
  o.others = {"1,-20,0,red"};
  r = render(o);
  EXPECT_EQ(r.err, "splkit render: --other '1,-20,0,red': y -20 is out of range -10..10 m\n");
  o.others.clear();
  o.size = "640x";
  r = render(o);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "splkit render: --size: '640x' is not a size like 640x480 (WxH, each side 2..4096)\n");
  EXPECT_FALSE(fs::exists(o.out));
}

TEST_F(VisionToolChecks, RenderWritesAllOrNothing) {
  RenderToolOptions o;
  o.out = path("no_folder/x.png");
  ToolRun r = render(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(o.out + ": cannot write"), std::string::npos) << r.err;
  o.out = path("x.txt");
  r = render(o);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "splkit render: " + o.out + ": cannot encode an image as '.txt' (.png or .jpg expected)\n");
  EXPECT_FALSE(fs::exists(o.out));
  o.out = path("x.yuv");
  o.size = "320x240";
  r = render(o);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(fs::file_size(o.out), 320u * 240u * 2u);
}

}  // namespace
}  // namespace splkit

// YUYV views and conversions: sizes are checked, colours survive a round trip.

#include <gtest/gtest.h>

#include "perception/vision/Yuyv.h"

namespace splkit::vision {
namespace {

TEST(YuyvTest, BgrRoundTripKeepsColours) {
  cv::Mat bgr(4, 6, CV_8UC3);
  const cv::Vec3b colours[] = {{40, 160, 30}, {250, 250, 250}, {10, 10, 10}, {200, 30, 30}, {30, 30, 200}};
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u)
      bgr.at<cv::Vec3b>(v, u) = colours[(u / 2 + v) % 5];
  }
  const std::vector<std::uint8_t> yuyv = yuyvFromBgr(bgr);
  ASSERT_EQ(yuyv.size(), 4u * 6u * 2u);
  const cv::Mat back = bgrFromYuyv(YuyvView::of(yuyv, 6, 4));
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(back.at<cv::Vec3b>(v, u)[c], bgr.at<cv::Vec3b>(v, u)[c], 2) << u << "," << v;
      }
    }
  }
}

TEST(YuyvTest, GreyHasNeutralChroma) {
  int y, u, v;
  bgrToYuv(128, 128, 128, y, u, v);
  EXPECT_EQ(y, 128);
  EXPECT_EQ(u, 128);
  EXPECT_EQ(v, 128);
  bgrToYuv(0, 255, 0, y, u, v);  // green: below 128 in both chroma channels
  EXPECT_LT(u, 128);
  EXPECT_LT(v, 128);
}

TEST(YuyvTest, BadSizesAreErrors) {
  std::vector<std::uint8_t> bytes(640 * 480 * 2);
  EXPECT_NO_THROW(YuyvView::of(bytes, 640, 480));
  EXPECT_THROW(YuyvView::of(bytes, 320, 240), ImageError);
  EXPECT_THROW(YuyvView::of(bytes, 641, 480), ImageError);
  EXPECT_THROW(YuyvView::of(bytes, 0, 480), ImageError);
  EXPECT_THROW(yuyvFromBgr(cv::Mat()), ImageError);
  EXPECT_THROW(yuyvFromBgr(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0))), ImageError);
  EXPECT_THROW(yuyvFromBgr(cv::Mat(4, 5, CV_8UC3, cv::Scalar(0, 0, 0))), ImageError);
  EXPECT_THROW(bgrFromYuyv(YuyvView()), ImageError);
  try {
    YuyvView::of(bytes, 320, 240);
  } catch (const ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("614400 bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace splkit::vision

#pragma once

// YUV422 images as the NAO's cameras deliver them (YUYV: Y0 U Y1 V for each pair of pixels, full-range
// BT.601 as in JPEG), and conversions to and from OpenCV's BGR.

#include <cstdint>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace splkit::vision {

// A bad image (wrong size, empty, wrong channel count): says what and where. Bad data, not a bad call:
// the perception thread skips such a frame (it catches this type, nothing wider) and takes the next.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct YuyvPixel {
  int y, u, v;
};

// A read-only view of YUYV bytes; width is even, rows are 2 * width bytes apart.
struct YuyvView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;

  YuyvView() = default;
  YuyvView(const std::uint8_t* bytes, int w, int h) : data(bytes), width(w), height(h) {}
  // Checks that the buffer holds exactly w x h pixels; throws ImageError otherwise.
  static YuyvView of(const std::vector<std::uint8_t>& bytes, int w, int h);

  const std::uint8_t* row(int v) const { return data + static_cast<std::ptrdiff_t>(v) * width * 2; }
  std::uint8_t y(int u, int v) const { return row(v)[2 * u]; }
  std::uint8_t cb(int u, int v) const { return row(v)[4 * (u / 2) + 1]; }
  std::uint8_t cr(int u, int v) const { return row(v)[4 * (u / 2) + 3]; }
  // One pixel's Y with its pair's chroma.
  YuyvPixel pixel(int u, int v) const {
    const std::uint8_t* r = row(v);
    const int pair = 4 * (u >> 1);
    return {r[2 * u], r[pair + 1], r[pair + 3]};
  }
  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
};

// Checks a size for YUYV (positive, even width); throws ImageError naming `what` otherwise.
void checkYuyvSize(int width, int height, const std::string& what);

class CameraModel;
// Checks what every detector needs of its input: a non-empty YUYV image of the size the camera model is
// for. Throws ImageError naming `what` otherwise.
void checkImageMatchesCamera(const YuyvView& image, const CameraModel& camera, const std::string& what);

// BGR (CV_8UC3) to YUYV bytes; the chroma of each pixel pair is the mean of the two. Throws ImageError
// on an empty image, another type, or an odd width.
std::vector<std::uint8_t> yuyvFromBgr(const cv::Mat& bgr);
// YUYV to BGR (CV_8UC3), for pictures and annotation.
cv::Mat bgrFromYuyv(const YuyvView& image);

// Full-range BT.601 per pixel (the JPEG convention), exact inverses up to rounding.
inline void bgrToYuv(int b, int g, int r, int& y, int& u, int& v) {
  y = (19595 * r + 38470 * g + 7471 * b + 32768) >> 16;
  u = ((-11059 * r - 21709 * g + 32768 * b + 32768) >> 16) + 128;
  v = ((32768 * r - 27439 * g - 5329 * b + 32768) >> 16) + 128;
  y = y < 0 ? 0 : (y > 255 ? 255 : y);
  u = u < 0 ? 0 : (u > 255 ? 255 : u);
  v = v < 0 ? 0 : (v > 255 ? 255 : v);
}
inline void yuvToBgr(int y, int u, int v, int& b, int& g, int& r) {
  const int du = u - 128, dv = v - 128;
  r = y + ((91881 * dv + 32768) >> 16);
  g = y - ((22554 * du + 46802 * dv + 32768) >> 16);
  b = y + ((116130 * du + 32768) >> 16);
  r = r < 0 ? 0 : (r > 255 ? 255 : r);
  g = g < 0 ? 0 : (g > 255 ? 255 : g);
  b = b < 0 ? 0 : (b > 255 ? 255 : b);
}

}  // namespace splkit::vision

#include "perception/vision/Yuyv.h"

#include "perception/vision/CameraModel.h"

namespace splkit::vision {

void checkYuyvSize(int width, int height, const std::string& what) {
  if (width <= 0 || height <= 0) {
    throw ImageError(what + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is empty");
  }
  if (width % 2 != 0) {
    throw ImageError(what + ": width " + std::to_string(width) + " is odd; YUYV needs pixel pairs");
  }
}

void checkImageMatchesCamera(const YuyvView& image, const CameraModel& camera, const std::string& what) {
  if (image.empty()) throw ImageError(what + ": empty image");
  checkYuyvSize(image.width, image.height, what);
  const CameraIntrinsics& k = camera.intrinsics();
  if (k.width != image.width || k.height != image.height) {
    throw ImageError(what + ": image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " but the camera model is for " + std::to_string(k.width) + "x" +
                     std::to_string(k.height));
  }
}

YuyvView YuyvView::of(const std::vector<std::uint8_t>& bytes, int w, int h) {
  checkYuyvSize(w, h, "YUYV image");
  const std::size_t expected = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 2;
  if (bytes.size() != expected) {
    throw ImageError("YUYV image: " + std::to_string(bytes.size()) + " bytes for " + std::to_string(w) + "x" +
                     std::to_string(h) + ", which needs " + std::to_string(expected));
  }
  return YuyvView(bytes.data(), w, h);
}

std::vector<std::uint8_t> yuyvFromBgr(const cv::Mat& bgr) {
  if (bgr.empty()) throw ImageError("BGR image: empty");
  if (bgr.type() != CV_8UC3) {
    throw ImageError("BGR image: " + std::to_string(bgr.channels()) + " channel(s) of type " +
                     std::to_string(bgr.depth()) + "; need 3 channels of 8 bits");
  }
  checkYuyvSize(bgr.cols, bgr.rows, "BGR image");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(bgr.cols) * bgr.rows * 2);
  for (int v = 0; v < bgr.rows; ++v) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(v);
    std::uint8_t* o = out.data() + static_cast<std::size_t>(v) * bgr.cols * 2;
    for (int u = 0; u < bgr.cols; u += 2) {
      int y0, u0, v0, y1, u1, v1;
      bgrToYuv(in[u][0], in[u][1], in[u][2], y0, u0, v0);
      bgrToYuv(in[u + 1][0], in[u + 1][1], in[u + 1][2], y1, u1, v1);
      o[2 * u] = static_cast<std::uint8_t>(y0);
      o[2 * u + 1] = static_cast<std::uint8_t>((u0 + u1 + 1) / 2);
      o[2 * u + 2] = static_cast<std::uint8_t>(y1);
      o[2 * u + 3] = static_cast<std::uint8_t>((v0 + v1 + 1) / 2);
    }
  }
  return out;
}

cv::Mat bgrFromYuyv(const YuyvView& image) {
  if (image.empty()) throw ImageError("YUYV image: empty");
  cv::Mat out(image.height, image.width, CV_8UC3);
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* in = image.row(v);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(v);
    for (int u = 0; u < image.width; u += 2) {
      const int cu = in[2 * u + 1], cv = in[2 * u + 3];
      for (int k = 0; k < 2; ++k) {
        int b, g, r;
        yuvToBgr(in[2 * u + 2 * k], cu, cv, b, g, r);
        o[u + k] = cv::Vec3b(static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(g),
                             static_cast<std::uint8_t>(r));
      }
    }
  }
  return out;
}

}  // namespace splkit::vision

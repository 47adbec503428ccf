#pragma once

// What `splkit vision` reads: a PNG or JPEG file, or raw YUYV bytes of a size given by --size. Every read
// is bounded (InputLimits.h) and checked before anything is decoded; OpenCV is only called on bytes whose
// header passed, and its own messages (and libpng's, libjpeg's) never reach the user.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "modules/app/tools/ToolChecks.h"

namespace splkit {

// "640x480": digits, 'x', digits; each side 2..limits::kImageSide, the width even (YUYV holds pixel
// pairs), the area within limits::kImagePixels. Throws ToolUsageError naming `flag`.
std::pair<int, int> parseImageSize(const std::string& text, const std::string& flag);

struct LoadedImage {
  std::vector<std::uint8_t> yuyv;
  cv::Mat bgr;
  int width = 0, height = 0;
};

// Raw YUYV when `size` is given or the name ends in .yuv/.yuyv/.raw (then the file must hold exactly
// width x height x 2 bytes), else PNG or JPEG. Throws vision::ImageError "<path>: <reason>" for a file
// that cannot be read or is not a usable image, ToolUsageError for a bad --size.
LoadedImage loadVisionImage(const std::string& path, const std::string& size);

// Decodes PNG or JPEG bytes as cv::IMREAD_UNCHANGED does, once readImageHeader() and checkImageLimits()
// accepted their header. Throws vision::ImageError "<path>: <reason>" ("<path>: corrupt PNG data" when
// the decoder fails).
cv::Mat decodeImage(const std::string& path, const std::string& bytes);

}  // namespace splkit

#include "modules/app/tools/ImageInput.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "framework/BoundedFile.h"
#include "framework/InputLimits.h"
#include "modules/app/tools/ImageHeader.h"
#include "perception/vision/Yuyv.h"

namespace splkit {

namespace {

std::string shownText(const std::string& text) {
  constexpr std::size_t kShown = 40;
  return "'" + (text.size() > kShown ? text.substr(0, kShown) + "..." : text) + "'";
}

bool allDigits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

int sideWithin(const std::string& digits, const char* side, const std::string& flag,
               const std::string& text) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || end != digits.data() + digits.size() || v < 2 ||
      v > static_cast<std::uint64_t>(limits::kImageSide)) {
    throw ToolUsageError(fmt::format("{}: {} {} in {} is out of range 2..{}", flag, side, shownText(digits),
                                     shownText(text), limits::kImageSide));
  }
  return static_cast<int>(v);
}

// libpng and libjpeg print their complaints to stderr themselves ("libpng error: Read Error", "Corrupt
// JPEG data: premature end of data segment"), beside ours; while decoding, stderr goes to a scratch file,
// so the user sees one message, in our words, and the caller can tell that the decoder complained.
class CapturedStderr {
 public:
  CapturedStderr() {
    std::cerr.flush();
    std::fflush(stderr);
    scratch_ = std::tmpfile();
    saved_ = ::dup(STDERR_FILENO);
    if (scratch_ != nullptr && saved_ >= 0) ::dup2(::fileno(scratch_), STDERR_FILENO);
  }
  ~CapturedStderr() {
    restore();
    if (scratch_ != nullptr) std::fclose(scratch_);
  }
  CapturedStderr(const CapturedStderr&) = delete;
  CapturedStderr& operator=(const CapturedStderr&) = delete;

  // Puts stderr back; true when the decoder wrote anything meanwhile.
  bool restore() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
      saved_ = -1;
    }
    struct stat st {};
    return scratch_ != nullptr && ::fstat(::fileno(scratch_), &st) == 0 && st.st_size > 0;
  }

 private:
  std::FILE* scratch_ = nullptr;
  int saved_ = -1;
};

LoadedImage loadRawYuyv(const std::string& path, const std::string& size) {
  if (size.empty()) throw vision::ImageError(path + ": a raw YUYV file needs --size WxH");
  const auto [w, h] = parseImageSize(size, "--size");
  const std::size_t expected = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 2;
  if (const std::string reason = unreadableReason(path); !reason.empty()) {
    throw vision::ImageError(path + ": " + reason);
  }
  std::error_code ec;
  const auto onDisk = std::filesystem::file_size(path, ec);
  if (!ec && onDisk != expected) {
    throw vision::ImageError(
        fmt::format("{}: {} bytes, but YUYV at {} needs {}", path, onDisk, size, expected));
  }
  LoadedImage img;
  try {
    const std::string bytes = readBoundedFile(path, expected, "a raw YUYV image at " + size);
    img.yuyv.assign(bytes.begin(), bytes.end());
  } catch (const InputFileError& e) {
    throw vision::ImageError(e.what());
  }
  if (img.yuyv.size() != expected) {
    throw vision::ImageError(
        fmt::format("{}: {} bytes, but YUYV at {} needs {}", path, img.yuyv.size(), size, expected));
  }
  img.width = w;
  img.height = h;
  img.bgr = vision::bgrFromYuyv(vision::YuyvView(img.yuyv.data(), w, h));
  return img;
}

cv::Mat colourImage(const std::string& path, const cv::Mat& raw) {
  if (raw.depth() != CV_8U) throw vision::ImageError(path + ": pixels are not 8 bits per channel");
  if (raw.channels() == 1) {
    throw vision::ImageError(path + ": a one-channel (grey) image; vision needs colour (BGR or YUYV)");
  }
  if (raw.channels() == 3) return raw;
  if (raw.channels() == 4) {
    cv::Mat bgr;
    cv::cvtColor(raw, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }
  throw vision::ImageError(path + ": " + std::to_string(raw.channels()) + " channels; expected 3");
}

}  // namespace

std::pair<int, int> parseImageSize(const std::string& text, const std::string& flag) {
  const auto x = text.find('x');
  const std::string ws = x == std::string::npos ? text : text.substr(0, x);
  const std::string hs = x == std::string::npos ? "" : text.substr(x + 1);
  if (!allDigits(ws) || !allDigits(hs)) {
    throw ToolUsageError(fmt::format("{}: {} is not a size like 640x480 (WxH, each side 2..{})", flag,
                                     shownText(text), limits::kImageSide));
  }
  const int w = sideWithin(ws, "width", flag, text), h = sideWithin(hs, "height", flag, text);
  if (w % 2 != 0) throw ToolUsageError(fmt::format("{}: width {} is odd; YUYV needs pixel pairs", flag, w));
  if (static_cast<std::int64_t>(w) * h > limits::kImagePixels) {
    throw ToolUsageError(fmt::format("{}: {}x{} is over {} pixels", flag, w, h, limits::kImagePixels));
  }
  return {w, h};
}

cv::Mat decodeImage(const std::string& path, const std::string& bytes) {
  ImageHeader header;
  try {
    header = readImageHeader(bytes);
    checkImageLimits(header);
  } catch (const ImageHeaderError& e) {
    throw vision::ImageError(path + ": " + e.what());
  }
  const std::string corrupt = path + ": corrupt " + imageFormatName(header.format) + " data";
  cv::Mat raw;
  CapturedStderr captured;
  try {
    const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8U,
                         const_cast<char*>(bytes.data()));  // imdecode only reads it
    raw = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    captured.restore();
    throw vision::ImageError(corrupt);  // OpenCV's text names its own source files, not the user's
  }
  const bool complained = captured.restore();
  if (raw.empty()) throw vision::ImageError(corrupt);
  // libjpeg decodes past damaged data, filling in grey, and only warns; such a picture would be seen
  // as if it were real. (libpng's warnings are about metadata, such as a known-wrong colour profile,
  // and leave the pixels alone.)
  if (complained && header.format == ImageFormat::Jpeg) {
    throw vision::ImageError(corrupt + " (the decoder had to skip or fill in damaged data)");
  }
  if (raw.cols != header.width || raw.rows != header.height) {
    throw vision::ImageError(fmt::format("{} (the header says {}x{}, the decoder gave {}x{})", corrupt,
                                         header.width, header.height, raw.cols, raw.rows));
  }
  return raw;
}

LoadedImage loadVisionImage(const std::string& path, const std::string& size) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (!size.empty() || ext == ".yuv" || ext == ".yuyv" || ext == ".raw") return loadRawYuyv(path, size);
  std::string bytes;
  try {
    bytes = readBoundedFile(path, limits::kImageFileBytes, "an image");
  } catch (const InputFileError& e) {
    throw vision::ImageError(e.what());
  }
  LoadedImage img;
  img.bgr = colourImage(path, decodeImage(path, bytes));
  img.width = img.bgr.cols;
  img.height = img.bgr.rows;
  if (img.width % 2 != 0) {
    throw vision::ImageError(path + ": width " + std::to_string(img.width) +
                             " is odd; camera images come in pixel pairs");
  }
  img.yuyv = vision::yuyvFromBgr(img.bgr);
  return img;
}

}  // namespace splkit

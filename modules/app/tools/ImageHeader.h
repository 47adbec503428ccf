#pragma once

// The format and size of a PNG or JPEG file, read from its first bytes before anything is decoded, so a
// header claiming 100000x75000 pixels is refused by InputLimits.h's image limits instead of reaching
// OpenCV (which would allocate for it, or stop on an assertion of its own).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace splkit {

enum class ImageFormat { Png, Jpeg };

// "PNG", "JPEG": as messages name the format.
const char* imageFormatName(ImageFormat format);

struct ImageHeader {
  ImageFormat format = ImageFormat::Png;
  std::int64_t width = 0, height = 0;  // as the header says; 1..2^32-1 (PNG), 1..65535 (JPEG)
};

// what() says what is wrong without the file's name (the caller puts it in front): "not a PNG or JPEG
// file", "corrupt PNG data (the header is cut short)".
class ImageHeaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// PNG: the signature and the IHDR chunk. JPEG: SOI, then segments skipped by their lengths past the
// first frame header (SOF0..SOF15) to the first scan, and an end-of-image marker after it (a file cut
// short has none).
// Throws ImageHeaderError for anything else; never reads outside `bytes`.
ImageHeader readImageHeader(std::string_view bytes);

// Throws ImageHeaderError when the header's size is over limits::kImageSide or limits::kImagePixels.
void checkImageLimits(const ImageHeader& header);

}  // namespace splkit

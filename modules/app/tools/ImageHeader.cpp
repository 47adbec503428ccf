#include "modules/app/tools/ImageHeader.h"

#include <fmt/format.h>
#include <array>
#include <cstdint>
#include <optional>

#include "framework/InputLimits.h"

namespace splkit {

namespace {

constexpr std::array<std::uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::uint32_t byteAt(std::string_view b, std::size_t at) {
  return static_cast<std::uint8_t>(b[at]);
}

std::uint32_t bigEndian16(std::string_view b, std::size_t at) {
  return (byteAt(b, at) << 8) | byteAt(b, at + 1);
}

std::uint32_t bigEndian32(std::string_view b, std::size_t at) {
  return (bigEndian16(b, at) << 16) | bigEndian16(b, at + 2);
}

bool startsWith(std::string_view b, std::size_t n, const std::uint8_t* prefix) {
  if (b.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (byteAt(b, i) != prefix[i]) return false;
  }
  return true;
}

ImageHeaderError corrupt(ImageFormat format, const std::string& why) {
  return ImageHeaderError(fmt::format("corrupt {} data ({})", imageFormatName(format), why));
}

// Signature, then IHDR, which the PNG standard requires to be the first chunk: length 13, "IHDR",
// width and height as 4-byte big-endian numbers.
ImageHeader readPngHeader(std::string_view b) {
  constexpr std::size_t kIhdrEnd = 8 + 4 + 4 + 8;
  if (!startsWith(b, kPngSignature.size(), kPngSignature.data())) {
    throw corrupt(ImageFormat::Png, "the signature is cut short or damaged");
  }
  if (b.size() < kIhdrEnd) throw corrupt(ImageFormat::Png, "the header is cut short");
  if (b.substr(12, 4) != "IHDR") throw corrupt(ImageFormat::Png, "the first chunk is not IHDR");
  const std::uint32_t w = bigEndian32(b, 16), h = bigEndian32(b, 20);
  if (w == 0 || h == 0) throw corrupt(ImageFormat::Png, fmt::format("a size of {}x{}", w, h));
  return {ImageFormat::Png, w, h};
}

// SOF0..SOF15 are 0xC0..0xCF except DHT (C4), JPG (C8) and DAC (CC).
bool isFrameHeader(std::uint32_t marker) {
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

// Markers that stand alone, without a length: TEM, RST0..RST7, SOI.
bool hasNoLength(std::uint32_t marker) {
  return marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8);
}

// Entropy-coded data never holds 0xFF 0xD9 (a 0xFF there is followed by 0x00 or a restart marker), so
// an end-of-image marker after the first scan's header is the image's own, and a file without one was
// cut short.
bool hasEndOfImage(std::string_view b, std::size_t from) {
  for (std::size_t i = from; i + 1 < b.size(); ++i) {
    if (byteAt(b, i) == 0xFF && byteAt(b, i + 1) == 0xD9) return true;
  }
  return false;
}

// Segments are skipped by their lengths to the frame header (SOF) and on to the scan (SOS); the scan's
// data must end in EOI.
ImageHeader readJpegHeader(std::string_view b) {
  std::optional<ImageHeader> frame;
  const auto cutShort = [&frame] {
    return corrupt(ImageFormat::Jpeg,
                   frame ? "cut short before the scan" : "cut short before the frame header");
  };
  std::size_t at = 2;
  for (;;) {
    if (at >= b.size()) throw cutShort();
    if (byteAt(b, at) != 0xFF) throw corrupt(ImageFormat::Jpeg, fmt::format("no marker at byte {}", at));
    while (at < b.size() && byteAt(b, at) == 0xFF)
      ++at;  // fill bytes
    if (at >= b.size()) throw cutShort();
    const std::uint32_t marker = byteAt(b, at++);
    if (hasNoLength(marker)) continue;
    if (marker == 0xD9) throw corrupt(ImageFormat::Jpeg, "the image ends before its frame header");
    if (marker == 0xDA && !frame) throw corrupt(ImageFormat::Jpeg, "scan data before the frame header");
    if (at + 2 > b.size()) throw cutShort();
    const std::uint32_t length = bigEndian16(b, at);  // counts its own two bytes
    if (length < 2) throw corrupt(ImageFormat::Jpeg, fmt::format("a segment length of {}", length));
    if (at + length > b.size()) throw cutShort();
    if (marker == 0xDA) {
      if (!hasEndOfImage(b, at + length))
        throw corrupt(ImageFormat::Jpeg, "cut short: no end-of-image marker");
      return *frame;
    }
    if (isFrameHeader(marker) && !frame) {
      if (length < 8) throw corrupt(ImageFormat::Jpeg, "the frame header is cut short");
      const std::uint32_t h = bigEndian16(b, at + 3), w = bigEndian16(b, at + 5);
      if (w == 0 || h == 0) throw corrupt(ImageFormat::Jpeg, fmt::format("a size of {}x{}", w, h));
      frame = ImageHeader{ImageFormat::Jpeg, w, h};
    }
    at += length;
  }
}

}  // namespace

const char* imageFormatName(ImageFormat format) {
  return format == ImageFormat::Png ? "PNG" : "JPEG";
}

ImageHeader readImageHeader(std::string_view bytes) {
  // Four bytes tell the formats apart; a file that starts like one but is cut short is that format's
  // corrupt data, not "not an image".
  if (startsWith(bytes, 4, kPngSignature.data())) return readPngHeader(bytes);
  constexpr std::uint8_t kJpegStart[] = {0xFF, 0xD8};
  if (startsWith(bytes, 2, kJpegStart)) return readJpegHeader(bytes);
  throw ImageHeaderError(bytes.empty() ? "not a PNG or JPEG file (it is empty)" : "not a PNG or JPEG file");
}

void checkImageLimits(const ImageHeader& h) {
  if (h.width > limits::kImageSide || h.height > limits::kImageSide ||
      h.width * h.height > limits::kImagePixels) {
    throw ImageHeaderError(fmt::format(
        "{}x{} pixels is over the limit for an image (sides up to {}, {} pixels in all; docs/limits.md)",
        h.width, h.height, limits::kImageSide, limits::kImagePixels));
  }
}

}  // namespace splkit

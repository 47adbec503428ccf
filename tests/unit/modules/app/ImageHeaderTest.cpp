#include "modules/app/tools/ImageHeader.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace splkit {
namespace {

void appendBigEndian(std::string& s, std::uint32_t v, int bytes) {
  for (int shift = 8 * (bytes - 1); shift >= 0; shift -= 8)
    s += static_cast<char>((v >> shift) & 0xFF);
}

// The signature and an IHDR chunk (the CRC is not checked by the header reader, so it is left 0).
std::string pngHeaderOf(std::uint32_t w, std::uint32_t h) {
  std::string s("\x89PNG\r\n\x1a\n", 8);
  appendBigEndian(s, 13, 4);
  s += "IHDR";
  appendBigEndian(s, w, 4);
  appendBigEndian(s, h, 4);
  s += std::string("\x08\x02\x00\x00\x00", 5);
  appendBigEndian(s, 0, 4);
  return s;
}

std::string jpegSegment(std::uint8_t marker, const std::string& payload) {
  std::string s = "\xFF";
  s += static_cast<char>(marker);
  appendBigEndian(s, static_cast<std::uint32_t>(payload.size() + 2), 2);
  return s + payload;
}

// SOI, an APP0 and a DHT segment to skip, the frame header `sof`, then scan bytes and EOI.
std::string jpegOf(std::uint8_t sof, std::uint32_t w, std::uint32_t h, bool withEnd = true) {
  std::string s("\xFF\xD8", 2);
  s += jpegSegment(0xE0, std::string("JFIF\0\x01\x01\0\0\x01\0\x01\0\0", 14));
  s += jpegSegment(0xC4, std::string(20, '\x01'));  // DHT is 0xC4, inside the SOF range but not a frame
  std::string frame(1, '\x08');
  appendBigEndian(frame, h, 2);
  appendBigEndian(frame, w, 2);
  frame += std::string("\x01\x01\x11\x00", 4);
  s += "\xFF\xFF";  // fill bytes before a marker are legal
  s += jpegSegment(sof, frame).substr(1);
  s += jpegSegment(0xDA, std::string("\x01\x01\x00\x00\x3F\x00", 6));
  s += std::string("\x12\xFF\x00\x34", 4);  // entropy-coded data with a stuffed 0xFF
  if (withEnd) s += "\xFF\xD9";
  return s;
}

std::string errorOf(const std::string& bytes) {
  try {
    readImageHeader(bytes);
  } catch (const ImageHeaderError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string encoded(const std::string& ext, int w, int h) {
  std::vector<unsigned char> out;
  cv::imencode(ext, cv::Mat(h, w, CV_8UC3, cv::Scalar(10, 120, 30)), out);
  return std::string(out.begin(), out.end());
}

TEST(ImageHeader, ReadsPngSize) {
  const ImageHeader h = readImageHeader(pngHeaderOf(640, 480));
  EXPECT_EQ(h.format, ImageFormat::Png);
  EXPECT_EQ(h.width, 640);
  EXPECT_EQ(h.height, 480);
  const ImageHeader huge = readImageHeader(pngHeaderOf(100000, 75000));
  EXPECT_EQ(huge.width, 100000);
  EXPECT_EQ(huge.height, 75000);
  EXPECT_EQ(readImageHeader(pngHeaderOf(0xFFFFFFFFu, 1)).width, 0xFFFFFFFFLL);
}

TEST(ImageHeader, ReadsJpegSizeFromAnyFrameHeader) {
  for (const std::uint8_t sof : {0xC0, 0xC1, 0xC2, 0xC3, 0xC5, 0xC9, 0xCF}) {
    const ImageHeader h = readImageHeader(jpegOf(sof, 1280, 960));
    EXPECT_EQ(h.format, ImageFormat::Jpeg) << int(sof);
    EXPECT_EQ(h.width, 1280) << int(sof);
    EXPECT_EQ(h.height, 960) << int(sof);
  }
}

TEST(ImageHeader, ReadsWhatOpenCvWrites) {
  const ImageHeader png = readImageHeader(encoded(".png", 64, 48));
  EXPECT_EQ(png.format, ImageFormat::Png);
  EXPECT_EQ(png.width, 64);
  EXPECT_EQ(png.height, 48);
  const ImageHeader jpg = readImageHeader(encoded(".jpg", 320, 240));
  EXPECT_EQ(jpg.format, ImageFormat::Jpeg);
  EXPECT_EQ(jpg.width, 320);
  EXPECT_EQ(jpg.height, 240);
}

TEST(ImageHeader, RefusesCutShortHeaders) {
  const std::string png = pngHeaderOf(640, 480);
  EXPECT_EQ(errorOf(png.substr(0, 6)), "corrupt PNG data (the signature is cut short or damaged)");
  EXPECT_EQ(errorOf(png.substr(0, 20)), "corrupt PNG data (the header is cut short)");
  std::string notIhdr = png;
  notIhdr.replace(12, 4, "IDAT");
  EXPECT_EQ(errorOf(notIhdr), "corrupt PNG data (the first chunk is not IHDR)");
  EXPECT_EQ(errorOf(pngHeaderOf(0, 480)), "corrupt PNG data (a size of 0x480)");

  const std::string jpeg = jpegOf(0xC0, 640, 480);
  EXPECT_EQ(errorOf(jpeg.substr(0, 2)), "corrupt JPEG data (cut short before the frame header)");
  EXPECT_EQ(errorOf(jpeg.substr(0, 10)), "corrupt JPEG data (cut short before the frame header)");
  EXPECT_EQ(errorOf(jpegOf(0xC0, 640, 480, false)), "corrupt JPEG data (cut short: no end-of-image marker)");
  EXPECT_EQ(errorOf(jpeg.substr(0, jpeg.find("\xFF\xDA"))), "corrupt JPEG data (cut short before the scan)");
  const std::string real = encoded(".jpg", 320, 240);
  EXPECT_EQ(errorOf(real.substr(0, real.size() / 2)),
            "corrupt JPEG data (cut short: no end-of-image marker)");
  EXPECT_EQ(errorOf(jpegOf(0xC0, 0, 480)), "corrupt JPEG data (a size of 0x480)");
  EXPECT_EQ(errorOf(std::string("\xFF\xD8\xFF\xD9", 4)),
            "corrupt JPEG data (the image ends before its frame header)");
  EXPECT_EQ(errorOf(std::string("\xFF\xD8\x00\x00", 4)), "corrupt JPEG data (no marker at byte 2)");
  // A segment length pointing past the end is not followed.
  EXPECT_EQ(errorOf(std::string("\xFF\xD8\xFF\xE0\xFF\xFF", 6)),
            "corrupt JPEG data (cut short before the frame header)");
}

TEST(ImageHeader, RefusesWhatIsNeitherPngNorJpeg) {
  EXPECT_EQ(errorOf(""), "not a PNG or JPEG file (it is empty)");
  EXPECT_EQ(errorOf("GIF89a\x01\x00\x01\x00"), "not a PNG or JPEG file");
  EXPECT_EQ(errorOf("BM\x36\x00\x00\x00"), "not a PNG or JPEG file");
  EXPECT_EQ(errorOf("criteria: [time]\n"), "not a PNG or JPEG file");
  EXPECT_EQ(errorOf(std::string(1000, '\0')), "not a PNG or JPEG file");
}

TEST(ImageHeader, LimitsSidesAndPixels) {
  EXPECT_NO_THROW(checkImageLimits({ImageFormat::Png, 4096, 4096}));
  EXPECT_NO_THROW(checkImageLimits({ImageFormat::Jpeg, 2, 2}));
  EXPECT_THROW(checkImageLimits({ImageFormat::Png, 4097, 2}), ImageHeaderError);
  EXPECT_THROW(checkImageLimits({ImageFormat::Png, 2, 4097}), ImageHeaderError);
  try {
    checkImageLimits(readImageHeader(pngHeaderOf(100000, 75000)));
    ADD_FAILURE() << "accepted";
  } catch (const ImageHeaderError& e) {
    EXPECT_STREQ(e.what(),
                 "100000x75000 pixels is over the limit for an image (sides up to 4096, 16777216 pixels in "
                 "all; docs/limits.md)");
  }
}

}  // namespace
}  // namespace splkit

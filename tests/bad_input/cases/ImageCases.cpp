// Camera images (`splkit vision`): headers claiming sizes no camera has, cut-short and corrupt data,
// formats that are not PNG or JPEG, pixel layouts vision cannot use.

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "tests/bad_input/Support.h"

namespace splkit::badinput {

namespace {

std::string encoded(const std::string& ext, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  cv::imencode(ext, image, bytes);
  return {bytes.begin(), bytes.end()};
}

cv::Mat colourImage(int width, int height) {
  cv::Mat m(height, width, CV_8UC3);
  cv::randu(m, cv::Scalar::all(0), cv::Scalar::all(255));
  return m;
}

std::uint32_t pngCrc32(const std::string& bytes, std::size_t from, std::size_t count) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = from; i < from + count; ++i) {
    c ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k)
      c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void putBigEndian(std::string& bytes, std::size_t at, std::uint32_t value, int count) {
  for (int i = 0; i < count; ++i)
    bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * (count - 1 - i))) & 0xFFu);
}

// A valid PNG whose IHDR (bytes 16..23, CRC over 12..28) claims width x height.
std::string pngClaiming(std::uint32_t width, std::uint32_t height) {
  std::string png = encoded(".png", colourImage(16, 16));
  putBigEndian(png, 16, width, 4);
  putBigEndian(png, 20, height, 4);
  putBigEndian(png, 29, pngCrc32(png, 12, 17), 4);
  return png;
}

// A valid JPEG whose SOF0 frame header claims width x height.
std::string jpegClaiming(std::uint16_t width, std::uint16_t height) {
  std::string jpg = encoded(".jpg", colourImage(16, 16));
  const std::size_t sof = jpg.find("\xff\xc0");
  putBigEndian(jpg, sof + 5, height, 2);
  putBigEndian(jpg, sof + 7, width, 2);
  return jpg;
}

BadInput imageCase(std::string name, std::string file, std::string bytes, std::vector<std::string> mentions) {
  BadInput c = refused(std::move(name), "image", {"vision", "{dir}/" + file}, std::move(mentions));
  c.files = {{file, std::move(bytes)}};
  return c;
}

}  // namespace

Cases imageCases() {
  const std::string png = encoded(".png", colourImage(64, 48));
  const std::string jpg = encoded(".jpg", colourImage(64, 48));
  std::string corruptPng = png;
  for (std::size_t i = 60; i < corruptPng.size() - 20; ++i)
    corruptPng[i] = static_cast<char>(corruptPng[i] ^ 0x5A);
  cv::Mat deep(48, 64, CV_16UC3, cv::Scalar::all(1000));
  Cases out = {
      imageCase("png_claims_100000x75000", "big.png", pngClaiming(100000, 75000), {"big.png", "100000"}),
      imageCase("png_claims_65536x1", "wide.png", pngClaiming(65536, 1), {"wide.png", "65536"}),
      imageCase("png_claims_1x65536", "tall.png", pngClaiming(1, 65536), {"tall.png", "65536"}),
      imageCase("png_claims_4100x4100", "square.png", pngClaiming(4100, 4100), {"square.png", "4100"}),
      imageCase("png_claims_0x0", "zero.png", pngClaiming(0, 0), {"zero.png"}),
      imageCase("png_claims_2pow31", "huge.png", pngClaiming(0x80000000u, 0x80000000u), {"huge.png"}),
      imageCase("jpeg_claims_60000x60000", "big.jpg", jpegClaiming(60000, 60000), {"big.jpg", "60000"}),
      imageCase("jpeg_claims_0x0", "zero.jpg", jpegClaiming(0, 0), {"zero.jpg"}),
      imageCase("png_cut_short", "cut.png", png.substr(0, png.size() / 2), {"cut.png"}),
      imageCase("png_header_only", "head.png", png.substr(0, 33), {"head.png"}),
      imageCase("png_signature_only", "sig.png", png.substr(0, 8), {"sig.png"}),
      imageCase("png_corrupt_data", "corrupt.png", corruptPng, {"corrupt.png"}),
      imageCase("jpeg_cut_short", "cut.jpg", jpg.substr(0, jpg.size() / 3), {"cut.jpg"}),
      imageCase("jpeg_markers_only", "soi.jpg", "\xff\xd8\xff\xd9", {"soi.jpg"}),
      imageCase("bmp", "image.bmp", encoded(".bmp", colourImage(64, 48)), {"image.bmp"}),
      imageCase("bmp_named_png", "bmp.png", encoded(".bmp", colourImage(64, 48)), {"bmp.png"}),
      imageCase("ppm", "image.ppm", encoded(".ppm", colourImage(64, 48)), {"image.ppm"}),
      imageCase("tiff", "image.tiff", encoded(".tiff", colourImage(64, 48)), {"image.tiff"}),
      imageCase("gif_magic", "image.gif", "GIF89a\x10\x00\x10\x00\x00\x00\x00;", {"image.gif"}),
      imageCase("text_named_png", "text.png", "this is not an image\n", {"text.png"}),
      imageCase("grey_png", "grey.png", encoded(".png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(100))),
                {"grey.png"}),
      imageCase("png_16_bit", "deep.png", encoded(".png", deep), {"deep.png", "8 bits"}),
      imageCase("png_odd_width", "odd.png", encoded(".png", colourImage(65, 48)), {"odd.png", "odd"}),
      imageCase("png_one_pixel", "one.png", encoded(".png", colourImage(1, 1)), {"one.png"}),
  };
  BadInput big = refused("png_oversized_file", "image", {"vision", "{dir}/big.png"}, {"big.png", "limit"});
  big.prepare = [](const std::string& dir) { makeSparseFile(dir + "/big.png", 100u << 20); };
  out.push_back(big);
  BadInput raw = refused("raw_size_too_large", "image", {"vision", "{dir}/raw.yuv", "--size", "65536x65536"},
                         {"--size"});
  raw.files = {{"raw.yuv", std::string(64, '\x80')}};
  out.push_back(raw);
  BadInput rawShort = refused("raw_wrong_length", "image", {"vision", "{dir}/raw.yuv", "--size", "640x480"},
                              {"raw.yuv", "640x480"});
  rawShort.files = {{"raw.yuv", std::string(1000, '\x80')}};
  out.push_back(rawShort);
  return out;
}

}  // namespace splkit::badinput

#include "modules/sim/CameraRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "perception/vision/Yuyv.h"

namespace splkit {

namespace {

// Texels hold [Y, U, Y, V] so that an even pixel takes the low half (Y U) and an odd pixel the high half
// (Y V) of the same word: the image is written directly in YUYV order, U sampled at the pair's left
// pixel and V at its right one.
using Texel = std::uint32_t;

inline Texel packYuv(int y, int u, int v) {
  auto c = [](int x) { return static_cast<std::uint32_t>(std::clamp(x, 0, 255)); };
  return c(y) | c(u) << 8 | c(y) << 16 | c(v) << 24;
}

inline Texel packRgb(int r, int g, int b) {
  int y, u, v;
  vision::bgrToYuv(b, g, r, y, u, v);
  return packYuv(y, u, v);
}

inline std::uint16_t halfOf(Texel t, int u) {
  return static_cast<std::uint16_t>(t >> (16 * (u & 1)));
}

// floor() for the hall's coordinates without a libm call on baseline x86-64 (clamped: far-off hits of
// grazing rays stay convertible).
inline int floorInt(float x) {
  x = std::min(std::max(x, -1e6f), 1e6f);
  const int i = static_cast<int>(x);
  return i - (static_cast<float>(i) > x);
}

inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Deterministic value in [0, 1) from integer coordinates.
inline double hash01(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  return static_cast<double>(splitmix(a * 0x1F1F1F1Full ^ splitmix(b * 0x2545F491ull ^ splitmix(c))) >> 11) *
         (1.0 / 9007199254740992.0);
}

// Shading of an object's surface: mostly the hall's diffuse light from everywhere above (so that faces
// turned towards any camera keep their colour), a main light from almost overhead, and a little less
// light underneath.
inline double shade(const Eigen::Vector3d& normal) {
  static const Eigen::Vector3d light = Eigen::Vector3d(0.1, 0.1, 1.0).normalized();
  return 0.74 + 0.26 * std::max(0.0, normal.dot(light)) + 0.08 * normal.z();
}

enum class Kind : std::uint8_t { Sphere, Box, Cylinder, Net };
enum class Material : std::uint8_t { Plain, Ball, Net };

// A ray-cast primitive in its own frame (centre at the origin): a sphere of radius half.x(), a box of
// half extents half, a cylinder along local z (radius half.x(), half length half.z()), or a net: the
// rectangle |x| <= half.x(), |y| <= half.y() of the local plane z = 0 with a mesh of strands.
struct Primitive {
  Kind kind = Kind::Box;
  Material material = Material::Plain;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // local to field
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();        // field frame
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double y = 0, u = 128, v = 128;                       // base colour
  Eigen::Matrix3d print = Eigen::Matrix3d::Identity();  // ball: field to ball frame
};

Primitive colouredPrimitive(Kind kind, int r, int g, int b) {
  Primitive p;
  p.kind = kind;
  int y, u, v;
  vision::bgrToYuv(b, g, r, y, u, v);
  p.y = y, p.u = u, p.v = v;
  return p;
}

struct Rgb {
  int r, g, b;
};

Rgb jerseyRgb(vision::JerseyColour c) {
  using J = vision::JerseyColour;
  switch (c) {
    case J::Blue:
      return {25, 60, 190};
    case J::Red:
      return {200, 30, 35};
    case J::Yellow:
      return {235, 205, 25};
    case J::Black:
      return {28, 28, 30};
    case J::White:
      return {238, 238, 236};
    case J::Green:
      return {20, 140, 50};
    case J::Orange:
      return {245, 115, 20};
    case J::Purple:
      return {115, 40, 160};
    case J::Brown:
      return {110, 68, 38};
    case J::Gray:
      return {128, 128, 128};
    case J::Unknown:
      break;
  }
  return {128, 128, 128};
}

// Camera geometry in float for the inner loops: ray(u, v) = c + u a + v b in the field frame, for the
// pixel centre (u + 0.5, v + 0.5) given by integer indices u, v.
struct RayBasis {
  Eigen::Vector3d a, b, c, origin;
};

RayBasis rayBasis(const vision::CameraModel& camera) {
  const auto& k = camera.intrinsics();
  const Eigen::Matrix3d R = camera.cameraToGround().linear();
  RayBasis rb;
  rb.a = R * Eigen::Vector3d(0, -1.0 / k.fx, 0);
  rb.b = R * Eigen::Vector3d(0, 0, -1.0 / k.fy);
  rb.c = R * Eigen::Vector3d(1.0, (k.cx - 0.5) / k.fx, (k.cy - 0.5) / k.fy);
  rb.origin = camera.position();
  return rb;
}

}  // namespace

struct CameraRenderer::Impl {
  FieldDescription field;

  // Carpet texture: mip levels of luminance bytes in 8x8-texel tiles (one cache line each, so that the
  // lookups of an image row touch few lines whatever the view direction); the carpet has two colours,
  // green and white, so a texel's Y gives its chroma through a palette of packed colours.
  static constexpr double texelSize = 0.01;
  static constexpr int levels = 5;
  struct Level {
    int width = 0, height = 0, tilesX = 0;
    std::vector<std::uint8_t> texels;
    std::size_t index(int ix, int iy) const {
      return ((static_cast<std::size_t>(iy >> 3) * tilesX + (ix >> 3)) << 6) + ((iy & 7) << 3) + (ix & 7);
    }
    std::uint8_t at(int ix, int iy) const { return texels[index(ix, iy)]; }
  };
  std::array<Level, levels> mips;
  std::array<Texel, 256> carpetPalette{};
  double halfCarpetLength = 0, halfCarpetWidth = 0;

  // The hall: floor beyond the carpet, four walls, a ceiling.
  float hallX = 0, hallY = 0, hallHeight = 4.0f;
  std::vector<Texel> wallPanels;  // by wall and panel index
  std::vector<float> wallPanelTops;
  static constexpr int panelsPerWall = 40;
  static constexpr float panelWidth = 0.9f;

  std::vector<Primitive> goals;

  // Unit Gaussian noise, 16 per sigma on Y bytes (even) and 8 on chroma bytes (odd).
  static constexpr int noiseSize = 1 << 17;
  std::vector<std::int8_t> noise;

  explicit Impl(const FieldDescription& f);
  void buildTexture();
  void buildHall();
  void buildGoals();
  void buildNoise();

  Texel background(const Eigen::Vector3f& o, const Eigen::Vector3f& d) const;
  Texel hallFloor(float x, float y) const;
  // Fixed colours of the hall, packed once.
  Texel seamColour = 0, lampColour = 0, ceilingColour = 0, skirtingColour = 0, beamColour = 0, wallColour = 0;
  std::array<Texel, 64> floorTiles{};
};

CameraRenderer::Impl::Impl(const FieldDescription& f) : field(f) {
  if (!(f.length > 0 && f.width > 0 && f.border >= 0 && f.lineWidth > 0) || f.length > 200 || f.width > 200 ||
      f.border > 20)
    throw std::invalid_argument("CameraRenderer: field dimensions must be positive and at most 200 m");
  halfCarpetLength = f.carpetLength() / 2;
  halfCarpetWidth = f.carpetWidth() / 2;
  buildTexture();
  buildHall();
  buildGoals();
  buildNoise();
}

void CameraRenderer::Impl::buildTexture() {
  const int W = static_cast<int>(std::ceil(field.carpetLength() / texelSize));
  const int H = static_cast<int>(std::ceil(field.carpetWidth() / texelSize));
  // Line coverage per texel, from the distance of the texel's centre to each painted stripe (a box
  // filter of one texel across the edge).
  std::vector<std::uint8_t> cover(static_cast<std::size_t>(W) * H, 0);  // 0..255
  const double hw = field.lineWidth / 2;
  auto coverage = [&](double inside) { return std::clamp(inside / texelSize + 0.5, 0.0, 1.0); };
  auto texelCentre = [&](int ix, int iy) {
    return Eigen::Vector2d((ix + 0.5) * texelSize - halfCarpetLength,
                           (iy + 0.5) * texelSize - halfCarpetWidth);
  };
  auto paint = [&](double x0, double y0, double x1, double y1, auto&& inside) {
    const int ix0 = std::max(0, static_cast<int>(std::floor((x0 + halfCarpetLength) / texelSize)) - 1);
    const int ix1 = std::min(W - 1, static_cast<int>(std::ceil((x1 + halfCarpetLength) / texelSize)) + 1);
    const int iy0 = std::max(0, static_cast<int>(std::floor((y0 + halfCarpetWidth) / texelSize)) - 1);
    const int iy1 = std::min(H - 1, static_cast<int>(std::ceil((y1 + halfCarpetWidth) / texelSize)) + 1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        std::uint8_t& c = cover[static_cast<std::size_t>(iy) * W + ix];
        c = std::max(c, static_cast<std::uint8_t>(inside(texelCentre(ix, iy)) * 255.0 + 0.5));
      }
  };
  for (const FieldLine& line : field.lines()) {
    const Eigen::Vector2d d = line.to - line.from;
    const double length = d.norm();
    if (length < 1e-9) continue;
    const Eigen::Vector2d along = d / length, across(-along.y(), along.x());
    // Long lines run on to the outer edge of the line they meet; the marks' short bars are as long as
    // the mark.
    const double extend = length > 2.5 * field.penaltyMarkSize ? hw : 0.0;
    const double r = hw + extend + texelSize;
    paint(std::min(line.from.x(), line.to.x()) - r, std::min(line.from.y(), line.to.y()) - r,
          std::max(line.from.x(), line.to.x()) + r, std::max(line.from.y(), line.to.y()) + r,
          [&](const Eigen::Vector2d& p) {
            const Eigen::Vector2d q = p - line.from;
            const double a = q.dot(along), b = q.dot(across);
            return std::min(coverage(hw - std::abs(b)), coverage(std::min(a + extend, length + extend - a)));
          });
  }
  const double R = field.centreCircleRadius();
  if (R > hw) {
    paint(-R - hw, -R - hw, R + hw, R + hw, [&](const Eigen::Vector2d& p) {
      return coverage(hw - std::abs((p - field.centreCircleCentre()).norm() - R));
    });
  }

  // Colours: carpet green with a mild grain and mowing stripes across the field, lines white.
  int gy, gu, gv;
  vision::bgrToYuv(58, 138, 62, gy, gu, gv);
  constexpr double lineY = 232;
  std::vector<float> Y(cover.size());
  for (int iy = 0; iy < H; ++iy)
    for (int ix = 0; ix < W; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy) * W + ix;
      const double x = (ix + 0.5) * texelSize - halfCarpetLength;
      const double stripe = (static_cast<int>(std::floor(x / 0.6 + 100)) % 2) ? 3.0 : -3.0;
      const double grain = (hash01(ix, iy, 1) - 0.5) * 10.0;
      const double lineGrain = (hash01(ix, iy, 3) - 0.5) * 6.0;
      const double c = cover[i] * (1.0 / 255.0);
      Y[i] = static_cast<float>((1 - c) * (gy + stripe + grain) + c * (lineY + lineGrain));
    }
  // Chroma of a texel from its Y: the share of line white in a blend of green and white.
  for (int y = 0; y < 256; ++y) {
    const double c = std::clamp((y - (gy + 4.0)) / (lineY - 4.0 - gy), 0.0, 1.0);
    carpetPalette[y] = packYuv(y, static_cast<int>(std::lround(gu + c * (128 - gu))),
                               static_cast<int>(std::lround(gv + c * (128 - gv))));
  }

  // Mip levels by 2x2 averages (odd sizes repeat their last texel).
  int w = W, h = H;
  for (int L = 0; L < levels; ++L) {
    Level& lv = mips[L];
    lv.width = w, lv.height = h;
    lv.tilesX = (w + 7) / 8;
    const int tilesY = (h + 7) / 8;
    lv.texels.assign(static_cast<std::size_t>(lv.tilesX) * tilesY * 64, 0);
    for (int iy = 0; iy < tilesY * 8; ++iy)
      for (int ix = 0; ix < lv.tilesX * 8; ++ix) {
        const std::size_t i = static_cast<std::size_t>(std::min(iy, h - 1)) * w + std::min(ix, w - 1);
        lv.texels[lv.index(ix, iy)] = static_cast<std::uint8_t>(std::clamp(Y[i] + 0.5f, 0.0f, 255.0f));
      }
    if (L + 1 == levels) break;
    const int w2 = (w + 1) / 2, h2 = (h + 1) / 2;
    std::vector<float> Y2(static_cast<std::size_t>(w2) * h2);
    for (int iy = 0; iy < h2; ++iy)
      for (int ix = 0; ix < w2; ++ix) {
        const int x0 = 2 * ix, x1 = std::min(2 * ix + 1, w - 1), y0 = 2 * iy,
                  y1 = std::min(2 * iy + 1, h - 1);
        auto avg = [&](const std::vector<float>& P) {
          return 0.25f *
                 (P[static_cast<std::size_t>(y0) * w + x0] + P[static_cast<std::size_t>(y0) * w + x1] +
                  P[static_cast<std::size_t>(y1) * w + x0] + P[static_cast<std::size_t>(y1) * w + x1]);
        };
        const std::size_t j = static_cast<std::size_t>(iy) * w2 + ix;
        Y2[j] = avg(Y);
      }
    Y.swap(Y2);
    w = w2, h = h2;
  }
}

void CameraRenderer::Impl::buildHall() {
  hallX = static_cast<float>(halfCarpetLength + 3.0);
  hallY = static_cast<float>(halfCarpetWidth + 2.5);
  // Clutter along the walls: panels of furniture, boards, people, windows; white-ish and dark ones too
  // so that vision meets realistic non-field background above the field boundary.
  static const Rgb palette[] = {{236, 236, 230}, {32, 32, 36},    {60, 80, 150},   {165, 55, 45},
                                {140, 100, 60},  {118, 118, 124}, {175, 192, 212}, {205, 185, 95},
                                {18, 18, 20},    {200, 192, 172}, {90, 110, 80},   {225, 225, 225}};
  constexpr int paletteSize = sizeof(palette) / sizeof(palette[0]);
  seamColour = packRgb(80, 72, 64);
  lampColour = packRgb(252, 250, 240);
  ceilingColour = packRgb(196, 196, 190);
  skirtingColour = packRgb(50, 50, 52);
  beamColour = packRgb(150, 150, 148);
  wallColour = packRgb(198, 188, 166);
  for (int i = 0; i < static_cast<int>(floorTiles.size()); ++i) {
    const int o = static_cast<int>(hash01(i, 9, 9) * 14.0);
    floorTiles[i] = packRgb(120 + o, 106 + o, 90 + o);
  }
  wallPanels.resize(4 * panelsPerWall);
  wallPanelTops.resize(wallPanels.size());
  for (int i = 0; i < static_cast<int>(wallPanels.size()); ++i) {
    const Rgb& c = palette[static_cast<int>(hash01(i, 7, 7) * paletteSize) % paletteSize];
    wallPanels[i] = packRgb(c.r, c.g, c.b);
    wallPanelTops[i] = static_cast<float>(0.6 + 1.8 * hash01(i, 8, 8));
  }
}

void CameraRenderer::Impl::buildGoals() {
  const GoalDescription& g = field.goal;
  const double r = g.postDiameter / 2;
  // Where SimWorld's colliders stand (FieldDescription::goalPosts), so that what a robot sees is what
  // it bumps into; the crossbar's top is at the goal's height.
  for (int side : {-1, 1}) {
    const double xPost = side * std::abs(field.goalPosts()[side < 0 ? 0 : 2].x());
    for (int s : {-1, 1}) {
      Primitive post = colouredPrimitive(Kind::Cylinder, 245, 245, 245);
      post.centre = Eigen::Vector3d(xPost, s * (g.innerWidth / 2 + r), g.height / 2);
      post.half = Eigen::Vector3d(r, r, g.height / 2);
      goals.push_back(post);
    }
    Primitive bar = colouredPrimitive(Kind::Cylinder, 245, 245, 245);
    bar.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    bar.centre = Eigen::Vector3d(xPost, 0, g.height - r);
    bar.half = Eigen::Vector3d(r, r, g.innerWidth / 2 + r);
    goals.push_back(bar);

    // The net: back, sides and roof, from behind the posts to the goal's depth behind the goal line.
    const double x0 = field.length / 2 + 2 * r, x1 = field.length / 2 + std::max(g.depth, 3 * r);
    const double yHalf = g.innerWidth / 2 + r, top = g.height - r;
    Primitive net = colouredPrimitive(Kind::Net, 205, 205, 208);
    net.material = Material::Net;
    Primitive back = net;  // local x along field z, y along field y, normal along field x
    back.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    back.centre = Eigen::Vector3d(side * x1, 0, top / 2);
    back.half = Eigen::Vector3d(top / 2, yHalf, 0);
    goals.push_back(back);
    for (int s : {-1, 1}) {
      Primitive wall = net;  // local x along field x, y along field z
      wall.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
      wall.centre = Eigen::Vector3d(side * (x0 + x1) / 2, s * yHalf, top / 2);
      wall.half = Eigen::Vector3d((x1 - x0) / 2, top / 2, 0);
      goals.push_back(wall);
    }
    Primitive roof = net;
    roof.centre = Eigen::Vector3d(side * (x0 + x1) / 2, 0, top);
    roof.half = Eigen::Vector3d((x1 - x0) / 2, yHalf, 0);
    goals.push_back(roof);
  }
}

void CameraRenderer::Impl::buildNoise() {
  noise.resize(noiseSize);
  std::uint64_t state = 0x5EEDF00Dull;
  for (int i = 0; i < noiseSize; i += 2) {
    // Box-Muller from a fixed-seed generator: the table is the same in every process.
    const double u1 =
        (static_cast<double>((state = splitmix(state)) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
    const double u2 = static_cast<double>((state = splitmix(state)) >> 11) * (1.0 / 9007199254740992.0);
    const double m = std::sqrt(-2.0 * std::log(u1));
    const double n0 = m * std::cos(2 * M_PI * u2), n1 = m * std::sin(2 * M_PI * u2);
    noise[i] = static_cast<std::int8_t>(std::clamp(std::lround(16.0 * n0), -127l, 127l));
    noise[i + 1] = static_cast<std::int8_t>(std::clamp(std::lround(8.0 * n1), -127l, 127l));
  }
}

Texel CameraRenderer::Impl::hallFloor(float x, float y) const {
  // Grey-brown hall floor in 1 m tiles of slightly different shades, with darker seams.
  const int ix = floorInt(x), iy = floorInt(y);
  if (x - static_cast<float>(ix) < 0.02f || y - static_cast<float>(iy) < 0.02f) return seamColour;
  const unsigned tile = static_cast<unsigned>(ix * 7 + iy * 13 + 4096);
  return floorTiles[tile & 63];
}

Texel CameraRenderer::Impl::background(const Eigen::Vector3f& o, const Eigen::Vector3f& d) const {
  constexpr float inf = std::numeric_limits<float>::infinity();
  const float tx = d.x() > 1e-9f ? (hallX - o.x()) / d.x() : d.x() < -1e-9f ? (-hallX - o.x()) / d.x() : inf;
  const float ty = d.y() > 1e-9f ? (hallY - o.y()) / d.y() : d.y() < -1e-9f ? (-hallY - o.y()) / d.y() : inf;
  const float tz = d.z() > 1e-9f ? (hallHeight - o.z()) / d.z() : d.z() < -1e-9f ? -o.z() / d.z() : inf;
  if (tz <= tx && tz <= ty) {
    const float x = o.x() + tz * d.x(), y = o.y() + tz * d.y();
    if (d.z() < 0) return hallFloor(x, y);
    // Ceiling: rows of lamps on a light grey ceiling.
    const float fx = x * 0.4f - static_cast<float>(floorInt(x * 0.4f)),
                fy = y * 0.5f - static_cast<float>(floorInt(y * 0.5f));
    return (fx < 0.3f && fy < 0.5f) ? lampColour : ceilingColour;
  }
  int wall;
  float s, z;
  if (tx <= ty) {
    wall = d.x() > 0 ? 0 : 1;
    s = o.y() + tx * d.y(), z = o.z() + tx * d.z();
  } else {
    wall = d.y() > 0 ? 2 : 3;
    s = o.x() + ty * d.x(), z = o.z() + ty * d.z();
  }
  if (z < 0.12f) return skirtingColour;
  const float sp = s * (1.0f / panelWidth);
  const int ip = floorInt(sp);
  const float fp = static_cast<float>(ip);
  const int panel = std::clamp(ip + panelsPerWall / 2, 0, panelsPerWall - 1);
  const int i = wall * panelsPerWall + panel;
  const float inPanel = sp - fp;
  if (z < wallPanelTops[i] && inPanel > 0.04f) return wallPanels[i];
  if (z > 3.2f) return beamColour;  // under the roof
  return wallColour;
}

CameraRenderer::CameraRenderer(const FieldDescription& field) : impl_(std::make_shared<const Impl>(field)) {}

namespace {

struct Target {
  std::uint16_t* pixels;  // YUYV as one 16-bit [Y, U|V] per pixel
  float* depth;           // camera depth of the nearest object per pixel (infinity: ground / hall)
  int width, height;
};

// Screen rectangle [u0, u1) x [v0, v1) that contains a primitive; empty if it is behind the camera.
bool screenBounds(const Primitive& p, const vision::CameraModel& camera, int& u0, int& u1, int& v0, int& v1) {
  const auto& k = camera.intrinsics();
  Eigen::Vector3d half = p.half;
  if (p.kind == Kind::Sphere) half = Eigen::Vector3d::Constant(p.half.x());
  if (p.kind == Kind::Cylinder) half.y() = half.x();
  const Eigen::Isometry3d toCamera = camera.cameraToGround().inverse();
  double umin = 1e30, umax = -1e30, vmin = 1e30, vmax = -1e30;
  // The box's corners in the camera frame; a primitive that reaches behind the camera is bounded by the
  // corners in front and the points where its edges cross the near plane (the visible part's hull), not
  // by the whole screen: goal nets reach behind a robot standing in the goal.
  constexpr double nearPlane = 0.01;
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                                 i & 4 ? half.z() : -half.z());
    c[static_cast<std::size_t>(i)] = toCamera * (p.centre + p.rotation * corner);
  }
  bool anyFront = false;
  const auto addPoint = [&](const Eigen::Vector3d& q) {
    const double u = k.cx - k.fx * q.y() / q.x(), v = k.cy - k.fy * q.z() / q.x();
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  };
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d& a = c[static_cast<std::size_t>(i)];
    if (a.x() >= nearPlane) {
      anyFront = true;
      addPoint(a);
    }
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;  // each edge once, from its lower corner
      const Eigen::Vector3d& b = c[static_cast<std::size_t>(i | bit)];
      if ((a.x() < nearPlane) != (b.x() < nearPlane)) {
        addPoint(a + (b - a) * ((nearPlane - a.x()) / (b.x() - a.x())));
      }
    }
  }
  if (!anyFront) return false;
  u0 = static_cast<int>(std::clamp(std::floor(umin), 0.0, static_cast<double>(k.width)));
  u1 = static_cast<int>(std::clamp(std::ceil(umax) + 1, 0.0, static_cast<double>(k.width)));
  v0 = static_cast<int>(std::clamp(std::floor(vmin), 0.0, static_cast<double>(k.height)));
  v1 = static_cast<int>(std::clamp(std::ceil(vmax) + 1, 0.0, static_cast<double>(k.height)));
  return u0 < u1 && v0 < v1;
}

// The 12 directions of the ball's black patches (an icosahedron's vertices).
const std::array<Eigen::Vector3d, 12>& patchDirections() {
  static const std::array<Eigen::Vector3d, 12> dirs = [] {
    std::array<Eigen::Vector3d, 12> d;
    const double phi = (1 + std::sqrt(5.0)) / 2;
    int n = 0;
    for (int a : {-1, 1})
      for (int b : {-1, 1}) {
        d[n++] = Eigen::Vector3d(0, a, b * phi).normalized();
        d[n++] = Eigen::Vector3d(a, b * phi, 0).normalized();
        d[n++] = Eigen::Vector3d(b * phi, 0, a).normalized();
      }
    return d;
  }();
  return dirs;
}

struct ScreenBox {
  int u0 = 0, u1 = 0, v0 = 0, v1 = 0;
};

void drawPrimitive(const Primitive& p, const ScreenBox& box, const vision::CameraModel& camera,
                   const RayBasis& rb, Target& t) {
  const int u0 = box.u0, u1 = box.u1, v0 = box.v0, v1 = box.v1;
  const Eigen::Vector3d o = p.rotation.transpose() * (rb.origin - p.centre);
  const Eigen::Vector3d a = p.rotation.transpose() * rb.a, b = p.rotation.transpose() * rb.b,
                        c = p.rotation.transpose() * rb.c;
  const double fx = camera.intrinsics().fx;
  const double r = p.half.x();
  for (int v = v0; v < v1; ++v) {
    const Eigen::Vector3d rowStart = c + v * b;
    for (int u = u0; u < u1; ++u) {
      const Eigen::Vector3d d = rowStart + u * a;
      double tHit = -1;
      Eigen::Vector3d normal;  // local frame
      switch (p.kind) {
        case Kind::Sphere: {
          const double A = d.squaredNorm(), B = o.dot(d), C = o.squaredNorm() - r * r;
          const double disc = B * B - A * C;
          if (disc < 0) continue;
          tHit = (-B - std::sqrt(disc)) / A;
          normal = (o + tHit * d) / r;
          break;
        }
        case Kind::Box: {
          double tn = -1e30, tf = 1e30;
          int axis = -1;
          for (int i = 0; i < 3; ++i) {
            if (std::abs(d[i]) < 1e-12) {
              if (std::abs(o[i]) > p.half[i]) tf = -1;
              continue;
            }
            double t1 = (-p.half[i] - o[i]) / d[i], t2 = (p.half[i] - o[i]) / d[i];
            if (t1 > t2) std::swap(t1, t2);
            if (t1 > tn) tn = t1, axis = i;
            tf = std::min(tf, t2);
          }
          if (tn > tf || axis < 0) continue;
          tHit = tn;
          normal = Eigen::Vector3d::Zero();
          normal[axis] = d[axis] > 0 ? -1 : 1;
          break;
        }
        case Kind::Cylinder: {
          const double A = d.x() * d.x() + d.y() * d.y(), B = o.x() * d.x() + o.y() * d.y(),
                       C = o.x() * o.x() + o.y() * o.y() - r * r;
          const double disc = B * B - A * C;
          if (A > 1e-18 && disc >= 0) {
            const double ts = (-B - std::sqrt(disc)) / A;
            const double z = o.z() + ts * d.z();
            if (std::abs(z) <= p.half.z()) {
              tHit = ts;
              normal = Eigen::Vector3d(o.x() + ts * d.x(), o.y() + ts * d.y(), 0) / r;
              break;
            }
          }
          // Caps: the one facing the camera.
          if (std::abs(d.z()) > 1e-12 && std::abs(o.z()) > p.half.z()) {
            const double zc = o.z() > 0 ? p.half.z() : -p.half.z();
            const double tc = (zc - o.z()) / d.z();
            const Eigen::Vector3d q = o + tc * d;
            if (q.x() * q.x() + q.y() * q.y() <= r * r) {
              tHit = tc;
              normal = Eigen::Vector3d(0, 0, o.z() > 0 ? 1 : -1);
            }
          }
          break;
        }
        case Kind::Net: {
          if (std::abs(d.z()) < 1e-12) continue;
          const double tn = -o.z() / d.z();
          const Eigen::Vector3d q = o + tn * d;
          if (std::abs(q.x()) > p.half.x() || std::abs(q.y()) > p.half.y()) continue;
          // Strands of a 6 cm mesh, at least about a pixel thick so that far nets do not vanish.
          constexpr double cell = 0.06;
          const double strand = std::max(0.006, 0.8 * tn / fx);
          const double mx = (q.x() + p.half.x()) / cell, my = (q.y() + p.half.y()) / cell;
          // mx, my >= 0 inside the rectangle: truncation is floor.
          const double ex = (mx - static_cast<int>(mx)) * cell, ey = (my - static_cast<int>(my)) * cell;
          if (ex > strand && ey > strand) continue;
          tHit = tn;
          normal = Eigen::Vector3d(0, 0, 1);
          break;
        }
      }
      if (tHit <= 0) continue;
      const std::size_t idx = static_cast<std::size_t>(v) * t.width + u;
      if (tHit >= t.depth[idx]) continue;
      t.depth[idx] = static_cast<float>(tHit);
      double y = p.y, cu = p.u, cv = p.v;
      double light = 0.9;
      if (p.material != Material::Net) light = shade(p.rotation * normal);
      if (p.material == Material::Ball) {
        const Eigen::Vector3d n = p.print * (p.rotation * normal);
        double best = -1;
        for (const auto& dir : patchDirections())
          best = std::max(best, n.dot(dir));
        // Patches of about 19 degrees' radius: roughly the black share of the real print.
        if (best > 0.946) y = 28, cu = 128, cv = 128;
      }
      const int Y = static_cast<int>(y * light + 0.5);
      const int C = static_cast<int>(128.5 + ((u & 1) ? cv - 128 : cu - 128) * light);
      t.pixels[idx] = static_cast<std::uint16_t>(std::clamp(Y, 0, 255) | std::clamp(C, 0, 255) << 8);
    }
  }
}

// Noise bytes t (scaled by s / 256) onto n image bytes: in fixed blocks so that the compiler's cheapest
// vectoriser takes the loop.
void addNoise(std::uint8_t* __restrict d, const std::int8_t* __restrict t, std::size_t n, int s) {
  std::size_t i = 0;
  if (s < 256) {
    // |t s + 128| < 2^15: 16-bit lanes, twice as many per vector.
    const std::int16_t s16 = static_cast<std::int16_t>(s);
    for (; i + 32 <= n; i += 32) {
      for (int j = 0; j < 32; ++j) {
        const std::int16_t q =
            static_cast<std::int16_t>(static_cast<std::int16_t>(t[i + j] * s16 + 128) >> 8);
        const std::int16_t x = static_cast<std::int16_t>(d[i + j] + q);
        d[i + j] = static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
      }
    }
  }
  for (; i < n; ++i) {
    const int x = d[i] + ((t[i] * s + 128) >> 8);
    d[i] = static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
  }
}

void robotPrimitives(const RenderRobot& robot, std::vector<Primitive>& out) {
  const Rgb jersey = jerseyRgb(robot.jersey);
  const double legLength = std::max(0.05, robot.torsoHeight - 0.085 - 0.04);
  auto add = [&](Kind kind, const Rgb& colour, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
    Primitive p = colouredPrimitive(kind, colour.r, colour.g, colour.b);
    p.rotation = robot.torsoToField.linear();
    p.centre = robot.torsoToField * centre;
    p.half = half;
    out.push_back(p);
  };
  const Rgb shell{222, 222, 224}, joint{140, 140, 146}, dark{45, 45, 50};
  // Torso (under the jersey), hips, legs, feet, arms and head, in the torso frame.
  add(Kind::Box, jersey, {-0.01, 0, 0.04}, {0.05, 0.07, 0.1});
  add(Kind::Box, joint, {-0.005, 0, -0.07}, {0.04, 0.06, 0.025});
  for (int s : {-1, 1}) {
    add(Kind::Box, shell, {0.0, s * 0.05, -0.085 - legLength / 2}, {0.04, 0.035, legLength / 2});
    add(Kind::Box, joint, {0.008, s * 0.05, -0.085 - legLength / 2}, {0.04, 0.036, 0.02});  // knee
    add(Kind::Box, shell, {0.02, s * 0.05, -robot.torsoHeight + 0.02}, {0.08, 0.045, 0.02});
    add(Kind::Box, shell, {0.0, s * 0.11, 0.02}, {0.03, 0.03, 0.1});
    add(Kind::Box, joint, {0.0, s * 0.105, 0.11}, {0.035, 0.035, 0.035});  // shoulder
  }
  add(Kind::Sphere, shell, {0, 0, 0.1265 + 0.055}, {0.065, 0, 0});
  add(Kind::Box, dark, {0.045, 0, 0.1265 + 0.06}, {0.025, 0.05, 0.02});  // the face's dark band
}

}  // namespace

void CameraRenderer::render(const RenderScene& scene, const vision::CameraModel& camera,
                            const ImagingSettings& imaging, std::vector<std::uint8_t>& yuyv) const {
  const Impl& im = *impl_;
  const auto& k = camera.intrinsics();
  if (!k.valid())
    throw std::invalid_argument("CameraRenderer::render: invalid camera intrinsics (" +
                                std::to_string(k.width) + "x" + std::to_string(k.height) + ", fx " +
                                std::to_string(k.fx) + ", fy " + std::to_string(k.fy) + ")");
  if (k.width % 2 != 0)
    throw std::invalid_argument("CameraRenderer::render: YUYV needs an even image width, got " +
                                std::to_string(k.width));
  if (static_cast<long long>(k.width) * k.height > 64ll * 1024 * 1024)
    throw std::invalid_argument("CameraRenderer::render: image too large");
  if (!(std::isfinite(imaging.exposure) && imaging.exposure > 0 && imaging.exposure <= 20))
    throw std::invalid_argument("CameraRenderer::render: exposure must be in (0, 20]");
  if (!(imaging.colourTemperature >= 1000 && imaging.colourTemperature <= 40000))
    throw std::invalid_argument("CameraRenderer::render: colour temperature must be in [1000, 40000] K");
  if (!(imaging.noiseSigma >= 0 && imaging.noiseSigma <= 100))
    throw std::invalid_argument("CameraRenderer::render: noise sigma must be in [0, 100]");
  if (!(imaging.blur >= 0 && imaging.blur <= 1))
    throw std::invalid_argument("CameraRenderer::render: blur must be in [0, 1]");
  if (!camera.cameraToGround().matrix().allFinite())
    throw std::invalid_argument("CameraRenderer::render: camera pose is not finite");
  for (std::size_t i = 0; i < scene.balls.size(); ++i)
    if (!scene.balls[i].centre.allFinite() || !scene.balls[i].orientation.allFinite() ||
        !(scene.balls[i].radius > 0 && scene.balls[i].radius < 10))
      throw std::invalid_argument("CameraRenderer::render: ball " + std::to_string(i) +
                                  " has a non-finite pose or a radius outside (0, 10) m");
  for (std::size_t i = 0; i < scene.robots.size(); ++i)
    if (!scene.robots[i].torsoToField.matrix().allFinite() ||
        !(scene.robots[i].torsoHeight > 0 && scene.robots[i].torsoHeight < 5))
      throw std::invalid_argument("CameraRenderer::render: robot " + std::to_string(i) +
                                  " has a non-finite pose or a torso height outside (0, 5) m");

  const int W = k.width, H = k.height;
  yuyv.resize(static_cast<std::size_t>(W) * H * 2);
  std::uint16_t* pix = reinterpret_cast<std::uint16_t*>(yuyv.data());
  const RayBasis rb = rayBasis(camera);
  const Eigen::Vector3f o = rb.origin.cast<float>();
  const Eigen::Vector3f ra = rb.a.cast<float>(), rbv = rb.b.cast<float>(), rc = rb.c.cast<float>();

  // Ground: image -> texel coordinates of level 0 through the inverse homography, numerator and
  // denominator linear along a row.
  Eigen::Matrix3d S;
  S << 1 / Impl::texelSize, 0, im.halfCarpetLength / Impl::texelSize, 0, 1 / Impl::texelSize,
      im.halfCarpetWidth / Impl::texelSize, 0, 0, 1;
  const bool aboveGround = rb.origin.z() > 1e-6;
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  double detG = 0;
  if (aboveGround) {
    G = S * camera.groundToImage().inverse();
    // Pixel centres by integer index.
    G.col(2) += 0.5 * (G.col(0) + G.col(1));
    detG = std::abs(G.determinant());
  }
  const float g00 = static_cast<float>(G(0, 0)), g10 = static_cast<float>(G(1, 0)),
              g20 = static_cast<float>(G(2, 0));
  const float det = static_cast<float>(detG);
  const float tw0 = static_cast<float>(im.mips[0].width), th0 = static_cast<float>(im.mips[0].height);
  const int lastX = im.mips[0].width - 2, lastY = im.mips[0].height - 2;
  // The carpet's far edge is some metres away; beyond 1 km a ray counts as parallel to the ground.
  const double minW = 1.0 / 1000.0;

  auto bgSpan = [&](int v, int ua, int ub) {
    if (ua >= ub) return;
    std::uint16_t* row = pix + static_cast<std::size_t>(v) * W;
    const Eigen::Vector3f rowStart = rc + static_cast<float>(v) * rbv;
    auto at = [&](int u) { return im.background(o, rowStart + (static_cast<float>(u) + 0.5f) * ra); };
    auto put = [&](int u, Texel t) {
      if (u >= ua && u < ub) row[u] = static_cast<std::uint16_t>(t);
      if (u + 1 < ub) row[u + 1] = static_cast<std::uint16_t>(t >> 16);
    };
    // One colour per pixel pair, from the pair's centre; the hall is large and plain, so a pair between
    // two pairs of the same colour takes that colour without a look of its own.
    int u = ua & ~1;
    Texel left = at(u);
    put(u, left);
    for (; u + 4 < ub; u += 4) {
      const Texel right = at(u + 4);
      put(u + 2, left == right ? left : at(u + 2));
      put(u + 4, right);
      left = right;
    }
    for (u += 2; u < ub; u += 2)
      put(u, at(u));
  };

  for (int v = 0; v < H; ++v) {
    std::uint16_t* row = pix + static_cast<std::size_t>(v) * W;
    int ua = 0, ub = 0;  // the ground's span on this row
    double n0 = 0, n1 = 0, w0 = 0;
    if (aboveGround) {
      n0 = G(0, 1) * v + G(0, 2), n1 = G(1, 1) * v + G(1, 2), w0 = G(2, 1) * v + G(2, 2);
      // w(u) = w0 + u g20 > minW
      if (std::abs(G(2, 0)) < 1e-15) {
        if (w0 > minW) ua = 0, ub = W;
      } else {
        const double uc = (minW - w0) / G(2, 0);
        if (G(2, 0) > 0) {
          ua = static_cast<int>(std::clamp(std::floor(uc) + 1, 0.0, static_cast<double>(W)));
          ub = W;
        } else {
          ua = 0;
          ub = static_cast<int>(std::clamp(std::ceil(uc), 0.0, static_cast<double>(W)));
        }
      }
    }
    bgSpan(v, 0, ua);
    const float fn0 = static_cast<float>(n0), fn1 = static_cast<float>(n1), fw0 = static_cast<float>(w0);
    for (int u = ua; u < ub; ++u) {
      const float fu = static_cast<float>(u);
      const float w = fw0 + fu * g20;
      const float inv = 1.0f / w;
      const float tx = (fn0 + fu * g00) * inv, ty = (fn1 + fu * g10) * inv;
      if (tx >= 0 && ty >= 0 && tx < tw0 && ty < th0) {
        // Footprint of the pixel in texels^2 picks the mip level.
        const float area = det * inv * inv * inv;
        if (area < 0.06f) {
          // Strongly magnified (near the camera, over 4 pixels a texel): bilinear, so that line edges
          // and the grain do not show texel steps.
          const float sx = std::max(tx - 0.5f, 0.0f), sy = std::max(ty - 0.5f, 0.0f);
          const int ix = std::min(static_cast<int>(sx), lastX), iy = std::min(static_cast<int>(sy), lastY);
          const int wx = std::min(static_cast<int>((sx - static_cast<float>(ix)) * 256.0f), 256);
          const int wy = std::min(static_cast<int>((sy - static_cast<float>(iy)) * 256.0f), 256);
          const auto& m = im.mips[0];
          const int top = m.at(ix, iy) * (256 - wx) + m.at(ix + 1, iy) * wx;
          const int bottom = m.at(ix, iy + 1) * (256 - wx) + m.at(ix + 1, iy + 1) * wx;
          row[u] = halfOf(im.carpetPalette[(top * (256 - wy) + bottom * wy + 32768) >> 16], u);
          continue;
        }
        const int L = area < 2.25f ? 0 : area < 9.0f ? 1 : area < 36.0f ? 2 : area < 144.0f ? 3 : 4;
        const int ix = static_cast<int>(tx) >> L, iy = static_cast<int>(ty) >> L;
        row[u] = halfOf(im.carpetPalette[im.mips[L].at(ix, iy)], u);
      } else {
        const double gx = tx * Impl::texelSize - im.halfCarpetLength,
                     gy = ty * Impl::texelSize - im.halfCarpetWidth;
        if (std::abs(gx) < im.hallX && std::abs(gy) < im.hallY) {
          row[u] = halfOf(im.hallFloor(gx, gy), u);
        } else {
          bgSpan(v, u, u + 1);
        }
      }
    }
    bgSpan(v, ub, W);
  }

  // Objects, depth-tested among themselves; every object is nearer than the ground or hall behind it.
  std::vector<Primitive> prims = im.goals;
  for (const RenderBall& ball : scene.balls) {
    Primitive p = colouredPrimitive(Kind::Sphere, 242, 242, 242);
    p.material = Material::Ball;
    p.centre = ball.centre;
    p.half = Eigen::Vector3d(ball.radius, 0, 0);
    p.print = ball.orientation.transpose();
    prims.push_back(p);
  }
  for (const RenderRobot& robot : scene.robots)
    robotPrimitives(robot, prims);
  std::vector<ScreenBox> boxes;
  std::vector<std::size_t> visible;
  boxes.reserve(prims.size());
  std::vector<int> spanStart(H, W), spanEnd(H, 0);  // per row, the columns any object may cover
  for (std::size_t i = 0; i < prims.size(); ++i) {
    ScreenBox b;
    if (!screenBounds(prims[i], camera, b.u0, b.u1, b.v0, b.v1)) continue;
    boxes.push_back(b);
    visible.push_back(i);
    for (int v = b.v0; v < b.v1; ++v)
      spanStart[v] = std::min(spanStart[v], b.u0), spanEnd[v] = std::max(spanEnd[v], b.u1);
  }
  if (!visible.empty()) {
    // Only the rows' spans that objects may cover are initialised (and so touched at all).
    auto depth = std::make_unique_for_overwrite<float[]>(static_cast<std::size_t>(W) * H);
    for (int v = 0; v < H; ++v)
      if (spanStart[v] < spanEnd[v])
        std::fill(depth.get() + static_cast<std::size_t>(v) * W + spanStart[v],
                  depth.get() + static_cast<std::size_t>(v) * W + spanEnd[v],
                  std::numeric_limits<float>::infinity());
    Target target{pix, depth.get(), W, H};
    for (std::size_t j = 0; j < visible.size(); ++j)
      drawPrimitive(prims[visible[j]], boxes[j], camera, rb, target);
  }

  // Imaging: optics blur, then the light's gain and colour against the white balance, then noise.
  std::uint8_t* bytes = yuyv.data();
  const std::size_t rowBytes = static_cast<std::size_t>(W) * 2;
  if (imaging.blur > 0) {
    const int wb = static_cast<int>(std::lround(imaging.blur * 64)), wc = 256 - 2 * wb;
    std::vector<std::uint8_t> tmp(yuyv.size());
    for (int v = 0; v < H; ++v) {
      const std::uint8_t* s = bytes + v * rowBytes;
      std::uint8_t* d = tmp.data() + v * rowBytes;
      const int n = static_cast<int>(rowBytes);
      for (int i = 0; i < n; ++i) {
        const int step = (i & 1) ? 4 : 2;  // the same channel's neighbours
        const int l = i - step >= 0 ? i - step : i, r = i + step < n ? i + step : i;
        d[i] = static_cast<std::uint8_t>((wb * (s[l] + s[r]) + wc * s[i] + 128) >> 8);
      }
    }
    for (int v = 0; v < H; ++v) {
      const std::uint8_t* up = tmp.data() + (v > 0 ? v - 1 : v) * rowBytes;
      const std::uint8_t* mid = tmp.data() + v * rowBytes;
      const std::uint8_t* dn = tmp.data() + (v + 1 < H ? v + 1 : v) * rowBytes;
      std::uint8_t* d = bytes + v * rowBytes;
      for (std::size_t i = 0; i < rowBytes; ++i)
        d[i] = static_cast<std::uint8_t>((wb * (up[i] + dn[i]) + wc * mid[i] + 128) >> 8);
    }
  }

  if (imaging.exposure != 1.0 || imaging.colourTemperature != 5000.0) {
    // The light's RGB against the 5000 K white balance (a fit of the black body's colour), at equal
    // luminance, times the exposure; applied in YUV as T diag(gain) T^-1 through per-frame tables.
    auto blackBody = [](double kelvin) {
      const double t = kelvin / 100.0;
      const double r = t <= 66 ? 255.0 : 329.698727446 * std::pow(t - 60, -0.1332047592);
      const double g = t <= 66 ? 99.4708025861 * std::log(t) - 161.1195681661
                               : 288.1221695283 * std::pow(t - 60, -0.0755148492);
      const double b = t >= 66 ? 255.0 : t <= 19 ? 1.0 : 138.5177312231 * std::log(t - 10) - 305.0447927307;
      return Eigen::Vector3d(std::max(r, 1.0), std::max(g, 1.0), std::max(b, 1.0));
    };
    Eigen::Vector3d gain = blackBody(imaging.colourTemperature).cwiseQuotient(blackBody(5000.0));
    gain /= 0.299 * gain.x() + 0.587 * gain.y() + 0.114 * gain.z();
    gain *= imaging.exposure;
    Eigen::Matrix3d T;
    T << 0.299, 0.587, 0.114, -0.168736, -0.331264, 0.5, 0.5, -0.418688, -0.081312;
    const Eigen::Matrix3d M = T * gain.asDiagonal() * T.inverse();
    // tab[out][in][value], 16.16 fixed point; chroma inputs are centred, outputs get their 128 back.
    std::array<std::array<std::array<int, 256>, 3>, 3> tab;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        for (int x = 0; x < 256; ++x) {
          const double in = c == 0 ? x : x - 128.0;
          tab[r][c][x] =
              static_cast<int>(std::lround((M(r, c) * in + (c == 0 && r > 0 ? 128.0 : 0.0)) * 65536.0));
        }
    auto clamp8 = [](int x) { return static_cast<std::uint8_t>(std::clamp((x + 32768) >> 16, 0, 255)); };
    const std::size_t pairs = yuyv.size() / 4;
    for (std::size_t i = 0; i < pairs; ++i) {
      std::uint8_t* q = bytes + 4 * i;
      const int y0 = q[0], cu = q[1], y1 = q[2], cv = q[3];
      const int chromaY = tab[0][1][cu] + tab[0][2][cv];
      const int ym = (y0 + y1 + 1) >> 1;
      q[0] = clamp8(tab[0][0][y0] + chromaY);
      q[2] = clamp8(tab[0][0][y1] + chromaY);
      q[1] = clamp8(tab[1][0][ym] + tab[1][1][cu] + tab[1][2][cv]);
      q[3] = clamp8(tab[2][0][ym] + tab[2][1][cu] + tab[2][2][cv]);
    }
  }

  if (imaging.noiseSigma > 0) {
    const int s = static_cast<int>(std::lround(imaging.noiseSigma * 16.0));
    const std::int8_t* table = im.noise.data();
    const std::size_t span = Impl::noiseSize;
    for (int v = 0; v < H; ++v) {
      std::uint8_t* d = bytes + v * rowBytes;
      std::size_t done = 0;
      int chunk = 0;
      while (done < rowBytes) {
        const std::uint64_t h = splitmix(imaging.seed * 0x9E3779B97F4A7C15ull + splitmix(v * 131 + chunk));
        const std::size_t n = std::min(rowBytes - done, span / 2);
        const std::size_t off = (h % (span - n)) & ~std::size_t{1};
        addNoise(d + done, table + off, n, s);
        done += n;
        ++chunk;
      }
    }
  }
}

}  // namespace splkit

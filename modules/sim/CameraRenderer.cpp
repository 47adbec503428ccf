#include "modules/sim/CameraRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "framework/Random.h"
#include "modules/sim/ImagingEffects.h"
#include "modules/sim/RenderLooks.h"
#include "perception/vision/Yuyv.h"

namespace splkit {

namespace {

// Texels and the hall's colour codes: RenderLooks.h.
using render::HallCode, render::kSeam, render::kLamp, render::kCeiling, render::kSkirting, render::kBeam,
    render::kWall, render::kPanels, render::packRgb, render::Texel;

inline std::uint16_t halfOf(Texel t, int u) {
  return static_cast<std::uint16_t>(t >> (16 * (u & 1)));
}

// floor() for the hall's coordinates without a libm call on baseline x86-64, clamped so that far-off
// hits of grazing rays, infinities and NaN (from branches computed but not taken) stay convertible.
inline int floorClamped(float x) {
  x = x > -1e6f ? (x < 1e6f ? x : 1e6f) : -1e6f;
  const int i = static_cast<int>(x);
  return i - (static_cast<float>(i) > x);
}

// Deterministic value in [0, 1) from integer coordinates.
inline double hash01(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
  return static_cast<double>(splitmix64(a * 0x1F1F1F1Full ^ splitmix64(b * 0x2545F491ull ^ splitmix64(c))) >>
                             11) *
         (1.0 / 9007199254740992.0);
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

// The ground along one image row: texel coordinates of level 0 are (n0 + u g00, n1 + u g10) / w with
// w = w0 + u g20, exact per pixel (the homography's numerators and denominator are linear along a row).
struct GroundRow {
  float n0, n1, w0, g00, g10, g20;
};

// Mip level of a pixel from its footprint in level-0 texels^2 (det / w^3); -1: strongly magnified (near
// the camera, over 4 pixels a texel), drawn bilinear so that line edges and the grain show no texel steps.
constexpr std::array<float, 5> kLevelAreas = {0.06f, 2.25f, 9.0f, 36.0f, 144.0f};
inline int levelOfArea(float area) {
  int L = -1;
  for (float a : kLevelAreas)
    L += area >= a;
  return L;
}

// The columns u of a row whose ground point lies in the rectangle [x0, x1) x [y0, y1) of texel
// coordinates: an interval, since each edge of the rectangle is a half-line in u where w > 0. Columns
// within a pixel of its ends are neither surely in nor surely out, and go through the exact per-pixel
// path.

struct Columns {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool empty = false;
  bool surelyIn(int u) const { return !empty && u >= lo + 1 && u <= hi - 1; }
  bool surelyOut(int u) const { return empty || u <= lo - 1 || u >= hi + 1; }
};

Columns columnsInside(const GroundRow& g, double x0, double x1, double y0, double y1) {
  Columns c;
  auto need = [&](double a, double b) {  // a + b u >= 0
    if (std::abs(b) < 1e-12) {
      c.empty |= a < 0;
    } else if (b > 0) {
      c.lo = std::max(c.lo, -a / b);
    } else {
      c.hi = std::min(c.hi, -a / b);
    }
  };
  need(g.n0 - x0 * g.w0, g.g00 - x0 * g.g20);
  need(x1 * g.w0 - g.n0, x1 * g.g20 - g.g00);
  need(g.n1 - y0 * g.w0, g.g10 - y0 * g.g20);
  need(y1 * g.w0 - g.n1, y1 * g.g20 - g.g10);
  c.empty |= !(c.lo < c.hi);
  return c;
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
  // Level 0 again, each entry the 2x2 texels from it rightwards and down ([x, y] | [x+1, y] << 8 |
  // [x, y+1] << 16 | [x+1, y+1] << 24), in its tiles: a bilinear lookup is one read.
  std::vector<std::uint32_t> quads;
  render::CarpetColours carpetColours;
  render::CarpetPalette carpetPalette{};
  double halfCarpetLength = 0, halfCarpetWidth = 0;

  // The hall: floor beyond the carpet, four walls, a ceiling.
  float hallX = 0, hallY = 0, hallHeight = 4.0f;
  render::HallLook hallBase;  // colours by HallCode, panel tops
  static constexpr int panelsPerWall = render::kPanelsPerWall;
  static constexpr float panelWidth = 0.9f;

  std::vector<Primitive> goals;

  // Unit Gaussian noise, 16 per sigma on Y bytes (even) and 8 on chroma bytes (odd).
  static constexpr int noiseSize = 1 << 17;
  std::vector<std::int8_t> noise;

  explicit Impl(const FieldDescription& f);
  void buildTexture();
  // buildTexture's stages: the lines' coverage per texel, the texels' luminance, the mip levels from
  // it, the chroma palette, and the 2x2 quads of level 0.
  std::vector<std::uint8_t> lineCoverage(int W, int H) const;
  std::vector<float> carpetLuminance(const std::vector<std::uint8_t>& cover, int W, int H, int gy,
                                     double lineY) const;
  void buildMips(std::vector<float> Y, int W, int H);
  void buildPalette(int gy, int gu, int gv, double lineY);
  // The palettes one frame draws with: the carpet's and the hall's own, or recoloured ones.
  struct Looks {
    const Texel* carpet;
    const Texel* hallColours;
    const float* panelTops;
  };
  void buildQuads();
  void buildHall();
  void buildGoals();
  void buildNoise();

  // Per-row scratch of backgroundSpan, by pixel pair.
  struct HallScratch {
    HallScratch(int width, const Looks& l)
        : looks(l),
          at(static_cast<std::size_t>(width) / 2 + 2),
          heights(at.size()),
          codes(at.size()),
          sampled(at.size()),
          pending(at.size()) {}
    Looks looks;
    std::vector<float> at, heights;
    std::vector<std::int32_t> codes, sampled, pending;
  };
  // The hall's colour codes of the rays through the row's points u = at[i].
  void hallCodes(const Eigen::Vector3f& o, const Eigen::Vector3f& rowStart, const Eigen::Vector3f& ra,
                 const float* at, int n, std::int32_t* codes, float* heights, const float* panelTops) const;
  enum class Flat { Floor, Ceiling, Either };  // which of the two a row's rays can meet
  template <Flat F>
  void hallCodesOf(const Eigen::Vector3f& o, const Eigen::Vector3f& rowStart, const Eigen::Vector3f& ra,
                   const float* at, int n, std::int32_t* codes, float* heights, const float* panelTops) const;
  void backgroundSpan(const Eigen::Vector3f& o, const Eigen::Vector3f& rowStart, const Eigen::Vector3f& ra,
                      int ua, int ub, std::uint16_t* row, HallScratch& scratch) const;
  void hallFloorSpan(const GroundRow& g, int u0, int u1, std::uint16_t* row, std::int32_t* codes,
                     const Texel* colours) const;
  void nearestSpan(int L, const GroundRow& g, int u0, int u1, std::uint16_t* row, std::int32_t* idx,
                   const Texel* palette) const;
  void bilinearSpan(const GroundRow& g, int u0, int u1, std::uint16_t* row, std::int32_t* idx,
                    const Texel* palette) const;
  void carpetSpan(const GroundRow& g, float det, int ca, int cb, std::uint16_t* row, std::int32_t* scratch,
                  const Texel* palette) const;

  // render's stages. What the ground pass reads on every row: the camera's rays (ray(u, v) = rc + u ra
  // + v rbv from o), and image -> texel coordinates of level 0 (G, numerators and denominator linear
  // along a row).
  struct GroundFrame {
    // The carpet's far edge is some metres away; beyond 1 km a ray counts as parallel to the ground.
    static constexpr double minW = 1.0 / 1000.0;
    int W = 0, H = 0;
    Eigen::Vector3f o, ra, rbv, rc;
    bool aboveGround = false;
    Eigen::Matrix3d G;
    float g00 = 0, g10 = 0, g20 = 0, det = 0;
    float tw0 = 0, th0 = 0;                                 // level 0's size in texels
    double hallX0 = 0, hallX1 = 0, hallY0 = 0, hallY1 = 0;  // the hall's floor in texel coordinates
    Looks looks{};
  };
  // One image row being drawn, with the scratch of its spans.
  struct GroundRowOut {
    std::uint16_t* row;
    Eigen::Vector3f rowStart;
    std::int32_t* scratch;
    HallScratch& hall;
  };
  GroundFrame groundFrame(const vision::CameraModel& camera, const RayBasis& rb) const;
  // The ground, the hall and the background behind the objects, row by row.
  void drawGround(const GroundFrame& f, std::uint16_t* pix) const;
  void drawGroundRow(const GroundFrame& f, int v, GroundRowOut& out) const;
  void groundRuns(const GroundFrame& f, const GroundRow& g, int ua, int ub, GroundRowOut& out) const;
  void groundPixel(const GroundFrame& f, const GroundRow& g, int u, GroundRowOut& out) const;
  std::vector<Primitive> scenePrimitives(const RenderScene& scene) const;
  void drawObjects(const RenderScene& scene, const vision::CameraModel& camera, const RayBasis& rb,
                   std::uint16_t* pix, int W, int H) const;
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
  const std::vector<std::uint8_t> cover = lineCoverage(W, H);
  // Colours: carpet green with a mild grain and mowing stripes across the field, lines white.
  int gy, gu, gv;
  vision::bgrToYuv(58, 138, 62, gy, gu, gv);
  constexpr double lineY = 232;
  buildMips(carpetLuminance(cover, W, H, gy, lineY), W, H);
  buildPalette(gy, gu, gv, lineY);
  buildQuads();
}

std::vector<std::uint8_t> CameraRenderer::Impl::lineCoverage(int W, int H) const {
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
  return cover;
}

std::vector<float> CameraRenderer::Impl::carpetLuminance(const std::vector<std::uint8_t>& cover, int W, int H,
                                                         int gy, double lineY) const {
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
  return Y;
}

void CameraRenderer::Impl::buildPalette(int gy, int gu, int gv, double lineY) {
  carpetColours = render::CarpetColours{gy, gu, gv, lineY};
  carpetPalette = render::carpetPalette(carpetColours, ImagingSettings{});
}

void CameraRenderer::Impl::buildMips(std::vector<float> Y, int W, int H) {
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

void CameraRenderer::Impl::buildQuads() {
  const Level& m0 = mips[0];
  quads.assign(m0.texels.size(), 0);
  const int paddedW = m0.tilesX * 8, paddedH = static_cast<int>(m0.texels.size() / 64) / m0.tilesX * 8;
  for (int iy = 0; iy < paddedH; ++iy)
    for (int ix = 0; ix < paddedW; ++ix) {
      const int x1 = std::min(ix + 1, paddedW - 1), y1 = std::min(iy + 1, paddedH - 1);
      quads[m0.index(ix, iy)] =
          static_cast<std::uint32_t>(m0.at(ix, iy)) | static_cast<std::uint32_t>(m0.at(x1, iy)) << 8 |
          static_cast<std::uint32_t>(m0.at(ix, y1)) << 16 | static_cast<std::uint32_t>(m0.at(x1, y1)) << 24;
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
  std::vector<Texel>& hallColours = hallBase.colours;
  std::vector<float>& wallPanelTops = hallBase.panelTops;
  hallColours.assign(render::kHallColours, 0);
  hallColours[kSeam] = packRgb(80, 72, 64);
  hallColours[kLamp] = packRgb(252, 250, 240);
  hallColours[kCeiling] = packRgb(196, 196, 190);
  hallColours[kSkirting] = packRgb(50, 50, 52);
  hallColours[kBeam] = packRgb(150, 150, 148);
  hallColours[kWall] = packRgb(198, 188, 166);
  for (int i = 0; i < 64; ++i) {
    const int o = static_cast<int>(hash01(i, 9, 9) * 14.0);
    hallColours[i] = packRgb(120 + o, 106 + o, 90 + o);
  }
  wallPanelTops.resize(4 * panelsPerWall);
  for (int i = 0; i < 4 * panelsPerWall; ++i) {
    const Rgb& c = palette[static_cast<int>(hash01(i, 7, 7) * paletteSize) % paletteSize];
    hallColours[kPanels + i] = packRgb(c.r, c.g, c.b);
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
        (static_cast<double>((state = splitmix64(state)) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
    const double u2 = static_cast<double>((state = splitmix64(state)) >> 11) * (1.0 / 9007199254740992.0);
    const double m = std::sqrt(-2.0 * std::log(u1));
    const double n0 = m * std::cos(2 * M_PI * u2), n1 = m * std::sin(2 * M_PI * u2);
    noise[i] = static_cast<std::int8_t>(std::clamp(std::lround(16.0 * n0), -127l, 127l));
    noise[i + 1] = static_cast<std::int8_t>(std::clamp(std::lround(8.0 * n1), -127l, 127l));
  }
}

// The hall's floor in 1 m tiles of slightly different shades, with darker seams: the colour code at
// (x, y), branch-free so that span loops vectorise.
inline int hallFloorCode(float x, float y) {
  const int ix = floorClamped(x), iy = floorClamped(y);
  const bool seam = (x - static_cast<float>(ix) < 0.02f) | (y - static_cast<float>(iy) < 0.02f);
  return seam ? kSeam : (ix * 7 + iy * 13 + 4096) & 63;
}

void CameraRenderer::Impl::hallFloorSpan(const GroundRow& g, int u0, int u1, std::uint16_t* row,
                                         std::int32_t* __restrict codes, const Texel* hallColours) const {
  const int n = u1 - u0;
  const float s = static_cast<float>(texelSize), ox = static_cast<float>(-halfCarpetLength),
              oy = static_cast<float>(-halfCarpetWidth);
  for (int i = 0; i < n; ++i) {
    const float fu = static_cast<float>(u0 + i);
    const float inv = 1.0f / (g.w0 + fu * g.g20);
    codes[i] = hallFloorCode((g.n0 + fu * g.g00) * inv * s + ox, (g.n1 + fu * g.g10) * inv * s + oy);
  }
  for (int i = 0; i < n; ++i)
    row[u0 + i] = halfOf(hallColours[static_cast<std::size_t>(codes[i])], u0 + i);
}

void CameraRenderer::Impl::hallCodes(const Eigen::Vector3f& o, const Eigen::Vector3f& rowStart,
                                     const Eigen::Vector3f& ra, const float* at, int n, std::int32_t* codes,
                                     float* heights, const float* panelTops) const {
  if (n <= 0) return;
  // The rays' z is linear along the row: when it has one sign over the samples, only the floor or only
  // the ceiling can be met, and the loop for that case leaves the other out.
  const float z0 = rowStart.z() + at[0] * ra.z(), z1 = rowStart.z() + at[n - 1] * ra.z();
  if (z0 < 0 && z1 < 0) return hallCodesOf<Flat::Floor>(o, rowStart, ra, at, n, codes, heights, panelTops);
  if (z0 > 0 && z1 > 0) return hallCodesOf<Flat::Ceiling>(o, rowStart, ra, at, n, codes, heights, panelTops);
  hallCodesOf<Flat::Either>(o, rowStart, ra, at, n, codes, heights, panelTops);
}

template <CameraRenderer::Impl::Flat F>
void CameraRenderer::Impl::hallCodesOf(const Eigen::Vector3f& o, const Eigen::Vector3f& rowStart,
                                       const Eigen::Vector3f& ra, const float* __restrict at, int n,
                                       std::int32_t* __restrict codes, float* __restrict heights,
                                       const float* __restrict wallPanelTops) const {
  constexpr float inf = std::numeric_limits<float>::infinity(), eps = 1e-9f;
  const float ox = o.x(), oy = o.y(), oz = o.z();
  const float hx = hallX, hy = hallY, hz = hallHeight, perPanel = 1.0f / panelWidth;
  // Every branch is computed and one selected (so the compiler vectorises the loop); values of the
  // branches not taken may be infinite, hence the clamped conversions.
  for (int i = 0; i < n; ++i) {
    const float fu = at[i];
    const float dx = rowStart.x() + fu * ra.x(), dy = rowStart.y() + fu * ra.y(),
                dz = rowStart.z() + fu * ra.z();
    const float tx = std::abs(dx) > eps ? ((dx > 0 ? hx : -hx) - ox) / (std::abs(dx) > eps ? dx : 1.0f) : inf;
    const float ty = std::abs(dy) > eps ? ((dy > 0 ? hy : -hy) - oy) / (std::abs(dy) > eps ? dy : 1.0f) : inf;
    const float tz =
        std::abs(dz) > eps ? ((dz > 0 ? hz : 0.0f) - oz) / (std::abs(dz) > eps ? dz : 1.0f) : inf;
    // Floor or ceiling (rows of lamps on a light grey ceiling).
    const float x = ox + tz * dx, y = oy + tz * dy;
    int flat;
    if constexpr (F == Flat::Floor) {
      flat = hallFloorCode(x, y);
    } else {
      const float fx = x * 0.4f - static_cast<float>(floorClamped(x * 0.4f)),
                  fy = y * 0.5f - static_cast<float>(floorClamped(y * 0.5f));
      const int ceiling = ((fx < 0.3f) & (fy < 0.5f)) ? kLamp : kCeiling;
      if constexpr (F == Flat::Ceiling) {
        flat = ceiling;
      } else {
        flat = dz < 0 ? hallFloorCode(x, y) : ceiling;
      }
    }
    // A wall: skirting, panels of clutter standing on the floor, the wall above them, beams under the roof.
    const bool alongX = tx <= ty;
    const float t = alongX ? tx : ty;
    const int wall = alongX ? (dx > 0 ? 0 : 1) : (dy > 0 ? 2 : 3);
    const float along = alongX ? oy + t * dy : ox + t * dx, z = oz + t * dz;
    const float sp = along * perPanel;
    const int ip = floorClamped(sp);
    const int panel = std::min(std::max(ip + panelsPerWall / 2, 0), panelsPerWall - 1);
    const int pending = 256 + wall * panelsPerWall + panel + (sp - static_cast<float>(ip) > 0.04f ? 512 : 0) +
                        (z > 3.2f ? 1024 : 0);
    const int onWall = z < 0.12f ? kSkirting : pending;
    codes[i] = ((tz <= tx) & (tz <= ty)) ? flat : onWall;
    heights[i] = z;
  }
  // Panels reach heights of their own.
  for (int i = 0; i < n; ++i) {
    const int c = codes[i];
    if (c < 256) continue;
    const int panel = c & 255;
    codes[i] = (c & 512) && heights[i] < wallPanelTops[static_cast<std::size_t>(panel)] ? kPanels + panel
               : (c & 1024)                                                             ? kBeam
                                                                                        : kWall;
  }
}

void CameraRenderer::Impl::backgroundSpan(const Eigen::Vector3f& o, const Eigen::Vector3f& rowStart,
                                          const Eigen::Vector3f& ra, int ua, int ub, std::uint16_t* row,
                                          HallScratch& s) const {
  if (ua >= ub) return;
  // One colour per pixel pair, from the ray through the pair's centre: the hall is large and plain, so
  // every other pair is looked at, and a pair between two of the same colour takes that colour.
  const int p0 = ua & ~1, n = (ub - p0 + 1) / 2;
  auto centre = [p0](int i) { return static_cast<float>(p0 + 2 * i) + 0.5f; };
  int m = 0;
  for (int i = 0; i < n; i += 2)
    s.at[m++] = centre(i);
  if ((n - 1) % 2 != 0) s.at[m++] = centre(n - 1);
  hallCodes(o, rowStart, ra, s.at.data(), m, s.sampled.data(), s.heights.data(), s.looks.panelTops);
  for (int i = 0, j = 0; i < n; i += 2, ++j)
    s.codes[static_cast<std::size_t>(i)] = s.sampled[static_cast<std::size_t>(j)];
  if ((n - 1) % 2 != 0) s.codes[static_cast<std::size_t>(n - 1)] = s.sampled[static_cast<std::size_t>(m - 1)];
  int k = 0;
  for (int i = 1; i < n; i += 2) {
    if (i + 1 < n && s.codes[static_cast<std::size_t>(i - 1)] == s.codes[static_cast<std::size_t>(i + 1)]) {
      s.codes[static_cast<std::size_t>(i)] = s.codes[static_cast<std::size_t>(i - 1)];
    } else if (i + 1 < n) {
      s.pending[static_cast<std::size_t>(k)] = i;
      s.at[static_cast<std::size_t>(k++)] = centre(i);
    }
  }
  hallCodes(o, rowStart, ra, s.at.data(), k, s.sampled.data(), s.heights.data(), s.looks.panelTops);
  for (int j = 0; j < k; ++j)
    s.codes[static_cast<std::size_t>(s.pending[static_cast<std::size_t>(j)])] =
        s.sampled[static_cast<std::size_t>(j)];
  for (int i = 0; i < n; ++i) {
    const Texel colour = s.looks.hallColours[static_cast<std::size_t>(s.codes[static_cast<std::size_t>(i)])];
    const int u = p0 + 2 * i;
    if (u >= ua) row[u] = static_cast<std::uint16_t>(colour);
    if (u + 1 < ub) row[u + 1] = static_cast<std::uint16_t>(colour >> 16);
  }
}

// Carpet pixels [u0, u1) of a row at mip level L >= 0, nearest texel. The coordinates of the whole span
// come first, in a loop the compiler vectorises (the division included); the texel reads follow. The
// caller has made sure the span lies on the carpet; the clamps only keep rounding at its edges inside.
void CameraRenderer::Impl::nearestSpan(int L, const GroundRow& g, int u0, int u1, std::uint16_t* row,
                                       std::int32_t* __restrict idx, const Texel* palette) const {
  const auto& m = mips[static_cast<std::size_t>(L)];
  const int maxX = mips[0].width - 1, maxY = mips[0].height - 1, tilesX = m.tilesX;
  const int n = u1 - u0;
  for (int i = 0; i < n; ++i) {
    const float fu = static_cast<float>(u0 + i);
    const float inv = 1.0f / (g.w0 + fu * g.g20);
    const int ix = std::min(std::max(static_cast<int>((g.n0 + fu * g.g00) * inv), 0), maxX) >> L;
    const int iy = std::min(std::max(static_cast<int>((g.n1 + fu * g.g10) * inv), 0), maxY) >> L;
    idx[i] = (((iy >> 3) * tilesX + (ix >> 3)) << 6) + ((iy & 7) << 3) + (ix & 7);
  }
  const std::uint8_t* tex = m.texels.data();
  for (int i = 0; i < n; ++i)
    row[u0 + i] = halfOf(palette[tex[idx[i]]], u0 + i);
}

// Carpet pixels [u0, u1) of a row seen close up: bilinear between the four nearest level-0 texels, in
// passes as above (coordinates and weights vectorised, then the reads). `idx` holds 3 (u1 - u0) entries.
void CameraRenderer::Impl::bilinearSpan(const GroundRow& g, int u0, int u1, std::uint16_t* row,
                                        std::int32_t* __restrict idx, const Texel* palette) const {
  const auto& m = mips[0];
  const int lastX = m.width - 2, lastY = m.height - 2, tilesX = m.tilesX;
  const int n = u1 - u0;
  std::int32_t* __restrict wxy = idx + n;  // wx | wy << 16, then the blended Y
  for (int i = 0; i < n; ++i) {
    const float fu = static_cast<float>(u0 + i);
    const float inv = 1.0f / (g.w0 + fu * g.g20);
    const float sx = std::max((g.n0 + fu * g.g00) * inv - 0.5f, 0.0f);
    const float sy = std::max((g.n1 + fu * g.g10) * inv - 0.5f, 0.0f);
    const int ix = std::min(static_cast<int>(sx), lastX), iy = std::min(static_cast<int>(sy), lastY);
    const int wx = std::min(static_cast<int>((sx - static_cast<float>(ix)) * 256.0f), 256);
    const int wy = std::min(static_cast<int>((sy - static_cast<float>(iy)) * 256.0f), 256);
    idx[i] = (((iy >> 3) * tilesX + (ix >> 3)) << 6) + ((iy & 7) << 3) + (ix & 7);
    wxy[i] = wx | wy << 16;
  }
  // The reads alone, then the blend (vectorised again), then the colours.
  const std::uint32_t* q = quads.data();
  std::uint32_t* __restrict t = reinterpret_cast<std::uint32_t*>(idx + 2 * n);
  for (int i = 0; i < n; ++i)
    t[i] = q[idx[i]];
  for (int i = 0; i < n; ++i) {
    const int wx = wxy[i] & 0xffff, wy = wxy[i] >> 16;
    const int top = static_cast<int>(t[i] & 255) * (256 - wx) + static_cast<int>((t[i] >> 8) & 255) * wx;
    const int bottom = static_cast<int>((t[i] >> 16) & 255) * (256 - wx) + static_cast<int>(t[i] >> 24) * wx;
    wxy[i] = (top * (256 - wy) + bottom * wy + 32768) >> 16;
  }
  for (int i = 0; i < n; ++i)
    row[u0 + i] = halfOf(palette[static_cast<std::size_t>(wxy[i])], u0 + i);
}

// Carpet pixels [ca, cb) of a row by runs of one mip level: the footprint det / w^3 is monotonic along
// the row, so each level's threshold is crossed at most once, where w reaches cbrt(det / area).
void CameraRenderer::Impl::carpetSpan(const GroundRow& g, float det, int ca, int cb, std::uint16_t* row,
                                      std::int32_t* scratch, const Texel* palette) const {
  if (ca >= cb) return;
  // Unused entries stay at cb, so the whole array sorts (and no loop bound depends on n).
  std::array<int, kLevelAreas.size() + 2> cuts;
  cuts.fill(cb);
  std::size_t n = 0;
  cuts[n++] = ca;
  if (std::abs(g.g20) > 1e-12f) {
    for (float a : kLevelAreas) {
      const double u = (std::cbrt(static_cast<double>(det) / a) - g.w0) / g.g20;
      if (u > ca && u < cb) cuts[n++] = static_cast<int>(std::ceil(u));
    }
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const int u0 = cuts[i], u1 = cuts[i + 1];
    if (u0 >= u1) continue;
    const float w = g.w0 + static_cast<float>((u0 + u1) / 2) * g.g20;
    const int L = levelOfArea(det / (w * w * w));
    if (L < 0) {
      bilinearSpan(g, u0, u1, row, scratch, palette);
    } else {
      nearestSpan(L, g, u0, u1, row, scratch, palette);
    }
  }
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

// Where the ray o + t d (primitive frame) first meets the primitive: t > 0 and the normal there, or
// false. In float: the rays are a few metres long and a depth is a pixel's.
template <Kind K>
inline bool hit(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& half,
                float strandPerT, float& tHit, Eigen::Vector3f& normal) {
  const float r = half.x();
  if constexpr (K == Kind::Sphere) {
    const float A = d.squaredNorm(), B = o.dot(d), C = o.squaredNorm() - r * r;
    const float disc = B * B - A * C;
    if (disc < 0) return false;
    tHit = (-B - std::sqrt(disc)) / A;
    normal = (o + tHit * d) / r;
  } else if constexpr (K == Kind::Box) {
    float tn = -1e30f, tf = 1e30f;
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(d[i]) < 1e-12f) {
        if (std::abs(o[i]) > half[i]) return false;
        continue;
      }
      float t1 = (-half[i] - o[i]) / d[i], t2 = (half[i] - o[i]) / d[i];
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > tn) tn = t1, axis = i;
      tf = std::min(tf, t2);
    }
    if (tn > tf || axis < 0) return false;
    tHit = tn;
    normal = Eigen::Vector3f::Zero();
    normal[axis] = d[axis] > 0 ? -1.0f : 1.0f;
  } else if constexpr (K == Kind::Cylinder) {
    const float A = d.x() * d.x() + d.y() * d.y(), B = o.x() * d.x() + o.y() * d.y(),
                C = o.x() * o.x() + o.y() * o.y() - r * r;
    const float disc = B * B - A * C;
    if (A > 1e-18f && disc >= 0) {
      const float ts = (-B - std::sqrt(disc)) / A;
      const float z = o.z() + ts * d.z();
      if (std::abs(z) <= half.z()) {
        tHit = ts;
        normal = Eigen::Vector3f(o.x() + ts * d.x(), o.y() + ts * d.y(), 0) / r;
        return tHit > 0;
      }
    }
    // Caps: the one facing the camera.
    if (!(std::abs(d.z()) > 1e-12f && std::abs(o.z()) > half.z())) return false;
    const float zc = o.z() > 0 ? half.z() : -half.z();
    const float tc = (zc - o.z()) / d.z();
    const Eigen::Vector3f q = o + tc * d;
    if (q.x() * q.x() + q.y() * q.y() > r * r) return false;
    tHit = tc;
    normal = Eigen::Vector3f(0, 0, o.z() > 0 ? 1.0f : -1.0f);
  } else {
    if (std::abs(d.z()) < 1e-12f) return false;
    const float tn = -o.z() / d.z();
    const Eigen::Vector3f q = o + tn * d;
    if (std::abs(q.x()) > half.x() || std::abs(q.y()) > half.y()) return false;
    // Strands of a 6 cm mesh, at least about a pixel thick so that far nets do not vanish.
    constexpr float cell = 0.06f;
    const float strand = std::max(0.006f, strandPerT * tn);
    const float mx = (q.x() + half.x()) / cell, my = (q.y() + half.y()) / cell;
    // mx, my >= 0 inside the rectangle: truncation is floor.
    const float ex = (mx - static_cast<float>(static_cast<int>(mx))) * cell,
                ey = (my - static_cast<float>(static_cast<int>(my))) * cell;
    if (ex > strand && ey > strand) return false;
    tHit = tn;
    normal = Eigen::Vector3f(0, 0, 1);
  }
  return tHit > 0;
}

template <Kind K>
void drawKind(const Primitive& p, const ScreenBox& box, const vision::CameraModel& camera, const RayBasis& rb,
              Target& t) {
  const Eigen::Matrix3d toLocal = p.rotation.transpose();
  const Eigen::Vector3f o = (toLocal * (rb.origin - p.centre)).cast<float>();
  const Eigen::Vector3f a = (toLocal * rb.a).cast<float>(), b = (toLocal * rb.b).cast<float>(),
                        c = (toLocal * rb.c).cast<float>();
  const Eigen::Vector3f half = p.half.cast<float>();
  const float strandPerT = static_cast<float>(0.8 / camera.intrinsics().fx);
  // Shading of an object's surface: mostly the hall's diffuse light from everywhere above (so that faces
  // turned towards any camera keep their colour), a main light from almost overhead, and a little less
  // light underneath. The light, up and the ball's patch directions are taken to the primitive's frame.
  const Eigen::Vector3f light = (toLocal * Eigen::Vector3d(0.1, 0.1, 1.0).normalized()).cast<float>();
  const Eigen::Vector3f up = toLocal.col(2).cast<float>();
  std::array<Eigen::Vector3f, 12> patches;
  if (p.material == Material::Ball) {
    const Eigen::Matrix3d printToLocal = (p.print * p.rotation).transpose();
    for (std::size_t i = 0; i < patches.size(); ++i)
      patches[i] = (printToLocal * patchDirections()[i]).cast<float>();
  }
  const float baseY = static_cast<float>(p.y), baseU = static_cast<float>(p.u - 128),
              baseV = static_cast<float>(p.v - 128);
  for (int v = box.v0; v < box.v1; ++v) {
    const Eigen::Vector3f rowStart = c + static_cast<float>(v) * b;
    for (int u = box.u0; u < box.u1; ++u) {
      const Eigen::Vector3f d = rowStart + static_cast<float>(u) * a;
      float tHit;
      Eigen::Vector3f normal;  // local frame
      if (!hit<K>(o, d, half, strandPerT, tHit, normal)) continue;
      const std::size_t idx = static_cast<std::size_t>(v) * t.width + u;
      if (tHit >= t.depth[idx]) continue;
      t.depth[idx] = tHit;
      float y = baseY, cu = baseU, cv = baseV;
      float lit = 0.9f;
      if (p.material != Material::Net)
        lit = 0.74f + 0.26f * std::max(0.0f, normal.dot(light)) + 0.08f * normal.dot(up);
      if (p.material == Material::Ball) {
        float best = -1;
        for (const Eigen::Vector3f& dir : patches)
          best = std::max(best, normal.dot(dir));
        // Patches of about 19 degrees' radius: roughly the black share of the real print.
        if (best > 0.946f) y = 28, cu = 0, cv = 0;
      }
      const int Y = static_cast<int>(y * lit + 0.5f);
      const int C = static_cast<int>(128.5f + ((u & 1) ? cv : cu) * lit);
      t.pixels[idx] = static_cast<std::uint16_t>(std::clamp(Y, 0, 255) | std::clamp(C, 0, 255) << 8);
    }
  }
}

void drawPrimitive(const Primitive& p, const ScreenBox& box, const vision::CameraModel& camera,
                   const RayBasis& rb, Target& t) {
  switch (p.kind) {
    case Kind::Sphere:
      return drawKind<Kind::Sphere>(p, box, camera, rb, t);
    case Kind::Box:
      return drawKind<Kind::Box>(p, box, camera, rb, t);
    case Kind::Cylinder:
      return drawKind<Kind::Cylinder>(p, box, camera, rb, t);
    case Kind::Net:
      return drawKind<Kind::Net>(p, box, camera, rb, t);
  }
}

// One YUYV row blurred across: each byte with the same channel's neighbours, 2 bytes away for Y and 4 for
// U and V, weighted wb, wc, wb (/ 256). Inside the row by pixel pairs (Y0 U Y1 V), unrolled so that the
// compiler vectorises it; the first and last pair clamp at the row's ends.
void blurRow(const std::uint8_t* __restrict s, std::uint8_t* __restrict d, int n, int wb, int wc) {
  auto mix = [=](int l, int i, int r) {
    return static_cast<std::uint8_t>((wb * (s[l] + s[r]) + wc * s[i] + 128) >> 8);
  };
  auto edge = [&](int i) {
    const int step = (i & 1) ? 4 : 2;
    d[i] = mix(i - step >= 0 ? i - step : i, i, i + step < n ? i + step : i);
  };
  const int pairs = n / 4;
  for (int i = 0; i < std::min(4, n); ++i)
    edge(i);
  for (int p = 1; p + 1 < pairs; ++p) {
    const int i = 4 * p;
    d[i] = mix(i - 2, i, i + 2);
    d[i + 1] = mix(i - 3, i + 1, i + 5);
    d[i + 2] = mix(i, i + 2, i + 4);
    d[i + 3] = mix(i - 1, i + 3, i + 7);
  }
  for (int i = std::max(4, 4 * (pairs - 1)); i < n; ++i)
    edge(i);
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

namespace {

void validateRender(const RenderScene& scene, const vision::CameraModel& camera,
                    const ImagingSettings& imaging) {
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
  render::validateImaging(imaging);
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
}

// Optics blur: across each row into a copy, then down the columns back into the image.
void blurImage(std::uint8_t* bytes, std::size_t size, int H, std::size_t rowBytes, double blur) {
  const int wb = static_cast<int>(std::lround(blur * 64)), wc = 256 - 2 * wb;
  std::vector<std::uint8_t> tmp(size);
  for (int v = 0; v < H; ++v)
    blurRow(bytes + v * rowBytes, tmp.data() + v * rowBytes, static_cast<int>(rowBytes), wb, wc);
  for (int v = 0; v < H; ++v) {
    const std::uint8_t* up = tmp.data() + (v > 0 ? v - 1 : v) * rowBytes;
    const std::uint8_t* mid = tmp.data() + v * rowBytes;
    const std::uint8_t* dn = tmp.data() + (v + 1 < H ? v + 1 : v) * rowBytes;
    std::uint8_t* d = bytes + v * rowBytes;
    for (std::size_t i = 0; i < rowBytes; ++i)
      d[i] = static_cast<std::uint8_t>((wb * (up[i] + dn[i]) + wc * mid[i] + 128) >> 8);
  }
}

// The light's RGB against the 5000 K white balance (a fit of the black body's colour), at equal
// luminance, times the exposure; applied in YUV as T diag(gain) T^-1.
Eigen::Matrix3d lightInYuv(const ImagingSettings& imaging) {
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
  // The camera's white-balance error on top (not renormalised: a wrong gain changes the level too).
  gain.x() *= imaging.whiteBalanceRed;
  gain.z() *= imaging.whiteBalanceBlue;
  Eigen::Matrix3d T;
  T << 0.299, 0.587, 0.114, -0.168736, -0.331264, 0.5, 0.5, -0.418688, -0.081312;
  return T * gain.asDiagonal() * T.inverse();
}

// The light's matrix M onto the image, in float over pixel pairs (Y0 U Y1 V), a loop the compiler
// vectorises; chroma is centred on 128.
void applyLight(std::uint8_t* bytes, std::size_t size, const Eigen::Matrix3d& M) {
  const float m00 = static_cast<float>(M(0, 0)), m01 = static_cast<float>(M(0, 1)),
              m02 = static_cast<float>(M(0, 2)), m10 = static_cast<float>(M(1, 0)),
              m11 = static_cast<float>(M(1, 1)), m12 = static_cast<float>(M(1, 2)),
              m20 = static_cast<float>(M(2, 0)), m21 = static_cast<float>(M(2, 1)),
              m22 = static_cast<float>(M(2, 2));
  auto byte = [](float x) { return static_cast<std::uint8_t>(std::min(std::max(x + 0.5f, 0.0f), 255.0f)); };
  const std::size_t pairs = size / 4;
  for (std::size_t i = 0; i < pairs; ++i) {
    const float y0 = bytes[4 * i], cu = static_cast<float>(bytes[4 * i + 1]) - 128.0f, y1 = bytes[4 * i + 2],
                cv = static_cast<float>(bytes[4 * i + 3]) - 128.0f;
    const float chromaY = m01 * cu + m02 * cv, ym = 0.5f * (y0 + y1);
    bytes[4 * i] = byte(m00 * y0 + chromaY);
    bytes[4 * i + 1] = byte(m10 * ym + m11 * cu + m12 * cv + 128.0f);
    bytes[4 * i + 2] = byte(m00 * y1 + chromaY);
    bytes[4 * i + 3] = byte(m20 * ym + m21 * cu + m22 * cv + 128.0f);
  }
}

// Sensor noise: each row in chunks from the noise table (span entries) at offsets hashed from the seed,
// the row and the chunk.
void addImageNoise(std::uint8_t* bytes, int H, std::size_t rowBytes, const ImagingSettings& imaging,
                   const std::int8_t* table, std::size_t span) {
  const int s = static_cast<int>(std::lround(imaging.noiseSigma * 16.0));
  for (int v = 0; v < H; ++v) {
    std::uint8_t* d = bytes + v * rowBytes;
    std::size_t done = 0;
    int chunk = 0;
    while (done < rowBytes) {
      const std::uint64_t h = splitmix64(streamSeed(imaging.seed, splitmix64(v * 131 + chunk)));
      const std::size_t n = std::min(rowBytes - done, span / 2);
      const std::size_t off = (h % (span - n)) & ~std::size_t{1};
      addNoise(d + done, table + off, n, s);
      done += n;
      ++chunk;
    }
  }
}

}  // namespace

CameraRenderer::Impl::GroundFrame CameraRenderer::Impl::groundFrame(const vision::CameraModel& camera,
                                                                    const RayBasis& rb) const {
  GroundFrame f;
  f.W = camera.intrinsics().width, f.H = camera.intrinsics().height;
  f.o = rb.origin.cast<float>();
  f.ra = rb.a.cast<float>(), f.rbv = rb.b.cast<float>(), f.rc = rb.c.cast<float>();
  // Ground: image -> texel coordinates of level 0 through the inverse homography, numerator and
  // denominator linear along a row.
  Eigen::Matrix3d S;
  S << 1 / texelSize, 0, halfCarpetLength / texelSize, 0, 1 / texelSize, halfCarpetWidth / texelSize, 0, 0, 1;
  f.aboveGround = rb.origin.z() > 1e-6;
  f.G = Eigen::Matrix3d::Zero();
  double detG = 0;
  if (f.aboveGround) {
    f.G = S * camera.groundToImage().inverse();
    // Pixel centres by integer index.
    f.G.col(2) += 0.5 * (f.G.col(0) + f.G.col(1));
    detG = std::abs(f.G.determinant());
  }
  f.g00 = static_cast<float>(f.G(0, 0)), f.g10 = static_cast<float>(f.G(1, 0)),
  f.g20 = static_cast<float>(f.G(2, 0));
  f.det = static_cast<float>(detG);
  f.tw0 = static_cast<float>(mips[0].width), f.th0 = static_cast<float>(mips[0].height);
  // The hall's floor as a rectangle of texel coordinates around the carpet.
  f.hallX0 = (halfCarpetLength - hallX) / texelSize, f.hallX1 = (halfCarpetLength + hallX) / texelSize,
  f.hallY0 = (halfCarpetWidth - hallY) / texelSize, f.hallY1 = (halfCarpetWidth + hallY) / texelSize;
  return f;
}

void CameraRenderer::Impl::drawGround(const GroundFrame& f, std::uint16_t* pix) const {
  std::vector<std::int32_t> scratch(static_cast<std::size_t>(f.W) * 3);  // per-row texel indices and weights
  HallScratch hallScratch(f.W, f.looks);
  for (int v = 0; v < f.H; ++v) {
    GroundRowOut out{pix + static_cast<std::size_t>(v) * f.W, f.rc + static_cast<float>(v) * f.rbv,
                     scratch.data(), hallScratch};
    drawGroundRow(f, v, out);
  }
}

void CameraRenderer::Impl::drawGroundRow(const GroundFrame& f, int v, GroundRowOut& out) const {
  const int W = f.W;
  const Eigen::Matrix3d& G = f.G;
  int ua = 0, ub = 0;  // the ground's span on this row
  double n0 = 0, n1 = 0, w0 = 0;
  if (f.aboveGround) {
    n0 = G(0, 1) * v + G(0, 2), n1 = G(1, 1) * v + G(1, 2), w0 = G(2, 1) * v + G(2, 2);
    // w(u) = w0 + u g20 > minW
    if (std::abs(G(2, 0)) < 1e-15) {
      if (w0 > GroundFrame::minW) ua = 0, ub = W;
    } else {
      const double uc = (GroundFrame::minW - w0) / G(2, 0);
      if (G(2, 0) > 0) {
        ua = static_cast<int>(std::clamp(std::floor(uc) + 1, 0.0, static_cast<double>(W)));
        ub = W;
      } else {
        ua = 0;
        ub = static_cast<int>(std::clamp(std::ceil(uc), 0.0, static_cast<double>(W)));
      }
    }
  }
  backgroundSpan(f.o, out.rowStart, f.ra, 0, ua, out.row, out.hall);
  backgroundSpan(f.o, out.rowStart, f.ra, ub, W, out.row, out.hall);
  if (ua >= ub) return;
  const GroundRow g{
      static_cast<float>(n0), static_cast<float>(n1), static_cast<float>(w0), f.g00, f.g10, f.g20};
  groundRuns(f, g, ua, ub, out);
}

void CameraRenderer::Impl::groundRuns(const GroundFrame& f, const GroundRow& g, int ua, int ub,
                                      GroundRowOut& out) const {
  // The row in runs: the carpet, the hall's floor around it, the hall's walls beyond (rays that meet a
  // wall before the ground), and the exact path at the ends of the first two.
  const Columns carpet = columnsInside(g, 0, f.tw0, 0, f.th0),
                hall = columnsInside(g, f.hallX0, f.hallX1, f.hallY0, f.hallY1);
  std::array<int, 10> cuts;
  cuts.fill(ub);
  std::size_t n = 0;
  auto cut = [&](double u) {
    cuts[n++] = static_cast<int>(std::clamp(u, static_cast<double>(ua), static_cast<double>(ub)));
  };
  cut(ua);
  cut(ub);
  for (const Columns* c : {&carpet, &hall}) {
    if (c->empty) continue;
    cut(std::ceil(c->lo + 1)), cut(std::floor(c->hi - 1) + 1), cut(std::floor(c->lo - 1) + 1),
        cut(std::ceil(c->hi + 1));
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const int u0 = cuts[i], u1 = cuts[i + 1];
    if (u0 >= u1) continue;
    if (carpet.surelyIn(u0)) {
      carpetSpan(g, f.det, u0, u1, out.row, out.scratch, f.looks.carpet);
    } else if (hall.surelyIn(u0) && carpet.surelyOut(u0)) {
      hallFloorSpan(g, u0, u1, out.row, out.scratch, f.looks.hallColours);
    } else if (hall.surelyOut(u0)) {
      backgroundSpan(f.o, out.rowStart, f.ra, u0, u1, out.row, out.hall);
    } else {
      for (int u = u0; u < u1; ++u)
        groundPixel(f, g, u, out);
    }
  }
}

// The exact path, pixel by pixel, where the carpet or the hall's floor ends.
void CameraRenderer::Impl::groundPixel(const GroundFrame& f, const GroundRow& g, int u,
                                       GroundRowOut& out) const {
  const float fu = static_cast<float>(u);
  const float inv = 1.0f / (g.w0 + fu * f.g20);
  const float tx = (g.n0 + fu * f.g00) * inv, ty = (g.n1 + fu * f.g10) * inv;
  if (tx >= 0 && ty >= 0 && tx < f.tw0 && ty < f.th0) {
    const int L = levelOfArea(f.det * inv * inv * inv);
    if (L < 0) {
      bilinearSpan(g, u, u + 1, out.row, out.scratch, f.looks.carpet);
    } else {
      nearestSpan(L, g, u, u + 1, out.row, out.scratch, f.looks.carpet);
    }
  } else if (tx > f.hallX0 && ty > f.hallY0 && tx < f.hallX1 && ty < f.hallY1) {
    hallFloorSpan(g, u, u + 1, out.row, out.scratch, f.looks.hallColours);
  } else {
    backgroundSpan(f.o, out.rowStart, f.ra, u, u + 1, out.row, out.hall);
  }
}

std::vector<Primitive> CameraRenderer::Impl::scenePrimitives(const RenderScene& scene) const {
  std::vector<Primitive> prims = goals;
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
  return prims;
}

void CameraRenderer::Impl::drawObjects(const RenderScene& scene, const vision::CameraModel& camera,
                                       const RayBasis& rb, std::uint16_t* pix, int W, int H) const {
  // Objects, depth-tested among themselves; every object is nearer than the ground or hall behind it.
  const std::vector<Primitive> prims = scenePrimitives(scene);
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
  if (visible.empty()) return;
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

void CameraRenderer::render(const RenderScene& scene, const vision::CameraModel& camera,
                            const ImagingSettings& imaging, std::vector<std::uint8_t>& yuyv) const {
  const Impl& im = *impl_;
  validateRender(scene, camera, imaging);
  const int W = camera.intrinsics().width, H = camera.intrinsics().height;
  yuyv.resize(static_cast<std::size_t>(W) * H * 2);
  std::uint16_t* pix = reinterpret_cast<std::uint16_t*>(yuyv.data());
  const RayBasis rb = rayBasis(camera);
  Impl::GroundFrame frame = im.groundFrame(camera, rb);
  // The carpet's and the hall's palettes: the renderer's own unless the settings recolour them.
  render::CarpetPalette carpet;
  render::HallLook hallLook;
  frame.looks = {im.carpetPalette.data(), im.hallBase.colours.data(), im.hallBase.panelTops.data()};
  if (!render::carpetIsDefault(imaging)) {
    carpet = render::carpetPalette(im.carpetColours, imaging);
    frame.looks.carpet = carpet.data();
  }
  if (imaging.background != RenderBackground::Hall) {
    hallLook = render::hallLook(im.hallBase, imaging.background, imaging.lookSeed);
    frame.looks.hallColours = hallLook.colours.data(), frame.looks.panelTops = hallLook.panelTops.data();
  }
  im.drawGround(frame, pix);
  im.drawObjects(scene, camera, rb, pix, W, H);

  // Imaging: the scene's uneven light, optics blur, motion blur, then the light's gain and colour
  // against the white balance, then noise. Each is skipped at its default (the original bytes).
  std::uint8_t* bytes = yuyv.data();
  const std::size_t rowBytes = static_cast<std::size_t>(W) * 2;
  if (render::hasUnevenLight(imaging)) render::applyUnevenLight(bytes, W, H, imaging);
  if (imaging.blur > 0) blurImage(bytes, yuyv.size(), H, rowBytes, imaging.blur);
  if (imaging.blurSigma > 0) render::gaussianBlur(bytes, W, H, imaging.blurSigma);
  if (imaging.motionBlurLength > 0)
    render::motionBlur(bytes, W, H, imaging.motionBlurLength, imaging.motionBlurAngle);
  if (imaging.exposure != 1.0 || imaging.colourTemperature != 5000.0 || imaging.whiteBalanceRed != 1.0 ||
      imaging.whiteBalanceBlue != 1.0)
    applyLight(bytes, yuyv.size(), lightInYuv(imaging));
  if (imaging.noiseSigma > 0) addImageNoise(bytes, H, rowBytes, imaging, im.noise.data(), Impl::noiseSize);
}

}  // namespace splkit

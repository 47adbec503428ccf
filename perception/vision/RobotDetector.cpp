#include "perception/vision/RobotDetector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "perception/vision/BallDetector.h"

namespace splkit::vision {

namespace {

// One sampled column's tallest non-green stretch standing on the field.
struct ColumnHit {
  int u;
  int bottom;  // lowest non-green row of the stretch
  int top;     // highest row, clipped to a little above a NAO's height there
  double expectedHeight, expectedWidth;
  int samples, white, coloured;
};

// Jersey colours as they look under the renderer's and a real hall's light: chroma relative to
// brightness, which a change of exposure leaves alone. (GameController colours; white, black and gray
// have no chroma and are told apart by brightness.)
struct JerseyRef {
  JerseyColour colour;
  double cu, cv;
};

std::array<JerseyRef, 7> jerseyRefs() {
  const struct {
    JerseyColour c;
    int r, g, b;
  } rgb[] = {{JerseyColour::Blue, 25, 60, 190},    {JerseyColour::Red, 200, 30, 35},
             {JerseyColour::Yellow, 235, 205, 25}, {JerseyColour::Green, 20, 140, 50},
             {JerseyColour::Orange, 245, 115, 20}, {JerseyColour::Purple, 115, 40, 160},
             {JerseyColour::Brown, 110, 68, 38}};
  std::array<JerseyRef, 7> out{};
  for (int i = 0; i < 7; ++i) {
    int y, u, v;
    bgrToYuv(rgb[i].b, rgb[i].g, rgb[i].r, y, u, v);
    out[i] = {rgb[i].c, (u - 128.0) / std::max(y, 20), (v - 128.0) / std::max(y, 20)};
  }
  return out;
}

// What the column scans and the grouping read.
struct RobotScan {
  const YuyvView& image;
  const CameraModel& camera;
  const FieldColour& colour;
  const RobotParameters& params;
  const std::array<JerseyRef, 7>& refs;
  const BodyMask* bodyMask;  // may be null
  int W, H;
  int cs;  // column spacing: a NAO 4 m away is ~5 columns wide
  int vs;  // row step
  double focal;
};

// A non-green stretch of a column measured upwards from its bottom row.
struct Stretch {
  int top, samples = 0, white = 0, coloured = 0;
};

// Up from `v` to `stopAt` (not below 0): the stretch's top and what it holds, bridging single green
// samples; `v` is left where the scan stopped.
Stretch measureStretch(const RobotScan& s, int u, int& v, int stopAt) {
  Stretch st{v};
  int gap = 0;
  for (; v >= stopAt; v -= s.vs) {
    const YuyvPixel p = s.image.pixel(u, v);
    if (s.colour.isGreen(p.y, p.u, p.v)) {
      if (++gap > 1) break;
      continue;
    }
    gap = 0;
    st.top = v;
    ++st.samples;
    if (s.colour.isWhite(p.y, p.u, p.v)) {
      ++st.white;
    } else {
      ++st.coloured;  // jersey, joints, the face: what a white line or goal post lacks
    }
  }
  return st;
}

// The nearest stretch in column u tall enough for a NAO standing there, or reaching the boundary (at row
// `limit`; then it goes on above it).
std::optional<ColumnHit> scanColumn(const RobotScan& s, int u, double limit) {
  const YuyvView& image = s.image;
  const FieldColour& colour = s.colour;
  const int vs = s.vs;
  // Bottom-up from above the own body: non-green stretches, bridging single green samples (noise; more
  // would join a line just below the feet).
  int v = s.bodyMask ? std::min(s.H, s.bodyMask->firstMaskedRow(u)) - 1 : s.H - 1;
  while (v >= 0) {
    while (v >= 0) {
      const YuyvPixel p = image.pixel(u, v);
      if (!colour.isGreen(p.y, p.u, p.v)) break;
      v -= vs;
    }
    if (v < 0 || v < limit + 2) break;  // the stretch must stand on the field, below the boundary
    const int bottom = v;
    const auto g = s.camera.pixelToGround({u + 0.5, bottom + 1.0}, 0.0, s.params.maxDistance);
    if (!g) break;
    const auto topPx = s.camera.pointToPixel({g->x(), g->y(), s.params.robotHeight});
    if (!topPx) break;
    const double hExp = bottom + 1.0 - topPx->y();
    const double dist = (*g - s.camera.position().head<2>()).norm();
    const double wExp = s.focal * s.params.robotWidth / std::max(dist, 0.1);
    const int stopAt = std::max(0, static_cast<int>(bottom - 1.1 * hExp));
    const Stretch st = measureStretch(s, u, v, stopAt);
    const double length = bottom - st.top + 1;
    if (hExp > 4 && (length >= 0.45 * hExp || (st.top <= limit + vs && length >= 0.2 * hExp))) {
      return ColumnHit{u, bottom, st.top, hExp, wExp, st.samples, st.white, st.coloured};
    }
    // Too short (a line, the ball): go on above it.
    while (v >= 0 && !colour.isGreen(image.pixel(u, v).y, image.pixel(u, v).u, image.pixel(u, v).v))
      v -= vs;
  }
  return std::nullopt;
}

// Jersey: the dominant saturated colour between 0.30 and 0.45 m above the ground at g, in columns
// u0..u1 (width wide).
void classifyJersey(const RobotScan& s, const Eigen::Vector2d& g, int u0, int u1, double width,
                    RobotPercept& r) {
  const auto& refs = s.refs;
  const YuyvView& image = s.image;
  const FieldColour& colour = s.colour;
  const auto lowPx = s.camera.pointToPixel({g.x(), g.y(), 0.30});
  const auto highPx = s.camera.pointToPixel({g.x(), g.y(), 0.45});
  std::array<int, 7> votes{};
  int saturated = 0, dark = 0, total = 0;
  if (lowPx && highPx) {
    const int va = std::clamp(static_cast<int>(highPx->y()), 0, s.H - 1);
    const int vb = std::clamp(static_cast<int>(lowPx->y()), 0, s.H - 1);
    const int ua = std::clamp(static_cast<int>(u0 + 0.2 * width), 0, s.W - 1);
    const int ub = std::clamp(static_cast<int>(u1 - 0.2 * width), 0, s.W - 1);
    const int step = std::max(1, (vb - va) / 12);
    for (int v = va; v <= vb; v += step) {
      for (int u = ua; u <= ub; u += std::max(1, (ub - ua) / 12)) {
        const YuyvPixel p = image.pixel(u, v);
        if (colour.isGreen(p.y, p.u, p.v)) continue;
        ++total;
        const double du = p.u - 128.0, dv = p.v - 128.0;
        if (std::abs(du) + std::abs(dv) >= 30) {
          ++saturated;
          const double fu = du / std::max(p.y, 20), fv = dv / std::max(p.y, 20);
          int best = 0;
          double bestD = 1e9;
          for (int c = 0; c < 7; ++c) {
            const double d = (fu - refs[c].cu) * (fu - refs[c].cu) + (fv - refs[c].cv) * (fv - refs[c].cv);
            if (d < bestD) bestD = d, best = c;
          }
          ++votes[best];
        } else if (p.y <= std::max(colour.blackY, colour.yMean / 2)) {
          ++dark;
        }
      }
    }
  }
  const int winner = static_cast<int>(std::max_element(votes.begin(), votes.end()) - votes.begin());
  if (total > 0 && saturated >= 0.25 * total && votes[winner] >= 0.6 * saturated) {
    r.jersey = refs[winner].colour;
  } else if (total > 0 && dark >= 0.4 * total) {
    r.jersey = JerseyColour::Black;
  }
}

// The robot standing in the group of column hits [i, j), if its size fits a NAO's there.
std::optional<RobotPercept> robotFromGroup(const RobotScan& s, const std::vector<ColumnHit>& hits,
                                           std::size_t i, std::size_t j) {
  const int cs = s.cs;
  int top = s.H, samples = 0, white = 0, coloured = 0;
  for (std::size_t q = i; q < j; ++q) {
    top = std::min(top, hits[q].top);
    samples += hits[q].samples, white += hits[q].white, coloured += hits[q].coloured;
  }
  // The foot row: the lowest bottom among the columns that span most of the group's height (legs and
  // body, not an arm or a line touching a foot).
  int longest = 0;
  for (std::size_t q = i; q < j; ++q)
    longest = std::max(longest, hits[q].bottom - hits[q].top);
  int foot = 0;
  for (std::size_t q = i; q < j; ++q) {
    if (hits[q].bottom - hits[q].top >= 0.7 * longest) foot = std::max(foot, hits[q].bottom);
  }
  const int u0 = hits[i].u - cs / 2, u1 = hits[j - 1].u + cs / 2;
  const double width = u1 - u0;
  std::size_t lowest = i;
  for (std::size_t q = i; q < j; ++q) {
    if (hits[q].bottom > hits[lowest].bottom) lowest = q;
  }
  const ColumnHit& mid = hits[lowest];
  const double wExp = mid.expectedWidth, hExp = mid.expectedHeight;
  // A NAO seen from the side is narrower (its depth ~0.16 m), arms out make it wider.
  if (width < 0.3 * wExp || width > 2.8 * wExp) return std::nullopt;
  if (coloured < 0.08 * samples) return std::nullopt;  // all white: a goal post or a line
  const double footU = 0.5 * (u0 + u1);
  RobotPercept r;
  r.pixelFoot = Eigen::Vector2d(footU, foot + 1.0);
  const auto g = s.camera.pixelToGround(r.pixelFoot, 0.0, s.params.maxDistance);
  if (!g) return std::nullopt;
  // The lowest pixel is the nearest toe; the robot stands about 5 cm behind it.
  const Eigen::Vector2d ray = (*g - s.camera.position().head<2>()).normalized();
  r.position = *g + 0.05 * ray;
  r.covariance = s.camera.groundCovariance(r.pixelFoot, s.params.pixelSigma, s.params.tiltSigma);
  const double height = std::min<double>(foot + 1 - top, 1.05 * hExp);
  r.box = Eigen::Vector4d(u0, foot + 1 - height, width, height);
  classifyJersey(s, *g, u0, u1, width, r);
  const double widthScore = std::clamp(1.0 - std::abs(std::log(width / wExp)) / 1.2, 0.0, 1.0);
  const double heightScore = std::clamp(height / hExp, 0.0, 1.0);
  r.confidence = std::clamp(0.3 + 0.35 * widthScore + 0.35 * heightScore, 0.0, 1.0);
  return r;
}

}  // namespace

RobotDetector::RobotDetector(const RobotParameters& params) : params_(params) {
  if (!(params.robotHeight > 0) || !(params.robotWidth > 0) || !(params.maxDistance > 0)) {
    throw std::invalid_argument("RobotParameters: robotHeight, robotWidth and maxDistance must be positive");
  }
}

std::vector<RobotPercept> RobotDetector::detect(const YuyvView& image, const CameraModel& camera,
                                                const FieldColour& colour,
                                                const FieldBoundaryPercept& boundary,
                                                const BodyMask* bodyMask) const {
  checkImageMatchesCamera(image, camera, "robot detector");
  const CameraIntrinsics& k = camera.intrinsics();
  std::vector<RobotPercept> out;
  if (!colour.valid) return out;
  const int W = image.width, H = image.height;
  const std::array<JerseyRef, 7> refs = jerseyRefs();
  const RobotScan s{image,
                    camera,
                    colour,
                    params_,
                    refs,
                    bodyMask,
                    W,
                    H,
                    std::max(2, W / 80),
                    std::max(1, H / 240),
                    0.5 * (k.fx + k.fy)};

  FieldBoundaryPercept fallback;
  if (boundary.points.empty()) fallback = greenTopBoundary(image, camera, colour);
  const FieldBoundaryPercept& bound = boundary.points.empty() ? fallback : boundary;
  std::vector<ColumnHit> hits;
  for (int u = s.cs / 2; u < W; u += s.cs) {
    const double limit = bound.points.empty() ? 0.0 : bound.vAt(u + 0.5);
    if (const auto hit = scanColumn(s, u, limit)) hits.push_back(*hit);  // one robot per column: the nearest
  }

  // Group neighbouring columns whose stretches stand at about the same row. Neighbours belong together
  // when their stretches overlap over most of the shorter one: a leg and the arm beside it do, a robot
  // and another one farther behind it (standing higher) do not.
  const auto together = [&](const ColumnHit& a, const ColumnHit& b) {
    const int overlap = std::min(a.bottom, b.bottom) - std::max(a.top, b.top);
    return b.u - a.u <= s.cs && overlap >= 0.6 * std::min(a.bottom - a.top, b.bottom - b.top);
  };
  std::size_t i = 0;
  while (i < hits.size()) {
    std::size_t j = i + 1;
    while (j < hits.size() && together(hits[j - 1], hits[j]))
      ++j;
    if (const auto r = robotFromGroup(s, hits, i, j)) out.push_back(*r);
    i = j;
  }
  std::sort(out.begin(), out.end(), [](const RobotPercept& a, const RobotPercept& b) {
    return a.position.squaredNorm() < b.position.squaredNorm();
  });
  return out;
}

}  // namespace splkit::vision

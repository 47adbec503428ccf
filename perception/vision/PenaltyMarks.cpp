// Penalty marks (a stage of FieldFeatureDetector::detect): a small white blob, isolated on green.

#include <algorithm>
#include <cmath>

#include "perception/vision/FieldFeatureStages.h"

namespace splkit::vision::features {

namespace {

// Marks lie well away from every line (the centre mark, on the halfway line, is not a penalty mark).
bool nearAnyLine(const Vec2& m, const std::vector<Segment>& lines) {
  bool nearLine = false;
  for (const Segment& sg : lines) {
    const double t = std::clamp((m - sg.centre).dot(sg.dir), sg.t0, sg.t1);
    nearLine = nearLine || (sg.centre + t * sg.dir - m).norm() < 0.3;
  }
  return nearLine;
}

// The bird's-eye view's cells in a disc around a candidate and in the ring around that disc.
struct MarkSurroundings {
  int whiteIn = 0, ringWhite = 0, ringGreen = 0, ringTotal = 0;
  Vec2 sum = Vec2::Zero();  // of the white cells' ground points inside
};

MarkSurroundings markSurroundings(const FeatureFrame& f, const Vec2& m, double inner, double outer) {
  const BirdsEyeView& bev = f.bev;
  const double cell = f.cell;
  const Vec2 mc = bev.toCell(m);
  const int reach = static_cast<int>(std::ceil(outer / cell));
  MarkSurroundings s;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int ci = static_cast<int>(mc.x()) + dc, ri = static_cast<int>(mc.y()) + dr;
      const double rr = cell * std::hypot(ci + 0.5 - mc.x(), ri + 0.5 - mc.y());
      if (rr > outer) continue;
      const std::uint8_t k = (ci < 0 || ri < 0 || ci >= f.cols || ri >= f.rows)
                                 ? kUnknown
                                 : bev.classes.at<std::uint8_t>(ri, ci);
      if (rr <= inner) {
        if (k == kWhite) ++s.whiteIn, s.sum += bev.toGround(ci + 0.5, ri + 0.5);
      } else {
        ++s.ringTotal;
        s.ringWhite += k == kWhite ? 1 : 0;
        s.ringGreen += k == kGreen ? 1 : 0;
      }
    }
  }
  return s;
}

}  // namespace

void detectPenaltyMarks(const FeatureFrame& f, const std::vector<Vec2>& shortBlobs,
                        const std::vector<Segment>& lines, CameraPercepts& out) {
  const double cell = f.cell;
  std::vector<Vec2> marks;
  for (const Vec2& m : shortBlobs) {
    bool dup = false;
    for (const Vec2& o : marks)
      dup = dup || (o - m).norm() < 0.15;
    if (dup) continue;
    const double d = (m - f.camXY).norm();
    // Farther away a broken-up line leaves blobs like a mark.
    if (d > 4.0) continue;
    if (nearAnyLine(m, lines)) continue;
    const double foot = radialFootprint(d, f.camH, f.fpxV);
    const double inner = 0.12 + 1.5 * foot, outer = inner + 0.12;
    const MarkSurroundings s = markSurroundings(f, m, inner, outer);
    const double markArea = 2 * f.P.penaltyMarkSize * f.P.lineWidth;
    if (s.whiteIn * cell * cell < 0.3 * markArea || s.whiteIn * cell * cell > 4.0 * markArea + 0.01) continue;
    if (s.ringWhite > 0.02 * s.ringTotal || s.ringGreen < 0.85 * s.ringTotal) continue;
    const Vec2 pos = s.sum / s.whiteIn;
    marks.push_back(pos);
    PointPercept pm;
    pm.position = pos;
    groundPercept(f, pos, pm.pixel, pm.covariance);
    pm.confidence = 0.7;
    out.penaltyMarks.push_back(pm);
  }
}

}  // namespace splkit::vision::features

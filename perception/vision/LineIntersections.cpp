// Intersections of field lines (a stage of FieldFeatureDetector::detect): lines at right angles, each
// of which either passes the crossing point or ends at it, and the centre circle's crossings with the
// halfway line.

#include <algorithm>
#include <cmath>
#include <optional>

#include "perception/vision/FieldFeatureStages.h"

namespace splkit::vision::features {

namespace {

enum class Rel { Passes, Ends, None };

// An end only counts where the bird's-eye view shows green beyond it (not an image border, the
// boundary or an occluder cutting the line short).
bool seenBeyond(const FeatureFrame& f, const Vec2& p, const Vec2& d) {
  int known = 0, total = 0;
  for (double t = 0.08; t <= 0.3; t += 0.04) {
    const Vec2 c = f.bev.toCell(p + t * d);
    const int ci = static_cast<int>(std::floor(c.x())), ri = static_cast<int>(std::floor(c.y()));
    ++total;
    if (ci < 0 || ri < 0 || ci >= f.cols || ri >= f.rows) continue;
    known += f.bev.classes.at<std::uint8_t>(ri, ci) == kGreen ? 1 : 0;
  }
  return known * 3 >= total * 2;
}

// Whether line s passes the point p (at distance dist from the camera) or ends there; `away` is the
// direction from p along s towards its far end.
Rel relation(const FeatureFrame& f, const Segment& s, const Vec2& p, double dist, Vec2& away) {
  const FieldFeatureParameters& P = f.P;
  const double t = (p - s.centre).dot(s.dir);
  const double ext = std::min(t - s.t0, s.t1 - t);
  const double passTol = P.passTolerance + 0.01 * dist, endTol = P.endTolerance + 0.01 * dist;
  const double gapTol = 0.35 + 0.05 * dist;
  away = (t - s.t0 < s.t1 - t) ? s.dir : Vec2(-s.dir);
  if (ext >= passTol) return Rel::Passes;
  if (ext <= endTol && ext >= -gapTol) return seenBeyond(f, p, -away) ? Rel::Ends : Rel::None;
  return Rel::None;
}

// The intersection of two lines at about right angles, if each passes or ends at the crossing.
std::optional<IntersectionPercept> crossing(const FeatureFrame& f, const Segment& a, const Segment& b) {
  const double c = std::abs(a.dir.dot(b.dir));
  if (c > 0.35) return std::nullopt;
  const double den = cross(a.dir, b.dir);
  const double ta = cross(b.centre - a.centre, b.dir) / den;
  const Vec2 p = a.centre + ta * a.dir;
  const double dist = (p - f.camXY).norm();
  Vec2 awayA, awayB;
  const Rel ra = relation(f, a, p, dist, awayA), rb = relation(f, b, p, dist, awayB);
  if (ra == Rel::None || rb == Rel::None) return std::nullopt;
  IntersectionPercept ip;
  if (ra == Rel::Passes && rb == Rel::Passes) {
    ip.type = IntersectionType::X;
    ip.direction = std::atan2(a.dir.y(), a.dir.x());
  } else if (ra == Rel::Ends && rb == Rel::Ends) {
    ip.type = IntersectionType::L;
    const Vec2 bis = awayA + awayB;
    ip.direction = std::atan2(bis.y(), bis.x());
  } else {
    ip.type = IntersectionType::T;
    const Vec2 stem = ra == Rel::Ends ? awayA : awayB;
    ip.direction = std::atan2(stem.y(), stem.x());
  }
  ip.position = p;
  groundPercept(f, p, ip.pixel, ip.covariance);
  ip.confidence = std::min(a.length(), b.length()) >= 0.6 ? 0.9 : 0.6;
  return ip;
}

// The centre circle crosses the lines through its centre (the halfway line) in an X.
void circleCrossings(const FeatureFrame& f, const std::vector<Segment>& lines, CameraPercepts& out) {
  if (out.centreCircle.empty()) return;
  const double Rc = f.P.centreCircleRadius;
  const Vec2 cc = out.centreCircle.front().position;
  for (const Segment& s : lines) {
    const Vec2 n(-s.dir.y(), s.dir.x());
    if (std::abs((cc - s.centre).dot(n)) > 0.15) continue;
    const double tc = (cc - s.centre).dot(s.dir);
    for (const double side : {-1.0, 1.0}) {
      const double t = tc + side * Rc;
      if (t < s.t0 - 0.3 || t > s.t1 + 0.3) continue;
      IntersectionPercept ip;
      ip.type = IntersectionType::X;
      ip.position = s.centre + t * s.dir;
      ip.direction = std::atan2(s.dir.y(), s.dir.x());
      groundPercept(f, ip.position, ip.pixel, ip.covariance);
      if (!f.camera.inImage(ip.pixel) || ip.pixel.y() < f.boundary.vAt(ip.pixel.x())) continue;
      ip.confidence = 0.8;
      out.intersections.push_back(ip);
    }
  }
}

// One corner seen through pieces of its lines gives several answers; a line seen passing is stronger
// evidence than one seen ending (an end may be a gap), so X beats T beats L.
void dropDuplicates(const FeatureFrame& f, std::vector<IntersectionPercept>& xs) {
  std::stable_sort(xs.begin(), xs.end(), [](const IntersectionPercept& p, const IntersectionPercept& q) {
    return static_cast<int>(p.type) > static_cast<int>(q.type);
  });
  std::vector<IntersectionPercept> kept;
  for (const IntersectionPercept& x : xs) {
    bool dup = false;
    for (const IntersectionPercept& k : kept) {
      dup = dup || (k.position - x.position).norm() < 0.25 + 0.05 * (x.position - f.camXY).norm();
    }
    if (!dup) kept.push_back(x);
  }
  xs = std::move(kept);
}

}  // namespace

void detectIntersections(const FeatureFrame& f, const std::vector<Segment>& lines, CameraPercepts& out) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      if (const auto ip = crossing(f, lines[i], lines[j])) out.intersections.push_back(*ip);
    }
  }
  circleCrossings(f, lines, out);
  dropDuplicates(f, out.intersections);
}

}  // namespace splkit::vision::features

// The centre circle (a stage of FieldFeatureDetector::detect): every straight piece short enough to be
// a chord of the circle votes for the two centres at the circle's radius on either side; the centre
// with the most votes is refined on all points of its pieces with the radius fixed.

#include <algorithm>
#include <cmath>

#include "perception/vision/FieldFeatureStages.h"

namespace splkit::vision::features {

namespace {

// Two votes per chord-length piece, each with the piece's index.
std::vector<std::pair<Vec2, int>> chordVotes(const std::vector<Segment>& pieces, double Rc) {
  std::vector<std::pair<Vec2, int>> votes;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Segment& s = pieces[i];
    const double L = s.length();
    if (L < 0.12 || L > 1.3) continue;
    const Vec2 mid = s.centre + 0.5 * (s.t0 + s.t1) * s.dir, n(-s.dir.y(), s.dir.x());
    const double off = std::sqrt(std::max(0.0, Rc * Rc - 0.25 * L * L));
    votes.push_back({mid + off * n, static_cast<int>(i)});
    votes.push_back({mid - off * n, static_cast<int>(i)});
  }
  return votes;
}

// The vote with the most votes near it (the first such), and how many those are.
Vec2 bestVote(const std::vector<std::pair<Vec2, int>>& votes, int& bestCount) {
  bestCount = 0;
  Vec2 best = Vec2::Zero();
  for (const auto& [c, i] : votes) {
    int count = 0;
    for (const auto& [c2, j] : votes)
      count += (c2 - c).norm() < 0.15 ? 1 : 0;
    if (count > bestCount) bestCount = count, best = c;
  }
  return best;
}

// Pieces whose points all lie near the circle support it: marks them and gathers their points.
void circleSupport(const FeatureFrame& f, const std::vector<Segment>& pieces, const Vec2& centre,
                   std::vector<bool>& onCircle, std::vector<Vec2>& support) {
  const double Rc = f.P.centreCircleRadius;
  support.clear();
  std::fill(onCircle.begin(), onCircle.end(), false);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    double worst = 0;
    for (const Vec2& p : pieces[i].pts)
      worst = std::max(worst, std::abs((p - centre).norm() - Rc));
    if (worst < 0.07 + 0.02 * (pieces[i].centre - f.camXY).norm()) {
      onCircle[i] = true;
      support.insert(support.end(), pieces[i].pts.begin(), pieces[i].pts.end());
    }
  }
}

// Gauss-Newton on the centre with the radius fixed, alternating with the choice of supporting pieces;
// returns the last support.
std::vector<Vec2> refineCentre(const FeatureFrame& f, const std::vector<Segment>& pieces, Vec2& centre,
                               std::vector<bool>& onCircle) {
  const double Rc = f.P.centreCircleRadius;
  std::vector<Vec2> support;
  for (int iter = 0; iter < 5; ++iter) {
    circleSupport(f, pieces, centre, onCircle, support);
    if (support.size() < 8) break;
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Vec2 b = Vec2::Zero();
    for (const Vec2& p : support) {
      const Vec2 d = centre - p;
      const double r = d.norm();
      if (r < 1e-6) continue;
      const Vec2 J = d / r;
      A += J * J.transpose();
      b -= J * (r - Rc);
    }
    if (std::abs(A.determinant()) < 1e-9) break;
    centre += A.ldlt().solve(b);
  }
  return support;
}

// The angle the support covers around the centre (0 when it has too few points to tell).
double angularSpan(const std::vector<Vec2>& support, const Vec2& centre) {
  if (support.size() < 12) return 0;
  std::vector<double> angles;
  for (const Vec2& p : support)
    angles.push_back(std::atan2(p.y() - centre.y(), p.x() - centre.x()));
  std::sort(angles.begin(), angles.end());
  double maxGap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i)
    maxGap = std::max(maxGap, angles[i] - angles[i - 1]);
  return 2 * M_PI - maxGap;
}

double radialRms(const std::vector<Vec2>& support, const Vec2& centre, double Rc) {
  double rms = 0;
  for (const Vec2& p : support)
    rms += std::pow((p - centre).norm() - Rc, 2);
  return support.empty() ? 1.0 : std::sqrt(rms / support.size());
}

// Where the bird's-eye view sees the circle's path, it must be white nearly all along: a circle
// inscribed in a corner touches its two lines but runs over green between them.
bool whiteAlongPath(const FeatureFrame& f, const Vec2& centre) {
  const double Rc = f.P.centreCircleRadius;
  int seen = 0, whiteOnPath = 0;
  for (int k = 0; k < 90; ++k) {
    const Vec2 radial(std::cos(k * M_PI / 45), std::sin(k * M_PI / 45));
    bool any = false, isWhite = false;
    for (int o = -2; o <= 2; ++o) {
      const Vec2 c = f.bev.toCell(centre + (Rc + o * f.cell) * radial);
      const int ci = static_cast<int>(std::floor(c.x())), ri = static_cast<int>(std::floor(c.y()));
      if (ci < 0 || ri < 0 || ci >= f.cols || ri >= f.rows) continue;
      const std::uint8_t k2 = f.bev.classes.at<std::uint8_t>(ri, ci);
      any = any || k2 != kUnknown;
      isWhite = isWhite || k2 == kWhite;
    }
    seen += any ? 1 : 0;
    whiteOnPath += isWhite ? 1 : 0;
  }
  return seen >= 12 && whiteOnPath >= 0.75 * seen;
}

PointPercept circlePercept(const FeatureFrame& f, const Vec2& centre, const std::vector<Vec2>& support,
                           double span, double rms) {
  const CameraModel& camera = f.camera;
  const FieldFeatureParameters& P = f.P;
  PointPercept c;
  c.position = centre;
  if (auto px = camera.pointToPixel({centre.x(), centre.y(), 0})) c.pixel = *px;
  c.covariance = camera.groundCovariance(c.pixel, P.pixelSigma, P.tiltSigma);
  if (!camera.inImage(c.pixel)) {
    // The centre itself is not in view: judge by the nearest supporting point instead.
    c.covariance = camera.groundCovariance(*camera.pointToPixel({support[0].x(), support[0].y(), 0}),
                                           P.pixelSigma, P.tiltSigma) +
                   Eigen::Matrix2d::Identity() * 0.01;
  }
  c.confidence = std::min(1.0, span / 3.0) * std::clamp(1.0 - rms / 0.05, 0.2, 1.0);
  return c;
}

}  // namespace

std::vector<bool> detectCentreCircle(const FeatureFrame& f, const std::vector<Segment>& pieces,
                                     CameraPercepts& out) {
  std::vector<bool> onCircle(pieces.size(), false);
  int bestCount = 0;
  Vec2 centre = bestVote(chordVotes(pieces, f.P.centreCircleRadius), bestCount);
  if (bestCount < 3) return onCircle;
  const std::vector<Vec2> support = refineCentre(f, pieces, centre, onCircle);
  // Enough of the circle must be seen, over a wide enough angle, to tell it from a straight line.
  const double span = angularSpan(support, centre);
  const double rms = radialRms(support, centre, f.P.centreCircleRadius);
  if (span > 1.0 && rms < 0.05 && whiteAlongPath(f, centre)) {
    out.centreCircle.push_back(circlePercept(f, centre, support, span, rms));
  } else {
    std::fill(onCircle.begin(), onCircle.end(), false);
  }
  return onCircle;
}

}  // namespace splkit::vision::features

#pragma once

// The stages of FieldFeatureDetector::detect (FieldFeatures.cpp), shared by the files that hold them:
// the per-frame state every stage reads (FeatureFrame), the straight pieces of field line they pass on
// (Segment), and the geometry they have in common. Internal to perception/vision.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <utility>
#include <vector>

#include "perception/vision/FieldFeatures.h"

namespace splkit::vision::features {

using Vec2 = Eigen::Vector2d;

constexpr std::uint8_t kUnknown = 0, kGreen = 1, kWhite = 2;

inline double cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// How much ground one image pixel covers at a horizontal distance d from a camera at height h with
// focal length f (pixels): along the view (stretched by the grazing angle) and across it.
inline double radialFootprint(double d, double h, double f) {
  return (d * d + h * h) / (h * f);
}
inline double lateralFootprint(double d, double h, double f) {
  return std::sqrt(d * d + h * h) / f;
}

// A straight piece of field line in the robot frame, with the points it was fitted to.
struct Segment {
  std::vector<Vec2> pts;
  std::vector<float> widths;  // run width (m) at each point
  bool alongView = false;     // found by scans across the view direction's normal
  Vec2 centre = Vec2::Zero(), dir = Vec2::UnitX();
  double t0 = 0, t1 = 0;  // extent along dir from centre
  Vec2 from() const { return centre + t0 * dir; }
  Vec2 to() const { return centre + t1 * dir; }
  double length() const { return t1 - t0; }
};

inline void fit(Segment& s) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : s.pts)
    c += p;
  c /= static_cast<double>(s.pts.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : s.pts) {
    const Vec2 d = p - c;
    sxx += d.x() * d.x(), sxy += d.x() * d.y(), syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  s.centre = c;
  s.dir = Vec2(std::cos(angle), std::sin(angle));
  s.t0 = 1e9, s.t1 = -1e9;
  for (const Vec2& p : s.pts) {
    const double t = (p - c).dot(s.dir);
    s.t0 = std::min(s.t0, t), s.t1 = std::max(s.t1, t);
  }
}

inline double rmsResidual(const Segment& s) {
  double sum = 0;
  const Vec2 n(-s.dir.y(), s.dir.x());
  for (const Vec2& p : s.pts)
    sum += std::pow((p - s.centre).dot(n), 2);
  return std::sqrt(sum / s.pts.size());
}

// A vertical object (a robot's leg, a post) projects onto the ground as a streak pointing away from the
// camera whose width grows with the distance, while a field line keeps its width.
inline bool looksVertical(const Segment& s, const Vec2& cam) {
  if (!s.alongView || s.pts.size() < 6) return false;
  const Vec2 bearing = (s.centre - cam).normalized();
  if (std::abs(bearing.dot(s.dir)) < std::cos(25.0 * M_PI / 180)) return false;
  double sd = 0, sw = 0, sdd = 0, sdw = 0;
  const double n = static_cast<double>(s.pts.size());
  double dMin = 1e9, dMax = 0;
  for (std::size_t i = 0; i < s.pts.size(); ++i) {
    const double d = (s.pts[i] - cam).norm(), w = s.widths[i];
    sd += d, sw += w, sdd += d * d, sdw += d * w;
    dMin = std::min(dMin, d), dMax = std::max(dMax, d);
  }
  const double den = n * sdd - sd * sd;
  if (dMax < 1.15 * dMin || den <= 1e-12) return false;
  const double slope = (n * sdw - sd * sw) / den, icpt = (sw - slope * sd) / n;
  const double wNear = icpt + slope * dMin, wFar = icpt + slope * dMax;
  // Proportional growth would give wFar / wNear = dMax / dMin; a line gives about 1.
  return wNear > 0 && wFar > wNear * (1.0 + 0.5 * (dMax / dMin - 1.0)) && wFar - wNear > 0.02;
}

// What every stage of one detection reads: the inputs, the camera's place, the colour classes below
// the boundary and the bird's-eye view made from them.
struct FeatureFrame {
  const YuyvView& image;
  const CameraModel& camera;
  const FieldColour& colour;
  const FieldBoundaryPercept& boundary;
  const FieldFeatureParameters& P;
  const CameraIntrinsics& K;
  int W = 0, H = 0;
  double camH = 0;
  Vec2 camXY = Vec2::Zero();
  // Colour classes at full row and half column resolution (su = 2) below the boundary.
  int su = 1, cw = 0;
  cv::Mat cls{};
  BirdsEyeView bev{};
  int cols = 0, rows = 0;
  double cell = 0;
  double fpxV = 0, fpxU = 0;  // focal lengths (pixels) along the rows and across the class image's columns
};

// Where each goal post found hides the field behind it: the bearing and half-angle of the wedge behind
// its foot, and its distance.
struct PostShadows {
  std::vector<std::pair<double, double>> wedges;
  std::vector<double> distances;
};

// A ground point's pixel and covariance, for a percept.
inline void groundPercept(const FeatureFrame& f, const Vec2& g, Vec2& pixel, Eigen::Matrix2d& cov) {
  const auto px = f.camera.pointToPixel({g.x(), g.y(), 0.0});
  pixel = px ? *px : Vec2::Zero();
  cov = px ? f.camera.groundCovariance(*px, f.P.pixelSigma, f.P.tiltSigma) : Eigen::Matrix2d::Identity();
}

// FieldLines.cpp: straight pieces of line from runs of white between green along the bird's-eye view's
// rows (alongForward) or columns, and the centres of short chains (penalty mark candidates).
void scanLinePieces(const FeatureFrame& f, bool alongForward, std::vector<Segment>& pieces,
                    std::vector<Vec2>& shortBlobs);
// FieldLines.cpp: the pieces not on the centre circle merged into lines, and what is not a field line
// (the net, what lies behind a post, robots' feet, chords of the circle) dropped.
std::vector<Segment> fieldLines(const FeatureFrame& f, std::vector<Segment>& pieces,
                                const std::vector<bool>& onCircle, const CameraPercepts& out,
                                const PostShadows& shadows);
void reportLines(const FeatureFrame& f, const std::vector<Segment>& lines, CameraPercepts& out);

// GoalPosts.cpp: the goal posts into out.goalPosts; then the pieces beyond their goal line dropped.
PostShadows detectGoalPosts(const FeatureFrame& f, CameraPercepts& out);
void dropBeyondGoalLine(const FeatureFrame& f, const std::vector<GoalPostPercept>& posts,
                        std::vector<Segment>& pieces);

// CentreCircle.cpp: the centre circle into out.centreCircle; returns which pieces lie on it.
std::vector<bool> detectCentreCircle(const FeatureFrame& f, const std::vector<Segment>& pieces,
                                     CameraPercepts& out);

// LineIntersections.cpp: L/T/X intersections of the lines and of the lines with the circle.
void detectIntersections(const FeatureFrame& f, const std::vector<Segment>& lines, CameraPercepts& out);

// PenaltyMarks.cpp: the short blobs that are penalty marks.
void detectPenaltyMarks(const FeatureFrame& f, const std::vector<Vec2>& shortBlobs,
                        const std::vector<Segment>& lines, CameraPercepts& out);

}  // namespace splkit::vision::features

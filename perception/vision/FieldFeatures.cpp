#include "perception/vision/FieldFeatures.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "perception/vision/FieldBoundary.h"
#include "perception/vision/FieldFeatureStages.h"

// The stages of detect() that are large live in files of their own beside this one (FieldLines.cpp,
// GoalPosts.cpp, CentreCircle.cpp, LineIntersections.cpp, PenaltyMarks.cpp); they share the frame's
// state through FeatureFrame (FieldFeatureStages.h).

namespace splkit::vision {

namespace features {
namespace {

// Colour classes at full row and half column resolution (one sample per YUYV pair) below the
// boundary: far lines are only a pixel or two high, so rows are not skipped. Below the own body's
// contour (in either column of a sample) the class stays unknown.
void classifyBelowBoundary(FeatureFrame& f, const BodyMask* bodyMask) {
  const YuyvView& image = f.image;
  const FieldColour& colour = f.colour;
  const int H = f.H, su = f.su, cw = f.cw;
  std::vector<int> bnd(cw), body(cw, H);
  int vStart = H;
  for (int k = 0; k < cw; ++k) {
    bnd[k] = std::max(0, static_cast<int>(std::ceil(f.boundary.vAt(su * k + 0.5 * su))));
    vStart = std::min(vStart, bnd[k]);
    if (bodyMask)
      body[k] = std::min(bodyMask->firstMaskedRow(su * k), bodyMask->firstMaskedRow(su * k + su - 1));
  }
  f.cls = cv::Mat(H, cw, CV_8U, cv::Scalar(kUnknown));
  cv::Mat& cls = f.cls;
  for (int v = vStart; v < H; ++v) {
    const std::uint8_t* row = image.row(v);
    std::uint8_t* o = cls.ptr<std::uint8_t>(v);
    for (int k = 0; k < cw; ++k) {
      if (v < bnd[k] || v >= body[k]) continue;
      int y, cu, cr;
      if (su == 2) {
        const std::uint8_t* p = row + 4 * k;
        y = (p[0] + p[2] + 1) >> 1, cu = p[1], cr = p[3];
      } else {
        y = row[2 * k], cu = row[4 * (k / 2) + 1], cr = row[4 * (k / 2) + 3];
      }
      o[k] = colour.isWhite(y, cu, cr) ? kWhite : (colour.isGreen(y, cu, cr) ? kGreen : kUnknown);
    }
  }
}

// The ground seen below the boundary, up to the range, in the grid's axes relative to the camera:
// forward (along ex) and to the left (along ey).
struct GroundExtent {
  double fMin = 1e9, fMax = -1e9, lMin = 1e9, lMax = -1e9;
};

void extendTo(const FeatureFrame& f, const Vec2& ex, const Vec2& ey, double u, double v, GroundExtent& e) {
  const double range = f.P.birdsEyeRange;
  const Vec2 px(u, v);
  auto g = f.camera.pixelToGround(px);
  Vec2 d;
  if (g) {
    d = *g - f.camXY;
    if (d.norm() > range) d *= range / d.norm();
  } else {
    const Eigen::Vector3d r = f.camera.groundRay(px);
    if (r.head<2>().norm() < 1e-9) return;
    d = r.head<2>().normalized() * range;
  }
  const double fw = d.dot(ex), l = d.dot(ey);
  e.fMin = std::min(e.fMin, fw), e.fMax = std::max(e.fMax, fw), e.lMin = std::min(e.lMin, l),
  e.lMax = std::max(e.lMax, l);
}

GroundExtent groundExtent(const FeatureFrame& f, const Vec2& ex, const Vec2& ey) {
  const FieldBoundaryPercept& boundary = f.boundary;
  const int W = f.W, H = f.H;
  GroundExtent e;
  for (int i = 0; i <= 16; ++i) {
    const double u = i * (W - 1.0) / 16 + 0.5;
    extendTo(f, ex, ey, u, std::min(H - 0.5, boundary.vAt(u) + 1.0), e);
    extendTo(f, ex, ey, u, H - 0.5, e);
  }
  for (int i = 1; i < 8; ++i) {
    extendTo(f, ex, ey, 0.5, boundary.vAt(0.5) + i * (H - boundary.vAt(0.5)) / 8, e);
    extendTo(f, ex, ey, W - 0.5, boundary.vAt(W - 0.5) + i * (H - boundary.vAt(W - 0.5)) / 8, e);
  }
  e.fMin = std::max(e.fMin, 0.05);
  return e;
}

// Bird's-eye view: a grid aligned with the camera's heading, covering the ground seen below the
// boundary up to the range; false when too little ground is seen.
bool makeBirdsEyeView(FeatureFrame& f) {
  const CameraModel& camera = f.camera;
  const Eigen::Matrix3d R = camera.cameraToGround().linear();
  Vec2 heading = R.col(0).head<2>();
  if (heading.norm() < 0.2) heading += R.col(2).head<2>();  // looking straight down: image up is ahead
  const double yaw = std::atan2(heading.y(), heading.x());
  const Vec2 ex(std::cos(yaw), std::sin(yaw)), ey(-std::sin(yaw), std::cos(yaw));
  const GroundExtent e = groundExtent(f, ex, ey);
  if (e.fMax <= e.fMin + 0.1 || e.lMax <= e.lMin + 0.1) return false;
  const double cell = f.P.birdsEyeCell;
  f.cell = cell;
  f.cols = std::min(1000, static_cast<int>(std::ceil((e.fMax - e.fMin) / cell)));
  f.rows = std::min(1000, static_cast<int>(std::ceil((e.lMax - e.lMin) / cell)));
  BirdsEyeView& bev = f.bev;
  bev.cell = cell;
  bev.yaw = yaw;
  bev.origin = f.camXY + e.fMin * ex + e.lMin * ey;
  Eigen::Matrix3d C;  // destination cell (c, r) -> robot-frame ground point (homogeneous)
  C << cell * ex.x(), cell * ey.x(), bev.origin.x() + 0.5 * cell * (ex.x() + ey.x()), cell * ex.y(),
      cell * ey.y(), bev.origin.y() + 0.5 * cell * (ex.y() + ey.y()), 0, 0, 1;
  Eigen::Matrix3d S;  // full-resolution pixel -> class image sample
  S << 1.0 / f.su, 0, -0.5, 0, 1.0, -0.5, 0, 0, 1;
  const Eigen::Matrix3d M = S * camera.groundToImage() * C;
  cv::Matx33d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m(i, j) = M(i, j);
  cv::warpPerspective(f.cls, bev.classes, m, cv::Size(f.cols, f.rows),
                      cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, cv::Scalar(kUnknown));
  return true;
}

}  // namespace
}  // namespace features

using features::Vec2;

Vec2 BirdsEyeView::toGround(double col, double row) const {
  const Vec2 ex(std::cos(yaw), std::sin(yaw)), ey(-std::sin(yaw), std::cos(yaw));
  return origin + cell * (col * ex + row * ey);
}

Vec2 BirdsEyeView::toCell(const Vec2& ground) const {
  const Vec2 ex(std::cos(yaw), std::sin(yaw)), ey(-std::sin(yaw), std::cos(yaw));
  const Vec2 d = ground - origin;
  return Vec2(d.dot(ex), d.dot(ey)) / cell;
}

FieldFeatureDetector::FieldFeatureDetector(const FieldFeatureParameters& params) : params_(params) {
  if (params.birdsEyeCell < 0.005 || params.birdsEyeCell > 0.2) {
    throw std::invalid_argument("field features: birdsEyeCell must lie in [0.005, 0.2] m, is " +
                                std::to_string(params.birdsEyeCell));
  }
  if (params.birdsEyeRange < 0.5)
    throw std::invalid_argument("field features: birdsEyeRange must be >= 0.5 m");
  if (params.boundaryColumns < 2) throw std::invalid_argument("field features: boundaryColumns must be >= 2");
  if (params.lineWidth <= 0 || params.centreCircleRadius <= 0 || params.goalPostDiameter <= 0) {
    throw std::invalid_argument(
        "field features: line width, circle radius and post diameter must be positive");
  }
}

FieldBoundaryPercept FieldFeatureDetector::detectBoundary(const YuyvView& image, const CameraModel& camera,
                                                          const FieldColour& colour,
                                                          const BodyMask* /*bodyMask*/) const {
  // The estimator of FieldBoundary.h, with this detector's column count. It scores stretches of carpet
  // from the bottom up, so the own body at the bottom of the image (not carpet) does not lift it.
  FieldBoundaryParameters p;
  p.columns = params_.boundaryColumns;
  return estimateFieldBoundary(image, colour, &camera, p);
}

void FieldFeatureDetector::detect(const YuyvView& image, const CameraModel& camera, const FieldColour& colour,
                                  const FieldBoundaryPercept& boundary, CameraPercepts& out,
                                  BirdsEyeView* view, const BodyMask* bodyMask) const {
  using namespace features;
  checkImageMatchesCamera(image, camera, "field features");
  const CameraIntrinsics& K = camera.intrinsics();
  if (!colour.valid || boundary.points.empty()) return;
  const double camH = camera.position().z();
  if (camH <= 0.05) return;
  const int su = image.width >= 480 ? 2 : 1;
  FeatureFrame f{.image = image,
                 .camera = camera,
                 .colour = colour,
                 .boundary = boundary,
                 .P = params_,
                 .K = K,
                 .W = image.width,
                 .H = image.height,
                 .camH = camH,
                 .camXY = camera.position().head<2>(),
                 .su = su,
                 .cw = image.width / su,
                 .fpxV = K.fy,
                 .fpxU = K.fx / su};
  classifyBelowBoundary(f, bodyMask);
  if (!makeBirdsEyeView(f)) return;

  std::vector<Segment> pieces;
  std::vector<Vec2> shortBlobs;  // centres of short chains: penalty mark candidates
  scanLinePieces(f, true, pieces, shortBlobs);
  scanLinePieces(f, false, pieces, shortBlobs);
  const PostShadows shadows = detectGoalPosts(f, out);
  dropBeyondGoalLine(f, out.goalPosts, pieces);
  const std::vector<bool> onCircle = detectCentreCircle(f, pieces, out);
  const std::vector<Segment> lines = fieldLines(f, pieces, onCircle, out, shadows);
  reportLines(f, lines, out);
  detectIntersections(f, lines, out);
  detectPenaltyMarks(f, shortBlobs, lines, out);

  if (view) {
    f.bev.white = f.bev.classes == kWhite;
    *view = std::move(f.bev);
  }
}

}  // namespace splkit::vision

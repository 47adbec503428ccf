#pragma once

// What vision (or the truth perception mode) reports for one camera image. Every percept is given in
// pixels and on the ground in the robot frame (origin on the ground under the torso, x along the
// torso's heading, z up against gravity), with a covariance in m^2 from the pixel noise and the
// camera-tilt uncertainty. Structs list their fields with visit() so that memory can hash and show them.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "field/FieldDescription.h"
#include "perception/vision/CameraModel.h"

namespace splkit::vision {

struct BallPercept {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // centre
  double radiusPx = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // ball centre over the ground, robot frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  double confidence = 0;  // 0..1
  bool tracked = false;   // found by the tracker rather than a full detection

  template <class V>
  void visit(V&& v) const {
    v("pixel", pixel), v("radiusPx", radiusPx), v("position", position), v("covariance", covariance);
    v("confidence", confidence), v("tracked", tracked);
  }
};

// A straight stretch of field line, by the centre of its painted width.
struct LinePercept {
  Eigen::Vector2d pixelFrom = Eigen::Vector2d::Zero(), pixelTo = Eigen::Vector2d::Zero();
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // robot frame
  double confidence = 0;

  template <class V>
  void visit(V&& v) const {
    v("pixelFrom", pixelFrom), v("pixelTo", pixelTo), v("from", from), v("to", to),
        v("confidence", confidence);
  }
};

using splkit::IntersectionType;  // the field model's (field/FieldDescription.h)
const char* intersectionTypeName(IntersectionType t);

struct IntersectionPercept {
  IntersectionType type = IntersectionType::L;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  // Direction (rad, robot frame) of the L's bisector or the T's stem, away from the corner; for an X the
  // direction of one of its lines.
  double direction = 0;
  double confidence = 0;

  template <class V>
  void visit(V&& v) const {
    v("type", type), v("pixel", pixel), v("position", position), v("covariance", covariance);
    v("direction", direction), v("confidence", confidence);
  }
};

// A ground landmark found as a point: the centre circle's centre or a penalty mark.
struct PointPercept {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  double confidence = 0;

  template <class V>
  void visit(V&& v) const {
    v("pixel", pixel), v("position", position), v("covariance", covariance), v("confidence", confidence);
  }
};

struct GoalPostPercept {
  Eigen::Vector2d pixelBase = Eigen::Vector2d::Zero();  // where the post meets the ground
  Eigen::Vector2d pixelTop = Eigen::Vector2d::Zero();   // highest point seen (may be the image top)
  double widthPx = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // post centre on the ground, robot frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  double confidence = 0;

  template <class V>
  void visit(V&& v) const {
    v("pixelBase", pixelBase), v("pixelTop", pixelTop), v("widthPx", widthPx), v("position", position);
    v("covariance", covariance), v("confidence", confidence);
  }
};

// Jersey colours of the GameController (teamColour values of RoboCupGameControlData, version 18).
enum class JerseyColour : std::int8_t {
  Unknown = -1,
  Blue = 0,
  Red = 1,
  Yellow = 2,
  Black = 3,
  White = 4,
  Green = 5,
  Orange = 6,
  Purple = 7,
  Brown = 8,
  Gray = 9
};
const char* jerseyColourName(JerseyColour c);

struct RobotPercept {
  Eigen::Vector4d box = Eigen::Vector4d::Zero();  // u, v of the top left corner, width, height (pixels)
  Eigen::Vector2d pixelFoot = Eigen::Vector2d::Zero();
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // robot frame, where it stands
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
  JerseyColour jersey = JerseyColour::Unknown;
  double confidence = 0;

  template <class V>
  void visit(V&& v) const {
    v("box", box), v("pixelFoot", pixelFoot), v("position", position), v("covariance", covariance);
    v("jersey", jersey), v("confidence", confidence);
  }
};

// The upper edge of the field's green as a polyline in pixels, left to right; field features above it
// are ignored. Empty when no field is seen.
struct FieldBoundaryPercept {
  std::vector<Eigen::Vector2d> points;

  // The boundary's row at column u (linear between points, flat beyond the ends); 0 (the image top)
  // when no boundary was found.
  double vAt(double u) const;

  template <class V>
  void visit(V&& v) const {
    v("points", points);
  }
};

struct CameraPercepts {
  std::uint8_t camera = 0;  // 0 top, 1 bottom
  std::int64_t time = 0;    // capture time (ns, run clock)
  std::uint64_t sequence = 0;
  int width = 0, height = 0;
  std::vector<BallPercept> balls;  // best first
  std::vector<LinePercept> lines;
  std::vector<IntersectionPercept> intersections;
  std::vector<PointPercept> centreCircle;  // the circle's centre, at most one
  std::vector<PointPercept> penaltyMarks;
  std::vector<GoalPostPercept> goalPosts;
  std::vector<RobotPercept> robots;
  FieldBoundaryPercept fieldBoundary;
  // The camera that took the image, so that a reader can ask what it should have seen (a ball in view
  // and not found is news too): focal lengths and optical centre in pixels (fx, fy, cx, cy; zero when
  // not recorded) and the camera's pose in the robot frame. recordView() and viewOf() below.
  Eigen::Vector4d intrinsics = Eigen::Vector4d::Zero();
  Eigen::Matrix4d cameraToRobot = Eigen::Matrix4d::Identity();

  template <class V>
  void visit(V&& v) const {
    v("camera", camera), v("time", time), v("sequence", sequence), v("width", width), v("height", height);
    v("balls", balls), v("lines", lines), v("intersections", intersections), v("centreCircle", centreCircle);
    v("penaltyMarks", penaltyMarks), v("goalPosts", goalPosts), v("robots", robots);
    v("fieldBoundary", fieldBoundary), v("intrinsics", intrinsics), v("cameraToRobot", cameraToRobot);
  }
};

// Writes the camera (its model with the robot frame as ground) into the percepts, size included.
void recordView(CameraPercepts& percepts, const CameraModel& camera);
// The camera the percepts recorded; nothing when none was, or what was recorded is no camera (sizes or
// focal lengths not positive, non-finite values, a pose that is no rigid motion).
std::optional<CameraModel> viewOf(const CameraPercepts& percepts);

}  // namespace splkit::vision

#pragma once

// One camera's vision pipeline (SPEC 2), image in, percepts out: adaptive field colour, field boundary,
// field features through the bird's-eye view, robots, and the ball with its tracker. One instance per
// camera, because the colour estimate and the ball track carry over from frame to frame. Not
// thread-safe; the perception thread owns it.

#include <optional>

#include "framework/Fields.h"
#include "perception/vision/BallDetector.h"
#include "perception/vision/BodyMask.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/FieldColour.h"
#include "perception/vision/FieldFeatures.h"
#include "perception/vision/Percepts.h"
#include "perception/vision/RobotDetector.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct VisionParameters {
  FieldColourParameters colour;
  FieldFeatureParameters features;
  BallParameters ball;
  RobotParameters robots;
  bool detectLines = true;  // lines, intersections, circle, marks and posts
  bool detectRobots = true;
  bool trackBall = true;  // false: a full ball detection in every frame

  // Every tunable of the pipeline, once (framework/Fields.h): a module reads them as one parameter.
  template <class V>
  void visit(V&& v) const {
    v("colour", colour, described("the field's green and the white and black classes"));
    v("features", features, described("boundary, lines, intersections, circle, marks, posts"));
    v("ball", ball, described("ball detection and tracking"));
    v("robots", robots, described("robot detection"));
    v("detect_lines", detectLines, described("lines, intersections, circle, marks and posts"));
    v("detect_robots", detectRobots, described("robots"));
    v("track_ball", trackBall, described("track the ball between full detections"));
  }
};

// Optional by-products of a frame, for annotation and tests.
struct VisionDebug {
  FieldColour colour;
  BirdsEyeView birdsEye;
  BodyMask bodyMask;  // the frame's body mask as given to process (empty without one)
};

class VisionPipeline {
 public:
  // `ballClassifier`: the learned ball verifier (BallClassifier.h); none: balls by colour alone.
  explicit VisionPipeline(const VisionParameters& params = {},
                          std::shared_ptr<const BallClassifier> ballClassifier = nullptr);

  // `camera` is the camera's pose in the robot frame (ground plane z = 0) at capture time; its
  // intrinsics must match the image's size (ImageError otherwise). `bodyMask`, when given, is the own
  // body's image in this frame (BodyMask.h; its size must be the image's, ImageError otherwise): the
  // field boundary, the field features and the robots are not looked for there.
  CameraPercepts process(const YuyvView& image, const CameraModel& camera, VisionDebug* debug = nullptr,
                         const BodyMask* bodyMask = nullptr);
  void reset();
  const VisionParameters& parameters() const { return params_; }

 private:
  VisionParameters params_;
  FieldFeatureDetector features_;
  BallDetector ballDetector_;
  BallTracker ballTracker_;
  RobotDetector robotDetector_;
  std::optional<FieldColour> colour_;
};

}  // namespace splkit::vision

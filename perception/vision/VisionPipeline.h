#pragma once

// One camera's vision pipeline (SPEC 2), image in, percepts out: adaptive field colour, field boundary,
// field features through the bird's-eye view, robots, and the ball with its tracker. One instance per
// camera, because the colour estimate and the ball track carry over from frame to frame. Not
// thread-safe; the perception thread owns it.

#include <optional>

#include "perception/vision/BallDetector.h"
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
};

// Optional by-products of a frame, for annotation and tests.
struct VisionDebug {
  FieldColour colour;
  BirdsEyeView birdsEye;
};

class VisionPipeline {
 public:
  explicit VisionPipeline(const VisionParameters& params = {});

  // `camera` is the camera's pose in the robot frame (ground plane z = 0) at capture time; its
  // intrinsics must match the image's size (ImageError otherwise).
  CameraPercepts process(const YuyvView& image, const CameraModel& camera, VisionDebug* debug = nullptr);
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

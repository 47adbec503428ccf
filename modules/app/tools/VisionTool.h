#pragma once

// `splkit vision IMAGE`: the vision pipeline on one image file (PNG/JPG, or raw YUYV), with the camera
// posed by hand, writing percepts as JSON and an annotated picture. How a team tunes vision on its own
// robot's images. `splkit render`: one simulated camera image of a scene, for trying the tool (and for
// its tests) without a robot.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "perception/vision/Percepts.h"

namespace splkit {

struct VisionToolOptions {
  std::string image;
  std::string camera = "top";  // top | bottom
  std::string json;            // percepts file; empty: none
  std::string annotate;        // annotated picture; empty: none
  std::string size;            // WxH of a raw YUYV file
  double headYaw = 0.0, headPitch = 0.0;
  double torsoHeight = 0.32, torsoRoll = 0.0, torsoPitch = 0.0;
  std::vector<double> fov;  // horizontal, vertical degrees; empty: the V4 spec's 60.9 x 47.6
};

// Returns the process exit code; errors (unreadable or wrong images, impossible poses) go to `err`.
int runVision(const VisionToolOptions& options, std::ostream& out, std::ostream& err);

struct RenderToolOptions {
  std::string out;  // .png/.jpg picture, or .yuv for raw YUYV bytes
  std::string camera = "top";
  std::string size = "640x480";
  std::vector<double> robot{-2.0, 0.0, 0.0};  // the camera's robot: x, y, heading on the field
  std::vector<double> ball{0.0, 0.0};         // empty: no ball
  std::vector<std::string> others;            // other robots as "x,y,heading,colour"
  double headYaw = 0.0, headPitch = 0.0, torsoHeight = 0.32;
  double exposure = 1.0, colourTemperature = 5000.0, noise = 2.0, blur = 0.0;
  std::uint64_t seed = 1;
};

int runRender(const RenderToolOptions& options, const std::string& configDir, std::ostream& out,
              std::ostream& err);

// The percepts as the tool writes them: balls [{u, v, radius_px, x, y, confidence}], lines,
// intersections, centre_circle, penalty_marks, goal_posts, robots, field_boundary.
nlohmann::json perceptsJson(const vision::CameraPercepts& percepts);
// Draws the percepts onto a copy of a BGR picture.
cv::Mat annotatePercepts(const cv::Mat& bgr, const vision::CameraPercepts& percepts);

}  // namespace splkit

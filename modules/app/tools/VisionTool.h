#pragma once

// `splkit vision IMAGE`: the vision pipeline on one image file (PNG/JPG, or raw YUYV), with the camera
// posed by hand, writing percepts as JSON and an annotated picture. How a team tunes vision on its own
// robot's images. `splkit vision DIR --annotations FILE`: the ball detector on a folder of images against
// COCO ball boxes (BallEvaluation.h), printing recall, precision, false positives per image, the centre
// error and the time per image. `splkit render`: one simulated camera image of a scene, for trying the tool
// (and for its tests) without a robot.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "modules/app/tools/BallEvaluation.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/Percepts.h"

namespace splkit {

struct VisionToolOptions {
  std::string image;           // an image file; with `annotations`, the folder the COCO file names are in
  std::string camera = "top";  // top | bottom
  std::string json;            // percepts file (with `annotations`: the evaluation); empty: none
  std::string annotate;        // annotated picture; empty: none
  std::string size;            // WxH of a raw YUYV file
  double headYaw = 0.0, headPitch = 0.0;
  double torsoHeight = 0.32, torsoRoll = 0.0, torsoPitch = 0.0;
  std::vector<double> fov;  // horizontal, vertical degrees; empty: the V4 spec's 60.9 x 47.6
  // Folder mode: evaluate against COCO ball boxes.
  std::string annotations;   // the COCO file; empty: one image
  std::string only = "all";  // all | held_back | training (the split's held_back list, or all but it)
  std::string split;         // the split file --only reads (config/vision/real_nao_split.yaml)
  std::string model;         // the ball classifier (config/vision/ball_classifier.txt); empty: found there
  bool posed = false;        // folder mode: the pipeline with the camera posed by the flags
  std::string annotateDir;   // a folder for each image with its boxes and detections drawn; empty: none
};

// Returns the process exit code; errors (unreadable or wrong images, impossible poses) go to `err`.
// With `annotations`, evaluates the folder instead (evaluateVisionFolder).
int runVision(const VisionToolOptions& options, std::ostream& out, std::ostream& err);

// The camera the pose flags describe (--camera, head and torso angles, --fov) for a picture of width x
// height. Throws ToolUsageError for a pose or --fov out of range, vision::ImageError "<what>: <reason>" for
// a size the pipeline cannot take (not 4:3, under 80x60).
vision::CameraModel posedCamera(const VisionToolOptions& options, int width, int height,
                                const std::string& what);

// The ball classifier file: --model, or config/vision/ball_classifier.txt.
std::string ballModelPath(const VisionToolOptions& options);
// The ball detector `splkit vision DIR --annotations` evaluates: poseFreeBallFinder with --model (the
// pictures of a data set come without their camera's pose), or with --posed the whole pipeline with the
// camera posed by the flags (a team's own pictures taken from one known pose). The one place to swap in
// another detector. Throws ToolUsageError for bad pose flags at once.
BallFinder defaultBallFinder(const VisionToolOptions& options);
// The whole VisionPipeline (reset before each picture, no tracking) with the camera posed from the
// flags and the classifier of `modelPath`, its balls as detections.
BallFinder posedBallFinder(const VisionToolOptions& options, const std::string& modelPath);
// The detector for pictures of unknown camera pose with the classifier of `modelPath`
// (BallDetector::detectInImage below the pose-free field boundary). Throws when the model is unusable.
BallFinder poseFreeBallFinder(const std::string& modelPath);

// Folder mode of runVision: reads the COCO file and the --only split, evaluates defaultBallFinder on the
// images, prints the table and writes --json and --annotate-dir. Throws (ToolUsageError for flags that
// do not fit together; CocoError, ConfigError, BallEvaluationError, vision::ImageError, OutputFileError).
void evaluateVisionFolder(const VisionToolOptions& options, std::ostream& out);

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

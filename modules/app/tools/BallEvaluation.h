#pragma once

// How well a ball detector does on a folder of images with COCO ball boxes (CocoAnnotations.h),
// whatever the detector is: it is a function from a BGR picture to balls. The rules (docs/vision.md,
// "Measuring on real images"), after COCO's evaluation but with a centre test instead of an IoU
// threshold, since a ball detector reports a centre and a radius, not a box:
// - Detections are taken best confidence first (ties in the detector's order). Each is matched to the
//   box, among those whose rectangle holds its centre (edges included), that is not matched yet and
//   counts (not difficult, not crowd), the nearest by centre; else to any ignored box that holds it;
//   else it is a false positive. A second detection in an already matched box is a false positive.
// - Difficult and crowd boxes are ignored: a miss of one is not counted, and the detections they hold
//   (any number) are neither right nor wrong.
// - Recall = found / counted balls; precision = found / (found + false positives); with nothing to find
//   (or nothing found) the quotient is taken as 1, since nothing was missed (or nothing was wrong).
// - The centre error is the distance from a found ball's detected centre to its box's centre, in px.
// - The time is the detector call alone (steady clock), not reading or decoding the file.

#include <array>
#include <functional>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "modules/app/tools/CocoAnnotations.h"

namespace splkit {

struct BallDetection {
  double u = 0, v = 0;  // centre, px
  double radius = 0;    // px
  double confidence = 0;
};

// A detector: every ball it sees in one picture. It may throw (an image it cannot take); the
// evaluation names the file.
using BallFinder = std::function<std::vector<BallDetection>(const cv::Mat& bgr)>;

// what() is "<file or image>: <reason>".
class BallEvaluationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class DetectionVerdict { Found, FalsePositive, Ignored };

struct ImageEvaluation {
  CocoImage image;  // its boxes included
  std::vector<BallDetection> detections;
  std::vector<DetectionVerdict> verdicts;  // per detection
  std::vector<int> boxOfDetection;         // per detection: the box it matched (index), -1 for none
  std::vector<int> detectionOfBox;         // per box: the first detection it matched, -1 for none
  double detectorMs = 0;

  bool missed(std::size_t box) const { return detectionOfBox[box] < 0 && !image.balls[box].ignored(); }
};

// Balls by their box's larger side: far (under 20 px), middle (20 to 40), near (40 and more).
struct SizeBin {
  const char* name;  // "under 20 px", "20-40 px", "over 40 px"
  double fromPx, toPx;
  int balls = 0, found = 0;
  double recall = 1;
};

struct BallEvaluation {
  std::vector<ImageEvaluation> images;
  int balls = 0;  // counted boxes (not difficult, not crowd)
  int ignoredBalls = 0;
  int found = 0, falsePositives = 0, ignoredDetections = 0;
  double recall = 1, precision = 1, falsePositivesPerImage = 0;
  double meanCentreErrorPx = 0, maxCentreErrorPx = 0;  // over found balls; 0 when none was found
  double msPerImage = 0, maxMs = 0;
  std::array<SizeBin, 3> sizes{{{"under 20 px", 0, 20}, {"20-40 px", 20, 40}, {"over 40 px", 40, 1e9}}};
};

struct BallEvaluationOptions {
  // File names (as in the COCO file) to evaluate; empty: every image. Names the set does not have are an
  // error.
  std::vector<std::string> only;
  // File names to leave out (after `only`).
  std::vector<std::string> except;
};

// The matching rules above on one image's boxes and detections (no files; what evaluateBalls uses).
ImageEvaluation matchBalls(const CocoImage& image, std::vector<BallDetection> detections);

// The figures over images already matched.
BallEvaluation summarise(std::vector<ImageEvaluation> images);

// Reads each selected image from imageDir / file_name through ImageInput (its limits and messages),
// checks its size against the COCO file, runs the detector on it and matches. Every file is checked to
// exist before the first is read, so a missing one stops the run at once. Throws BallEvaluationError
// (or vision::ImageError for an unreadable image, CocoError for an unknown name in the options).
BallEvaluation evaluateBalls(const CocoSet& set, const std::string& imageDir, const BallFinder& detector,
                             const BallEvaluationOptions& options = {});

}  // namespace splkit

#pragma once

// What `splkit vision DIR --annotations FILE` shows of a BallEvaluation: a table of the figures, one line
// per missed ball and per false positive, the same as JSON, and each image with its boxes and detections
// drawn.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <ostream>
#include <string>

#include "modules/app/tools/BallEvaluation.h"

namespace splkit {

// `title` says what was evaluated ("34 images of annotations.json"). Ends with the misses and false
// positives, one line each: "missed: images/x.png ball at (334, 210), 44x39 px".
void printBallEvaluation(std::ostream& out, const BallEvaluation& e, const std::string& title);

// recall, precision, false_positives_per_image, mean/max_centre_error_px, ms_per_image, max_ms, counts,
// sizes [{name, balls, found, recall}], images [{file, ms, detections [{u, v, radius, confidence, verdict,
// box}], missed [[x, y, w, h]]}].
nlohmann::json ballEvaluationJson(const BallEvaluation& e);

// A copy of `bgr` with the boxes (green: found, yellow: missed, grey: ignored) and the detections (blue:
// matched, red: false positive, grey: ignored) drawn.
cv::Mat annotateBallEvaluation(const cv::Mat& bgr, const ImageEvaluation& e);

// The annotated picture's name in --annotate-dir: the image's own name as a PNG ("images/x.jpg" ->
// "x.png"), or its whole relative path flattened ("a/x.png" -> "a_x.png") when `flatten` (two images
// share a name).
std::string annotatedName(const std::string& fileName, bool flatten);

}  // namespace splkit

#include "modules/app/tools/BallEvaluationReport.h"

#include <fmt/format.h>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

namespace splkit {

namespace {

const char* verdictName(DetectionVerdict v) {
  switch (v) {
    case DetectionVerdict::Found:
      return "found";
    case DetectionVerdict::FalsePositive:
      return "false_positive";
    case DetectionVerdict::Ignored:
      return "ignored";
  }
  return "?";
}

void printProblems(std::ostream& out, const BallEvaluation& e) {
  for (const ImageEvaluation& img : e.images) {
    for (std::size_t b = 0; b < img.image.balls.size(); ++b) {
      if (!img.missed(b)) continue;
      const CocoBox& box = img.image.balls[b];
      out << fmt::format("missed: {} ball at ({:.0f}, {:.0f}), {:.0f}x{:.0f} px\n", img.image.fileName,
                         box.centreX(), box.centreY(), box.width, box.height);
    }
    for (std::size_t d = 0; d < img.detections.size(); ++d) {
      if (img.verdicts[d] != DetectionVerdict::FalsePositive) continue;
      const BallDetection& det = img.detections[d];
      out << fmt::format("false positive: {} at ({:.0f}, {:.0f}), r {:.1f} px, confidence {:.2f}\n",
                         img.image.fileName, det.u, det.v, det.radius, det.confidence);
    }
  }
}

cv::Point pixel(double u, double v) {
  return {static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v))};
}

}  // namespace

void printBallEvaluation(std::ostream& out, const BallEvaluation& e, const std::string& title) {
  const int detections = e.found + e.falsePositives;
  out << title << ": " << e.balls << " balls";
  if (e.ignoredBalls > 0) out << " (and " << e.ignoredBalls << " difficult or crowd, ignored)";
  out << "\n";
  out << fmt::format("  {:<22} {:.3f}  ({} of {} balls)\n", "recall", e.recall, e.found, e.balls);
  out << fmt::format("  {:<22} {:.3f}  ({} of {} detections)\n", "precision", e.precision, e.found,
                     detections);
  out << fmt::format("  {:<22} {:.3f}  ({} in {} images)\n", "false positives/image",
                     e.falsePositivesPerImage, e.falsePositives, e.images.size());
  if (e.found > 0) {
    out << fmt::format("  {:<22} {:.1f} mean, {:.1f} max\n", "centre error (px)", e.meanCentreErrorPx,
                       e.maxCentreErrorPx);
  } else {
    out << fmt::format("  {:<22} -  (no ball found)\n", "centre error (px)");
  }
  out << fmt::format("  {:<22} {:.2f} mean, {:.2f} max\n", "detector (ms/image)", e.msPerImage, e.maxMs);
  std::string bins;
  for (const SizeBin& bin : e.sizes)
    bins += fmt::format("{}{} {}/{}", bins.empty() ? "" : ", ", bin.name, bin.found, bin.balls);
  out << fmt::format("  {:<22} {}\n", "found by size", bins);
  if (e.ignoredDetections > 0) {
    out << fmt::format("  {:<22} {}\n", "ignored detections", e.ignoredDetections);
  }
  printProblems(out, e);
}

nlohmann::json ballEvaluationJson(const BallEvaluation& e) {
  nlohmann::json j = {{"images", e.images.size()},
                      {"balls", e.balls},
                      {"ignored_balls", e.ignoredBalls},
                      {"found", e.found},
                      {"false_positives", e.falsePositives},
                      {"ignored_detections", e.ignoredDetections},
                      {"recall", e.recall},
                      {"precision", e.precision},
                      {"false_positives_per_image", e.falsePositivesPerImage},
                      {"mean_centre_error_px", e.meanCentreErrorPx},
                      {"max_centre_error_px", e.maxCentreErrorPx},
                      {"ms_per_image", e.msPerImage},
                      {"max_ms", e.maxMs}};
  j["sizes"] = nlohmann::json::array();
  for (const SizeBin& bin : e.sizes)
    j["sizes"].push_back(
        {{"name", bin.name}, {"balls", bin.balls}, {"found", bin.found}, {"recall", bin.recall}});
  j["per_image"] = nlohmann::json::array();
  for (const ImageEvaluation& img : e.images) {
    nlohmann::json im = {{"file", img.image.fileName}, {"ms", img.detectorMs}};
    im["detections"] = nlohmann::json::array();
    for (std::size_t d = 0; d < img.detections.size(); ++d) {
      const BallDetection& det = img.detections[d];
      im["detections"].push_back({{"u", det.u},
                                  {"v", det.v},
                                  {"radius", det.radius},
                                  {"confidence", det.confidence},
                                  {"verdict", verdictName(img.verdicts[d])},
                                  {"box", img.boxOfDetection[d]}});
    }
    im["missed"] = nlohmann::json::array();
    for (std::size_t b = 0; b < img.image.balls.size(); ++b) {
      const CocoBox& box = img.image.balls[b];
      if (img.missed(b)) im["missed"].push_back({box.x, box.y, box.width, box.height});
    }
    j["per_image"].push_back(std::move(im));
  }
  return j;
}

cv::Mat annotateBallEvaluation(const cv::Mat& bgr, const ImageEvaluation& e) {
  const cv::Scalar green(0, 255, 0), yellow(0, 255, 255), grey(160, 160, 160), blue(255, 0, 0),
      red(0, 0, 255);
  cv::Mat out = bgr.clone();
  const int thick = std::max(1, out.cols / 320);
  for (std::size_t b = 0; b < e.image.balls.size(); ++b) {
    const CocoBox& box = e.image.balls[b];
    const cv::Scalar colour = box.ignored() ? grey : e.missed(b) ? yellow : green;
    cv::rectangle(out, pixel(box.x, box.y), pixel(box.x + box.width, box.y + box.height), colour, thick);
  }
  for (std::size_t d = 0; d < e.detections.size(); ++d) {
    const BallDetection& det = e.detections[d];
    const cv::Scalar colour = e.verdicts[d] == DetectionVerdict::Found           ? blue
                              : e.verdicts[d] == DetectionVerdict::FalsePositive ? red
                                                                                 : grey;
    // Radii beyond the picture say nothing more and could overflow OpenCV's fixed-point drawing.
    const double radius = std::clamp(det.radius, 2.0, static_cast<double>(out.cols + out.rows));
    const double u = std::clamp(det.u, -1.0 * out.cols, 2.0 * out.cols);
    const double v = std::clamp(det.v, -1.0 * out.rows, 2.0 * out.rows);
    cv::circle(out, pixel(u, v), static_cast<int>(std::lround(radius)), colour, thick);
    cv::drawMarker(out, pixel(u, v), colour, cv::MARKER_CROSS, 6 * thick, thick);
  }
  return out;
}

std::string annotatedName(const std::string& fileName, bool flatten) {
  const std::filesystem::path p(fileName);
  if (!flatten) return p.stem().string() + ".png";
  std::string flat = (p.parent_path() / p.stem()).string();
  std::replace(flat.begin(), flat.end(), '/', '_');
  return flat + ".png";
}

}  // namespace splkit

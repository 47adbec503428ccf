#include "modules/app/tools/BallEvaluation.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>

#include "framework/BoundedFile.h"
#include "modules/app/tools/ImageInput.h"

namespace splkit {

namespace {

// The nearest (by centre) box holding (u, v) that `eligible` accepts; -1 for none.
template <class Eligible>
int nearestHoldingBox(const CocoImage& image, const BallDetection& d, Eligible eligible) {
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < image.balls.size(); ++b) {
    const CocoBox& box = image.balls[b];
    if (!box.contains(d.u, d.v) || !eligible(b)) continue;
    const double distance = std::hypot(d.u - box.centreX(), d.v - box.centreY());
    if (distance < bestDistance) {
      best = static_cast<int>(b);
      bestDistance = distance;
    }
  }
  return best;
}

double largerSide(const CocoBox& box) {
  return std::max(box.width, box.height);
}

void countSizes(BallEvaluation& e, const ImageEvaluation& img) {
  for (std::size_t b = 0; b < img.image.balls.size(); ++b) {
    const CocoBox& box = img.image.balls[b];
    if (box.ignored()) continue;
    for (SizeBin& bin : e.sizes) {
      if (largerSide(box) >= bin.fromPx && largerSide(box) < bin.toPx) {
        ++bin.balls;
        if (img.detectionOfBox[b] >= 0) ++bin.found;
      }
    }
  }
}

void checkDetections(const std::string& path, const std::vector<BallDetection>& detections) {
  for (const BallDetection& d : detections) {
    if (!std::isfinite(d.u) || !std::isfinite(d.v) || !std::isfinite(d.radius) ||
        !std::isfinite(d.confidence)) {
      throw BallEvaluationError(path +
                                ": the ball detector returned a ball with a number that is not finite");
    }
  }
}

std::vector<BallDetection> timedDetection(const std::string& path, const BallFinder& detector,
                                          const cv::Mat& bgr, double& ms) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<BallDetection> detections;
  try {
    detections = detector(bgr);
  } catch (const cv::Exception&) {
    // OpenCV's text names its own source files, not the user's.
    throw BallEvaluationError(path + ": the ball detector could not process this image");
  } catch (const std::bad_alloc&) {
    throw BallEvaluationError(path + ": out of memory in the ball detector");
  } catch (const std::exception& e) {
    throw BallEvaluationError(path + ": " + e.what());
  }
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  checkDetections(path, detections);
  return detections;
}

CocoSet selected(const CocoSet& set, const BallEvaluationOptions& options) {
  CocoSet out = set;
  if (!options.only.empty()) out = selectImages(out, options.only, true, "the images to evaluate");
  if (!options.except.empty()) out = selectImages(out, options.except, false, "the images to leave out");
  return out;
}

}  // namespace

ImageEvaluation matchBalls(const CocoImage& image, std::vector<BallDetection> detections) {
  ImageEvaluation e;
  e.image = image;
  e.detections = std::move(detections);
  const std::size_t n = e.detections.size();
  e.verdicts.assign(n, DetectionVerdict::FalsePositive);
  e.boxOfDetection.assign(n, -1);
  e.detectionOfBox.assign(image.balls.size(), -1);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return e.detections[a].confidence > e.detections[b].confidence;
  });
  for (const std::size_t d : order) {
    const BallDetection& det = e.detections[d];
    int box = nearestHoldingBox(
        image, det, [&](std::size_t b) { return !image.balls[b].ignored() && e.detectionOfBox[b] < 0; });
    DetectionVerdict verdict = DetectionVerdict::Found;
    if (box < 0) {
      box = nearestHoldingBox(image, det, [&](std::size_t b) { return image.balls[b].ignored(); });
      verdict = DetectionVerdict::Ignored;
    }
    if (box < 0) continue;
    e.verdicts[d] = verdict;
    e.boxOfDetection[d] = box;
    if (e.detectionOfBox[static_cast<std::size_t>(box)] < 0) {
      e.detectionOfBox[static_cast<std::size_t>(box)] = static_cast<int>(d);
    }
  }
  return e;
}

BallEvaluation summarise(std::vector<ImageEvaluation> images) {
  BallEvaluation e;
  e.images = std::move(images);
  double errorSum = 0, msSum = 0;
  for (const ImageEvaluation& img : e.images) {
    for (std::size_t d = 0; d < img.detections.size(); ++d) {
      if (img.verdicts[d] == DetectionVerdict::FalsePositive) ++e.falsePositives;
      if (img.verdicts[d] == DetectionVerdict::Ignored) ++e.ignoredDetections;
      if (img.verdicts[d] != DetectionVerdict::Found) continue;
      const CocoBox& box = img.image.balls[static_cast<std::size_t>(img.boxOfDetection[d])];
      const double error =
          std::hypot(img.detections[d].u - box.centreX(), img.detections[d].v - box.centreY());
      ++e.found;
      errorSum += error;
      e.maxCentreErrorPx = std::max(e.maxCentreErrorPx, error);
    }
    for (const CocoBox& box : img.image.balls)
      ++(box.ignored() ? e.ignoredBalls : e.balls);
    countSizes(e, img);
    msSum += img.detectorMs;
    e.maxMs = std::max(e.maxMs, img.detectorMs);
  }
  const auto ratio = [](int num, int den) { return den > 0 ? static_cast<double>(num) / den : 1.0; };
  e.recall = ratio(e.found, e.balls);
  e.precision = ratio(e.found, e.found + e.falsePositives);
  e.falsePositivesPerImage = e.images.empty() ? 0.0 : static_cast<double>(e.falsePositives) / e.images.size();
  e.meanCentreErrorPx = e.found > 0 ? errorSum / e.found : 0.0;
  e.msPerImage = e.images.empty() ? 0.0 : msSum / e.images.size();
  for (SizeBin& bin : e.sizes)
    bin.recall = ratio(bin.found, bin.balls);
  return e;
}

BallEvaluation evaluateBalls(const CocoSet& all, const std::string& imageDir, const BallFinder& detector,
                             const BallEvaluationOptions& options) {
  const CocoSet set = selected(all, options);
  const auto pathOf = [&](const CocoImage& img) {
    return (std::filesystem::path(imageDir) / img.fileName).string();
  };
  for (const CocoImage& img : set.images) {
    if (const std::string reason = unreadableReason(pathOf(img)); !reason.empty()) {
      throw BallEvaluationError(fmt::format("{}: {} (listed in {})", pathOf(img), reason, set.file));
    }
  }
  std::vector<ImageEvaluation> results;
  results.reserve(set.images.size());
  for (const CocoImage& img : set.images) {
    const std::string path = pathOf(img);
    const LoadedImage loaded = loadVisionImage(path, "");
    if (loaded.width != img.width || loaded.height != img.height) {
      throw BallEvaluationError(fmt::format("{}: {}x{}, but {} says {}x{}", path, loaded.width, loaded.height,
                                            set.file, img.width, img.height));
    }
    double ms = 0;
    std::vector<BallDetection> detections = timedDetection(path, detector, loaded.bgr, ms);
    results.push_back(matchBalls(img, std::move(detections)));
    results.back().detectorMs = ms;
  }
  return summarise(std::move(results));
}

}  // namespace splkit

// BallDetector's learned half (BallDetector.h): candidates judged by the patch classifier, with a camera
// pose (detect) or without one (detectInImage).

#include <algorithm>
#include <cmath>

#include "perception/vision/BallDetector.h"
#include "perception/vision/BallVerification.h"

namespace splkit::vision {

namespace {

// Accepted windows, one per ball: a window overlapping an accepted one replaces it when it scores
// higher, else is dropped. A ball the colour detector fitted keeps its circle (it is more exact than a
// window's grid position) and takes the higher score.
void keepBest(std::vector<BallPercept>& out, std::vector<bool>& fitted, const Eigen::Vector2d& centre,
              double radius, double p, bool fit) {
  for (std::size_t i = 0; i < out.size(); ++i) {
    BallPercept& b = out[i];
    if ((b.pixel - centre).norm() < std::max(b.radiusPx, radius)) {
      if (p > b.confidence && !fitted[i]) b.pixel = centre, b.radiusPx = radius;
      b.confidence = std::max(b.confidence, p);
      return;
    }
  }
  fitted.push_back(fit);
  BallPercept b;
  b.pixel = centre;
  b.radiusPx = radius;
  b.confidence = p;
  out.push_back(b);
}

// The candidates the classifier accepts, one per ball; the first `fittedCount` are the colour
// detector's fitted balls and need only `minFitted`, the others `minFree`.
std::vector<BallPercept> accepted(const YuyvView& image, const BallClassifier& classifier,
                                  const std::vector<BallCandidate>& candidates, std::size_t fittedCount,
                                  double minFitted, double minFree) {
  std::vector<BallPercept> out;
  std::vector<bool> fitted;
  PatchFeatures f;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const BallCandidate& c = candidates[i];
    if (!ballPatchFeatures(image, c.centre, c.radius, f)) continue;
    const double p = classifier.probability(f);
    const bool fit = i < fittedCount;
    if (p >= (fit ? minFitted : minFree)) keepBest(out, fitted, c.centre, c.radius, p, fit);
  }
  return out;
}

void byConfidence(std::vector<BallPercept>& balls) {
  std::stable_sort(balls.begin(), balls.end(),
                   [](const BallPercept& a, const BallPercept& b) { return a.confidence > b.confidence; });
}

}  // namespace

std::vector<BallPercept> BallDetector::judge(const YuyvView& image, const CameraModel& camera,
                                             const FieldBoundaryPercept& boundary, const BodyMask* bodyMask,
                                             const std::vector<BallPercept>& colourBalls) const {
  CandidateContext context;
  context.expectedRadius = [&](double u, double v) {
    return detail::expectedRadius(camera, {u, v}, params_.radius, params_.maxDistance);
  };
  context.upperLimit = [&](double u) {
    const double limit = boundary.points.empty() ? camera.horizonV(u) : boundary.vAt(u);
    return std::isfinite(limit) ? limit : (limit > 0 ? image.height : 0.0);
  };
  if (bodyMask && !bodyMask->empty()) {
    context.masked = [bodyMask](int u, int v) { return v >= bodyMask->firstMaskedRow(u); };
  }
  std::vector<BallCandidate> candidates;
  for (const BallPercept& b : colourBalls)
    candidates.push_back({b.pixel, b.radiusPx, 1.0});
  const std::size_t fittedCount = candidates.size();  // judged first, so that their circles stand
  if (params_.colourFree) {
    for (const BallCandidate& c : findBallCandidates(image, params_.candidates, context))
      candidates.push_back(c);
  }
  std::vector<BallPercept> placed;
  for (BallPercept& b : accepted(image, *classifier_, candidates, fittedCount, params_.minProbabilityFitted,
                                 params_.minProbability)) {
    const auto g = camera.pixelToGround(b.pixel, params_.radius);
    if (!g || g->norm() > params_.maxDistance) continue;
    b.position = *g;
    b.covariance = camera.groundCovariance(b.pixel, params_.pixelSigma, params_.tiltSigma, params_.radius);
    placed.push_back(b);
  }
  byConfidence(placed);
  return placed;
}

std::vector<BallPercept> BallDetector::detectInImage(const YuyvView& image,
                                                     const FieldBoundaryPercept& boundary) const {
  if (!classifier_ || !classifier_->loaded() || image.empty()) return {};
  CandidateContext context;
  if (!boundary.points.empty()) context.upperLimit = [&](double u) { return boundary.vAt(u); };
  std::vector<BallPercept> out =
      accepted(image, *classifier_, findBallCandidates(image, params_.candidates, context), 0,
               params_.minProbability, params_.minProbability);
  byConfidence(out);
  return out;
}

}  // namespace splkit::vision

// BallDetector's learned half (BallDetector.h): candidates judged by the patch classifier, with a camera
// pose (detect) or without one (detectInImage).

#include <algorithm>
#include <cmath>

#include "perception/vision/BallDetector.h"
#include "perception/vision/BallRefinement.h"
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

// The candidates the classifier accepts, one per ball: the colour detector's fitted balls need only
// `minFitted` and keep their circles; the colour-free candidates are refined (BallRefinement.h) and need
// `minFree`.
std::vector<BallPercept> accepted(const YuyvView& image, const BallClassifier& classifier,
                                  const std::vector<BallCandidate>& fittedBalls,
                                  const std::vector<BallCandidate>& freeCandidates, const BallParameters& p) {
  std::vector<BallPercept> out;
  std::vector<bool> fitted;
  for (const JudgedCandidate& j : judgeCandidates(image, classifier, fittedBalls, 2.0))
    if (j.probability >= p.minProbabilityFitted)
      keepBest(out, fitted, j.window.centre, j.window.radius, j.probability, true);
  for (const JudgedCandidate& j : judgeCandidates(image, classifier, freeCandidates, p.refineGate))
    if (j.probability >= p.minProbability)
      keepBest(out, fitted, j.window.centre, j.window.radius, j.probability, false);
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
  std::vector<BallCandidate> fittedBalls;  // judged first, so that their circles stand
  for (const BallPercept& b : colourBalls)
    fittedBalls.push_back({b.pixel, b.radiusPx, 1.0});
  const std::vector<BallCandidate> free = params_.colourFree
                                              ? findBallCandidates(image, params_.candidates, context)
                                              : std::vector<BallCandidate>{};
  std::vector<BallPercept> placed;
  for (BallPercept& b : accepted(image, *classifier_, fittedBalls, free, params_)) {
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
      accepted(image, *classifier_, {}, findBallCandidates(image, params_.candidates, context), params_);
  byConfidence(out);
  return out;
}

}  // namespace splkit::vision

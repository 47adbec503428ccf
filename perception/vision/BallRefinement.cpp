#include "perception/vision/BallRefinement.h"

#include "perception/vision/BallPatch.h"

namespace splkit::vision {

namespace {

constexpr double kScales[] = {0.8, 0.9, 1.0, 1.12, 1.25};
constexpr double kShifts[] = {-0.2, 0.0, 0.2};  // of the radius

JudgedCandidate refined(const YuyvView& image, const BallClassifier& classifier, const JudgedCandidate& start,
                        PatchFeatures& f) {
  JudgedCandidate best = start;
  const BallCandidate& c = start.window;
  for (double s : kScales) {
    for (double dy : kShifts) {
      for (double dx : kShifts) {
        if (s == 1.0 && dx == 0.0 && dy == 0.0) continue;  // the candidate itself: already judged
        const Eigen::Vector2d centre = c.centre + c.radius * Eigen::Vector2d(dx, dy);
        if (!ballPatchFeatures(image, centre, c.radius * s, f)) continue;
        const double p = classifier.probability(f);
        if (p > best.probability) best = {{centre, c.radius * s, c.score}, p};
      }
    }
  }
  return best;
}

}  // namespace

std::vector<JudgedCandidate> judgeCandidates(const YuyvView& image, const BallClassifier& classifier,
                                             const std::vector<BallCandidate>& candidates, double gate) {
  std::vector<JudgedCandidate> out;
  PatchFeatures f;
  for (const BallCandidate& c : candidates) {
    if (!ballPatchFeatures(image, c.centre, c.radius, f)) continue;
    JudgedCandidate j{c, classifier.probability(f)};
    out.push_back(j.probability >= gate ? refined(image, classifier, j, f) : j);
  }
  return out;
}

}  // namespace splkit::vision

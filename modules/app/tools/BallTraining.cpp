#include "modules/app/tools/BallTraining.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "field/FieldDescription.h"
#include "framework/Random.h"
#include "modules/app/tools/ImageInput.h"
#include "modules/sim/CameraRenderer.h"
#include "perception/vision/BallCandidates.h"
#include "perception/vision/BallRefinement.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/FieldBoundary.h"

namespace splkit {

namespace {

using vision::BallCandidate;
using vision::PatchFeatures;

void addSample(PatchSet& set, const PatchFeatures& f, bool ball) {
  set.x.insert(set.x.end(), f.begin(), f.end());
  set.y.push_back(ball ? 1 : 0);
  set.w.push_back(1.0f);
  set.real.push_back(set.addingReal ? 1 : 0);
}

// A ball's patch changed the ways a detector's candidate and the light would change it.
vision::PatchSampling augmentation(Random& rng) {
  vision::PatchSampling s;
  s.angle = rng.uniform(-std::numbers::pi, std::numbers::pi);
  s.mirror = rng.next() % 2 == 1;
  s.gain = rng.uniform(0.6, 1.3);
  s.offset = rng.uniform(-30.0, 30.0);
  return s;
}

// Augmented copies of one labelled ball: centre moved by up to 15 % of the radius, radius by -15..+20 %.
}  // namespace

int addBallPatches(const vision::YuyvView& view, const Eigen::Vector2d& centre, double radius, int copies,
                   Random& rng, PatchSet& set) {
  int added = 0;
  PatchFeatures f;
  for (int k = 0; k < copies; ++k) {
    const Eigen::Vector2d c =
        centre + radius * Eigen::Vector2d(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15));
    const double r = radius * rng.uniform(0.85, 1.2);
    if (vision::ballPatchFeatures(view, c, r, f, k == 0 ? vision::PatchSampling{} : augmentation(rng))) {
      addSample(set, f, true), ++added;
    }
  }
  return added;
}

namespace {

bool nearAny(const std::vector<cv::Rect2d>& boxes, const BallCandidate& c) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const cv::Rect2d& b) {
    const cv::Rect2d grown(b.x - 0.25 * b.width, b.y - 0.25 * b.height, 1.5 * b.width, 1.5 * b.height);
    return grown.contains(cv::Point2d(c.centre.x(), c.centre.y()));
  });
}

// The candidates of one image: those on a ball are positives, those near a ball but not on it are left
// out (half a ball is neither), all others are negatives, each also mirrored.
}  // namespace

void addCandidatePatches(const vision::YuyvView& view, const std::vector<BallCandidate>& cands,
                         const std::vector<cv::Rect2d>& balls, const std::vector<cv::Rect2d>& ignore,
                         Random& rng, PatchSet& set, int& positives, int& negatives) {
  PatchFeatures f;
  for (const BallCandidate& c : cands) {
    const bool ball = std::any_of(balls.begin(), balls.end(), [&](const cv::Rect2d& b) {
      return candidateIsBall(b, c.centre.x(), c.centre.y(), c.radius);
    });
    if (!ball && (nearAny(balls, c) || nearAny(ignore, c))) continue;
    for (int k = 0; k < (ball ? 8 : 4); ++k) {
      vision::PatchSampling s = k == 0 ? vision::PatchSampling{} : augmentation(rng);
      if (!vision::ballPatchFeatures(view, c.centre, c.radius, f, s)) continue;
      addSample(set, f, ball);
      ++(ball ? positives : negatives);
    }
  }
}

bool candidateIsBall(const cv::Rect2d& box, double u, double v, double radius) {
  const double boxRadius = 0.5 * std::max(box.width, box.height);
  return u >= box.x && u <= box.x + box.width && v >= box.y && v <= box.y + box.height &&
         radius <= 1.6 * boxRadius && radius >= boxRadius / 1.6;
}

void addRealPatches(const std::vector<LabelledImage>& images, const BallTrainingOptions& o, PatchSet& set) {
  Random rng(o.seed * 7919 + 1);
  set.addingReal = true;
  vision::BallCandidateParameters params;
  params.maxCandidates = 400;  // more negatives than detection looks at: the hard ones are rare
  for (const LabelledImage& image : images) {
    const LoadedImage loaded = loadVisionImage(image.path, "");
    const vision::YuyvView view(loaded.yuyv.data(), loaded.width, loaded.height);
    for (const cv::Rect2d& b : image.balls) {
      const Eigen::Vector2d centre(b.x + 0.5 * b.width, b.y + 0.5 * b.height);
      set.realPositives +=
          addBallPatches(view, centre, 0.5 * std::max(b.width, b.height), o.augmentPerBall, rng, set);
    }
    const vision::FieldBoundaryPercept boundary = vision::fieldBoundaryWithoutPose(view);
    vision::CandidateContext context;
    if (!boundary.points.empty()) context.upperLimit = [&](double u) { return boundary.vAt(u); };
    addCandidatePatches(view, vision::findBallCandidates(view, params, context), image.balls, image.ignore,
                        rng, set, set.realPositives, set.realNegatives);
  }
  set.addingReal = false;
}

namespace {

// A refined window that is neither on nor near a ball or an ignored box (the same rule as for the
// candidates' negatives; near covers on: the grown box holds the box).
bool hardNegative(const vision::JudgedCandidate& j, const LabelledImage& image) {
  return !nearAny(image.balls, j.window) && !nearAny(image.ignore, j.window);
}

}  // namespace

int addImageHardNegatives(const vision::YuyvView& view, const LabelledImage& truth,
                          const vision::BallClassifier& model, const BallTrainingOptions& o, Random& rng,
                          PatchSet& set) {
  vision::BallCandidateParameters params;
  params.maxCandidates = 400;  // beyond what detection looks at: the next image's ball may rank lower
  const vision::FieldBoundaryPercept boundary = vision::fieldBoundaryWithoutPose(view);
  vision::CandidateContext context;
  if (!boundary.points.empty()) context.upperLimit = [&](double u) { return boundary.vAt(u); };
  int mined = 0;
  PatchFeatures f;
  for (const vision::JudgedCandidate& j : vision::judgeCandidates(
           view, model, vision::findBallCandidates(view, params, context), o.miningGate)) {
    if (j.probability < o.miningGate || !hardNegative(j, truth)) continue;
    ++mined;
    for (int k = 0; k < 4; ++k) {
      if (!vision::ballPatchFeatures(view, j.window.centre, j.window.radius, f,
                                     k == 0 ? vision::PatchSampling{} : augmentation(rng)))
        continue;
      addSample(set, f, false);
      ++(set.addingReal ? set.realNegatives : set.renderedNegatives), ++set.minedNegatives;
    }
  }
  return mined;
}

int addHardNegatives(const std::vector<LabelledImage>& images, const vision::BallClassifier& model,
                     const BallTrainingOptions& o, PatchSet& set) {
  Random rng(o.seed * 6151 + static_cast<std::uint64_t>(set.minedNegatives) + 5);
  const bool wasReal = std::exchange(set.addingReal, true);
  int mined = 0;
  for (const LabelledImage& image : images) {
    const LoadedImage loaded = loadVisionImage(image.path, "");
    mined += addImageHardNegatives(vision::YuyvView(loaded.yuyv.data(), loaded.width, loaded.height), image,
                                   model, o, rng, set);
  }
  set.addingReal = wasReal;
  return mined;
}

vision::BallClassifier trainWithMining(PatchSet& set, const std::vector<LabelledImage>& images,
                                       const FieldDescription& field, const BallTrainingOptions& o) {
  vision::BallClassifier model = trainBallClassifier(set, o);
  for (int round = 0; round < o.miningRounds; ++round) {
    const int mined =
        addHardNegatives(images, model, o, set) + addRenderedHardNegatives(field, model, o, set);
    if (mined == 0) break;
    model = trainBallClassifier(set, o);
  }
  return model;
}

}  // namespace splkit

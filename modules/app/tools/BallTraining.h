#pragma once

// `splkit train-ball`: the ball classifier (perception/vision/BallClassifier.h) trained from patches of
// real NAO images with ball boxes (../shared/data/real-nao, its training part only) plus patches of
// rendered frames. Positives are the labelled balls, augmented (turned, mirrored, moved and rescaled a
// little, brightness changed) and the detector's own candidates on them; negatives are every other
// candidate the detector proposes on the same images (robots, lines, penalty marks, feet, spectators).
// Seeded and single-threaded: the same files and seed give the same model bytes (docs/vision-real.md).

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "framework/Random.h"
#include "perception/vision/BallCandidates.h"
#include "perception/vision/BallClassifier.h"

namespace splkit {

struct FieldDescription;

// One labelled image: its path and ball boxes (x, y, w, h in pixels); `ignore` boxes (COCO "difficult")
// give neither positives nor negatives.
struct LabelledImage {
  std::string path;
  std::vector<cv::Rect2d> balls;
  std::vector<cv::Rect2d> ignore;
};

struct BallTrainingOptions {
  std::uint64_t seed = 21;
  int augmentPerBall = 160;        // augmented copies of each real ball
  int renderedFrames = 1200;       // rendered frames (a ball in most of them)
  int members = 3;                 // perceptrons in the ensemble, from seeds mlp.seed, mlp.seed + 1, ...
  int miningRounds = 2;            // retrainings with the hard negatives the last model let through
  double miningGate = 0.3;         // a window the last model scores this high is mined (when not a ball)
  int miningRenderedFrames = 400;  // the first of the rendered frames, mined too
  vision::MlpTrainingOptions mlp;
};

struct PatchSet {
  std::vector<float> x;  // kPatchFeatures per sample
  std::vector<std::uint8_t> y;
  std::vector<float> w;
  std::vector<std::uint8_t> real;  // 1: from a real image, 0: rendered
  bool addingReal = false;         // what addRealPatches is doing
  int realPositives = 0, realNegatives = 0, renderedPositives = 0, renderedNegatives = 0;
  int minedNegatives = 0;  // of the negatives: hard ones (addHardNegatives, addRenderedHardNegatives)
  std::size_t size() const { return y.size(); }
};

// The patches of the real images: labelled balls (augmented) and the candidates on them.
void addRealPatches(const std::vector<LabelledImage>& images, const BallTrainingOptions& options,
                    PatchSet& set);
// The patches of rendered frames (seeded scenes: a ball at 0.3-6 m, robots, varied imaging).
void addRenderedPatches(const FieldDescription& field, const BallTrainingOptions& options, PatchSet& set);
// Weighs the four groups (real or rendered, ball or not) by fixed shares, whatever their sizes, so that
// the many rendered patches do not drown the few real ones; then trains.
vision::BallClassifier trainBallClassifier(PatchSet& set, const BallTrainingOptions& options);
// Hard negatives: on each real image, the windows the pose-free detector reaches with `model` (its
// candidates, refined as BallRefinement.h refines them) that score at least options.miningGate and are
// neither a ball nor near one, each with augmented copies. Each returns how many windows it mined.
int addHardNegatives(const std::vector<LabelledImage>& images, const vision::BallClassifier& model,
                     const BallTrainingOptions& options, PatchSet& set);
// The same on the first options.miningRenderedFrames rendered frames (those addRenderedPatches drew).
int addRenderedHardNegatives(const FieldDescription& field, const vision::BallClassifier& model,
                             const BallTrainingOptions& options, PatchSet& set);
// One image's hard negatives (`truth` gives its balls and ignored boxes; its path is not read).
int addImageHardNegatives(const vision::YuyvView& view, const LabelledImage& truth,
                          const vision::BallClassifier& model, const BallTrainingOptions& options,
                          Random& rng, PatchSet& set);
// trainBallClassifier, then options.miningRounds times: mine the real images and the rendered frames
// with the model, and train again on everything.
vision::BallClassifier trainWithMining(PatchSet& set, const std::vector<LabelledImage>& images,
                                       const FieldDescription& field, const BallTrainingOptions& options);

// Augmented copies of one ball (centre and radius in pixels) into `set`; returns how many.
int addBallPatches(const vision::YuyvView& view, const Eigen::Vector2d& centre, double radius, int copies,
                   Random& rng, PatchSet& set);
// One image's candidates: those on a ball are positives (and augmented), those near a ball or an ignored
// box are left out (half a ball is neither), all others are negatives (and mirrored).
void addCandidatePatches(const vision::YuyvView& view, const std::vector<vision::BallCandidate>& candidates,
                         const std::vector<cv::Rect2d>& balls, const std::vector<cv::Rect2d>& ignore,
                         Random& rng, PatchSet& set, int& positives, int& negatives);

// Ball boxes of a candidate list on one image: whether a candidate at `centre` with `radius` is that
// ball (its centre inside the box, its size within a factor 1.6 of the box's).
bool candidateIsBall(const cv::Rect2d& box, double u, double v, double radius);

}  // namespace splkit

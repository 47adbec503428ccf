#pragma once

// The ball (SPEC 2): candidates from colour (white and black blobs on green, below the field boundary)
// checked by shape (a circle fitted to the candidate's edge, its radius against the radius a ball on the
// ground would have there). Between full detections the ball is tracked by comparing the histogram of
// the image patch around its last position; a full detection runs at regular intervals to bound drift.

#include <memory>
#include <optional>
#include <vector>

#include "framework/Fields.h"
#include "perception/vision/BallCandidates.h"
#include "perception/vision/BallClassifier.h"
#include "perception/vision/BodyMask.h"
#include "perception/vision/CameraModel.h"
#include "perception/vision/FieldColour.h"
#include "perception/vision/Percepts.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct BallParameters {
  double radius = 0.05;
  double maxDistance = 8.0;    // m; candidates farther away are not considered
  double minConfidence = 0.5;  // percepts below it are dropped
  // The classifier's probability a ball needs (docs/vision-real.md): a ball the colour detector fitted
  // (two cues agree) needs less than a colour-free candidate alone.
  double minProbabilityFitted = 0.5;
  double minProbability = 0.95;
  // A colour-free candidate scoring at least this is moved to the best window near it (BallRefinement.h).
  double refineGate = 0.3;
  // Colour-free candidates (BallCandidates) also with a camera pose. Off by default: on rendered frames
  // they cost false balls (0.010 of the frames without a ball against 0.000) and on real images they
  // found no held-back ball (docs/vision-real.md); without a pose (detectInImage) they are all there is.
  bool colourFree = false;
  BallCandidateParameters candidates;
  int redetectInterval = 5;    // frames between full detections while tracking
  double minSimilarity = 0.6;  // histogram correlation a tracked patch must keep
  double pixelSigma = 1.5;     // for covariances
  double tiltSigma = 0.01;

  // The tunables (framework/Fields.h); the radius is the field's ball, not a tunable.
  template <class V>
  void visit(V&& v) const {
    v("max_distance", maxDistance, within(0.5, 50.0, "m; farther ball candidates are not considered"));
    v("min_confidence", minConfidence, within(0.0, 1.0, "percepts below it are dropped"));
    v("min_probability", minProbability,
      within(0.0, 1.0, "the ball classifier's probability a colour-free candidate needs"));
    v("min_probability_fitted", minProbabilityFitted,
      within(0.0, 1.0, "the ball classifier's probability a ball the colour detector fitted needs"));
    v("refine_gate", refineGate,
      within(0.0, 2.0,
             "a colour-free candidate scoring this is searched for its best window; above 1: none"));
    v("colour_free", colourFree,
      described("colour-free candidates judged by the classifier, with a pose too"));
    v("candidates", candidates, described("where a ball might be, before the classifier"));
    v("redetect_interval", redetectInterval,
      within(1, 1000, "frames between full detections while tracking"));
    v("min_similarity", minSimilarity, within(0.0, 1.0, "histogram correlation a tracked patch must keep"));
    v("pixel_sigma", pixelSigma, within(0.0, 50.0, "px; pixel noise for covariances"));
    v("tilt_sigma", tiltSigma, within(0.0, 0.5, "rad; camera tilt uncertainty for covariances"));
  }
};

// A stand-in for the field boundary when none is given (an empty FieldBoundaryPercept): the top of the
// green below the horizon in `columns` columns, bridged by its convex hull so that robots and balls in
// front of the carpet's edge do not dent it. Used by the ball and robot detectors.
FieldBoundaryPercept greenTopBoundary(const YuyvView& image, const CameraModel& camera,
                                      const FieldColour& colour, int columns = 32);

class BallDetector {
 public:
  explicit BallDetector(const BallParameters& params = {},
                        std::shared_ptr<const BallClassifier> classifier = nullptr);
  // Full detection: every ball found, best first. With a classifier, the colour detector's balls (and,
  // with colourFree, the colour-free candidates, sized for the camera's pose, below the boundary, off the
  // own body) are judged by it; without one, the colour detector's balls stand.
  std::vector<BallPercept> detect(const YuyvView& image, const CameraModel& camera, const FieldColour& colour,
                                  const FieldBoundaryPercept& boundary,
                                  const BodyMask* bodyMask = nullptr) const;
  // For an image whose camera pose is unknown: candidates of every size below the boundary (none: the
  // whole image) judged by the classifier, percepts in pixels only (position and covariance unset),
  // best first. Empty without a classifier.
  std::vector<BallPercept> detectInImage(const YuyvView& image,
                                         const FieldBoundaryPercept& boundary = {}) const;
  const BallParameters& parameters() const { return params_; }
  const BallClassifier* classifier() const { return classifier_.get(); }

 private:
  std::vector<BallPercept> detectByColour(const YuyvView& image, const CameraModel& camera,
                                          const FieldColour& colour,
                                          const FieldBoundaryPercept& boundary) const;
  std::vector<BallPercept> judge(const YuyvView& image, const CameraModel& camera,
                                 const FieldBoundaryPercept& boundary, const BodyMask* bodyMask,
                                 const std::vector<BallPercept>& colourBalls) const;

  BallParameters params_;
  std::shared_ptr<const BallClassifier> classifier_;
};

// One tracker per camera: keeps the last ball's patch histogram between frames.
class BallTracker {
 public:
  explicit BallTracker(const BallParameters& params = {});
  // Runs the detector when due (every redetectInterval frames, or when there is no track), otherwise
  // searches near the last ball by histogram comparison; returns the balls of this frame, best first.
  std::vector<BallPercept> update(const YuyvView& image, const CameraModel& camera, const FieldColour& colour,
                                  const FieldBoundaryPercept& boundary, const BallDetector& detector,
                                  const BodyMask* bodyMask = nullptr);
  void reset();
  bool tracking() const;

 private:
  struct State;
  BallParameters params_;
  std::shared_ptr<State> state_;
};

}  // namespace splkit::vision

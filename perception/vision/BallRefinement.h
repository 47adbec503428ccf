#pragma once

// Candidates judged by the ball classifier, each that looks at all like a ball moved to the best window
// near it. The colour-free candidates lie on a coarse grid (half resolution, radii 1.25 apart) and the
// classifier is sharper than that grid: a window a fifth of a radius off the ball, or a size step too
// large, scores far lower than the window on it (hulks_seg_00326: 0.52 against 0.99). Training mines its
// hard negatives with the same search (modules/app/tools/BallTraining.h), so that what detection finds by
// searching is what the classifier has learnt to refuse.

#include <vector>

#include "perception/vision/BallCandidates.h"
#include "perception/vision/BallClassifier.h"
#include "perception/vision/Yuyv.h"

namespace splkit::vision {

struct JudgedCandidate {
  BallCandidate window;  // where the classifier liked it best (the candidate itself when not refined)
  double probability = 0;
};

// Every candidate whose patch lies in the image, with its probability; those scoring at least `gate` are
// searched over centres within a fifth of their radius and radii from 0.8 to 1.25 times theirs (45
// windows), and keep the best. A gate above 1 searches none.
std::vector<JudgedCandidate> judgeCandidates(const YuyvView& image, const BallClassifier& classifier,
                                             const std::vector<BallCandidate>& candidates, double gate);

}  // namespace splkit::vision

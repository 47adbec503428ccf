#pragma once

// What the ball classifier sees of a candidate: a square around it, 4 radii wide (the ball and the ground
// around it), resampled to a fixed grid. Brightness is normalised by the patch's own mean and spread (so
// exposure and the carpet's brightness drop out) and enters twice: coarsely as itself, and as histograms of
// gradient orientation (HOG, Dalal and Triggs 2005), which see the ball's round rim and its print's edges
// whatever the contrast; colour enters only as saturation on a coarse grid (the ball is neutral, the carpet
// is not, whatever its hue). A rotation and a mirror of the sampling grid are for training (augmentation);
// detection samples upright.

#include <Eigen/Core>
#include <array>

#include "perception/vision/Yuyv.h"

namespace splkit::vision {

constexpr int kPatchSide = 16;  // the sampled brightness grid
constexpr int kCoarseSide = 8;  // brightness features: the grid averaged 2 x 2
constexpr int kChromaSide = 4;  // saturation grid
constexpr int kHogCells = 4;    // gradient orientation histograms: 4 x 4 cells of 4 x 4 samples
constexpr int kHogBins = 8;     // unsigned orientations, 22.5 degrees each
constexpr int kPatchFeatures =
    kCoarseSide * kCoarseSide + kHogCells * kHogCells * kHogBins + kChromaSide * kChromaSide + 2;
constexpr double kPatchSpan = 2.0;  // half the patch's side, in ball radii: the ball and what it lies on

using PatchFeatures = std::array<float, kPatchFeatures>;

struct PatchSampling {
  double angle = 0;  // rad, the grid turned about the centre
  bool mirror = false;
  double gain = 1.0;  // brightness gain and offset (augmentation; the normalisation removes most of it)
  double offset = 0.0;
};

// Samples the patch of a ball of `radius` px centred at `centre`; pixels outside the image repeat the
// nearest edge pixel (a ball cut by the border is still a ball). False if the radius is not positive
// or the image is empty.
bool ballPatchFeatures(const YuyvView& image, const Eigen::Vector2d& centre, double radius,
                       PatchFeatures& out, const PatchSampling& sampling = {});

}  // namespace splkit::vision

#pragma once

// The image region the robot's own body covers (its feet, shins, knees, hands in the bottom camera), so
// that vision does not look for the ball, lines or robots there. The body is given as convex parts (boxes
// or point sets) in the camera model's ground frame (the robot frame, ground z = 0), each part's image is
// the projection of its convex hull (clipped where it reaches behind the camera, so a part half behind
// the camera masks what it covers in front, never the inverted rest), and the mask is their union.
//
// Two views of the same region:
// - the contour: per column, the first row from the top that may be body; everything from that row
//   down is treated as body in that column (B-Human's "body contour"). Conservative: every pixel a part
//   touches anywhere in the column's width lies at or below it, so a hand in mid-image masks the floor
//   below it too. One comparison per pixel; what scans start from.
// - `masked(u, v)`: exact, true when the pixel's centre lies inside a part's projected hull.
//
// Computed once per frame and camera; reset() keeps the buffers, so a mask reused across frames does not
// allocate once it has grown. Not thread-safe.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "perception/vision/CameraModel.h"

namespace splkit::vision {

// An oriented box: one convex part of the body.
struct BodyBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and axes in the robot frame
  Eigen::Vector3d halfSize = Eigen::Vector3d::Zero();      // m, along the box's own axes

  std::array<Eigen::Vector3d, 8> corners() const;
};

class BodyMask {
 public:
  // The most points one part may have (a box has 8).
  static constexpr int kMaxPartPoints = 16;

  // A mask of no image (0 x 0): reset() gives it one.
  BodyMask() = default;

  // Starts over for the camera's image (its intrinsics' size): nothing masked. False, and a mask that
  // refuses every part, when the intrinsics are not valid or the image is taller than 32767 rows.
  bool reset(const CameraModel& camera);
  // Adds a part, the convex hull of `points` (robot frame). False, and nothing added, for an empty set, more
  // than kMaxPartPoints points or a non-finite one, or before reset(); a part wholly behind the camera or
  // outside the image adds nothing and is fine (true).
  bool addPart(std::span<const Eigen::Vector3d> points);
  bool addBox(const BodyBox& box);
  // reset(camera), then every box; false if any box was refused (the others are in).
  bool compute(const CameraModel& camera, std::span<const BodyBox> boxes);

  int width() const { return width_; }
  int height() const { return height_; }
  // Nothing of the image is masked.
  bool empty() const { return parts_.empty(); }

  // The contour: the first row of column u that may be body, height() where the column has none (and for
  // columns outside the image).
  int firstMaskedRow(int u) const {
    return u >= 0 && u < width_ ? contour_[static_cast<std::size_t>(u)] : height_;
  }
  std::span<const int> contour() const { return contour_; }
  // Exact: the centre of pixel (u, v) lies inside a part's image; false outside the image.
  bool masked(int u, int v) const;

  // The parts that reach into the image, and each one's outline there (pixels: the projected hull cut
  // to the image rectangle [0, width] x [0, height], its vertices in order), for drawing.
  std::size_t partCount() const { return parts_.size(); }
  std::span<const Eigen::Vector2d> outline(std::size_t part) const;

 private:
  // One part's exact row run per column of [u0, u1); a run with first > last is empty.
  struct Run {
    std::int16_t first, last;
  };
  struct Part {
    int u0, u1;
    std::size_t runs;     // index of column u0's run in runs_
    std::size_t outline;  // first vertex in outlines_
    std::size_t vertices;
  };
  void addProjected(std::span<const Eigen::Vector2d> top, std::span<const Eigen::Vector2d> bottom);

  CameraIntrinsics k_;
  Eigen::Isometry3d groundToCamera_ = Eigen::Isometry3d::Identity();
  int width_ = 0, height_ = 0;
  std::vector<int> contour_;
  std::vector<Part> parts_;
  std::vector<Run> runs_;
  std::vector<Eigen::Vector2d> outlines_;
  std::vector<double> topSamples_, bottomSamples_, spanTop_, spanBottom_;  // scratch of addProjected
};

}  // namespace splkit::vision

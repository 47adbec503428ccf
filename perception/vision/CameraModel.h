#pragma once

// A pinhole camera and its pose over a ground plane: pixel <-> ray <-> ground point.
//
// Frames follow the robot convention everywhere: x forward, y left, z up. The camera frame looks along
// its +x axis; image u grows to the right (camera -y) and v grows downwards (camera -z). Pixel (i, j)
// covers [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5) and the optical centre of a W x H
// image is (W/2, H/2).
//
// The "ground" frame is whatever frame the pose is given in, as long as its z = 0 plane is the ground:
// the field frame for the renderer, the robot frame (origin on the ground under the torso, x along the
// torso's heading, z up against gravity) for vision.

#include <Eigen/Geometry>
#include <optional>

namespace splkit::vision {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0, fy = 0;  // focal lengths in pixels
  double cx = 0, cy = 0;  // optical centre in pixels

  // From the full opening angles (radians), centred.
  static CameraIntrinsics fromFieldOfView(int width, int height, double horizontalFov, double verticalFov);
  // The same lens at another resolution (1280x960 -> 640x480 halves every figure).
  CameraIntrinsics scaled(int newWidth, int newHeight) const;
  bool valid() const;
};

class CameraModel {
 public:
  CameraModel() = default;
  CameraModel(const CameraIntrinsics& intrinsics, const Eigen::Isometry3d& cameraToGround);

  const CameraIntrinsics& intrinsics() const { return k_; }
  const Eigen::Isometry3d& cameraToGround() const { return pose_; }
  Eigen::Vector3d position() const { return pose_.translation(); }

  // Direction of the ray through a pixel, in the camera frame (x = 1) and as a unit vector in the
  // ground frame.
  Eigen::Vector3d cameraRay(const Eigen::Vector2d& pixel) const;
  Eigen::Vector3d groundRay(const Eigen::Vector2d& pixel) const;
  // Where the pixel's ray meets the plane z = height; nothing if it points away from that plane or
  // meets it farther than maxDistance (horizontally) from the camera.
  std::optional<Eigen::Vector2d> pixelToGround(const Eigen::Vector2d& pixel, double height = 0.0,
                                               double maxDistance = 1e3) const;
  // The pixel a point (ground frame) is seen at; nothing if it lies behind the camera (within 1 mm of
  // the image plane counts as behind). The pixel may lie outside the image.
  std::optional<Eigen::Vector2d> pointToPixel(const Eigen::Vector3d& point) const;
  bool inImage(const Eigen::Vector2d& pixel, double margin = 0.0) const;
  // Maps homogeneous ground points (x, y, 1) on z = 0 to homogeneous pixels; valid for points in front of
  // the camera.
  Eigen::Matrix3d groundToImage() const;
  // The image row of the horizon (the ground plane's vanishing line) at column u; -inf/+inf when the
  // camera looks straight down or up so that the horizon is not a row.
  double horizonV(double u) const;
  // Radius in pixels of a sphere of the given radius resting on the ground at (x, y) (approximation by
  // the centre's distance, exact enough for radii much smaller than distances); 0 if behind.
  double sphereRadiusPixels(const Eigen::Vector2d& groundPoint, double radius) const;
  // Covariance (m^2) of a ground point measured at a pixel, from pixel noise (sigma in pixels) and an
  // uncertainty of the camera's tilt (sigma in radians, roll and pitch): first-order propagation.
  Eigen::Matrix2d groundCovariance(const Eigen::Vector2d& pixel, double pixelSigma, double tiltSigma,
                                   double height = 0.0) const;

 private:
  CameraIntrinsics k_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d groundToCamera_ = Eigen::Isometry3d::Identity();
};

}  // namespace splkit::vision

#include "perception/vision/CameraMounts.h"

namespace splkit::vision {

const char* cameraName(Camera c) {
  return c == Camera::Top ? "top" : "bottom";
}

Eigen::Isometry3d cameraToTorso(Camera camera, double headYaw, double headPitch,
                                const CameraMountParameters& mounts) {
  Eigen::Isometry3d head = Eigen::Isometry3d::Identity();
  head.translation() = Eigen::Vector3d(0, 0, mounts.neckOffsetZ);
  head.linear() = (Eigen::AngleAxisd(headYaw, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(headPitch, Eigen::Vector3d::UnitY()))
                      .toRotationMatrix();
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  const bool top = camera == Camera::Top;
  mount.translation() = top ? mounts.top : mounts.bottom;
  mount.linear() = Eigen::AngleAxisd(top ? mounts.topPitch : mounts.bottomPitch, Eigen::Vector3d::UnitY())
                       .toRotationMatrix();
  return head * mount;
}

Eigen::Isometry3d torsoToRobot(double torsoHeight, double torsoRoll, double torsoPitch) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 0, torsoHeight);
  t.linear() = (Eigen::AngleAxisd(torsoPitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(torsoRoll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

CameraIntrinsics cameraIntrinsics(int width, int height, const CameraMountParameters& mounts) {
  return CameraIntrinsics::fromFieldOfView(width, height, mounts.horizontalFov, mounts.verticalFov);
}

CameraModel standingCamera(Camera camera, int width, int height, double headYaw, double headPitch,
                           double torsoHeight, const CameraMountParameters& mounts) {
  return CameraModel(cameraIntrinsics(width, height, mounts),
                     torsoToRobot(torsoHeight) * cameraToTorso(camera, headYaw, headPitch, mounts));
}

}  // namespace splkit::vision

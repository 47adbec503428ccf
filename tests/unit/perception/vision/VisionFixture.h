#pragma once

// Rendered frames with known answers for the vision tests: a robot standing somewhere on the field,
// its camera model in the field frame (for the renderer) and in the robot frame (for vision), and
// conversions of ground truth between the two frames.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "field/FieldDescription.h"
#include "modules/sim/CameraRenderer.h"
#include "perception/vision/CameraMounts.h"
#include "perception/vision/Yuyv.h"

namespace splkit::visiontest {

struct View {
  Eigen::Vector3d robot = Eigen::Vector3d::Zero();  // x, y, heading on the field
  vision::Camera camera = vision::Camera::Top;
  double headYaw = 0.0, headPitch = 0.0;
  double torsoHeight = 0.32;
  int width = 640, height = 480;
};

inline Eigen::Isometry3d robotToField(const Eigen::Vector3d& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.x(), pose.y(), 0.0);
  t.linear() = Eigen::AngleAxisd(pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

// A field point in the robot frame of `pose`.
inline Eigen::Vector2d toRobot(const Eigen::Vector3d& pose, const Eigen::Vector2d& field) {
  const Eigen::Vector3d p = robotToField(pose).inverse() * Eigen::Vector3d(field.x(), field.y(), 0.0);
  return p.head<2>();
}

struct Frame {
  std::vector<std::uint8_t> yuyv;
  vision::CameraModel robotCamera;  // pose in the robot frame: what vision gets
  vision::CameraModel fieldCamera;  // pose in the field frame: what the renderer got
  vision::YuyvView view() const {
    return vision::YuyvView(yuyv.data(), robotCamera.intrinsics().width, robotCamera.intrinsics().height);
  }
};

inline Frame render(const CameraRenderer& renderer, const RenderScene& scene, const View& view,
                    const ImagingSettings& imaging = {}) {
  Frame f;
  f.robotCamera = vision::standingCamera(view.camera, view.width, view.height, view.headYaw, view.headPitch,
                                         view.torsoHeight);
  f.fieldCamera = vision::CameraModel(f.robotCamera.intrinsics(),
                                      robotToField(view.robot) * f.robotCamera.cameraToGround());
  renderer.render(scene, f.fieldCamera, imaging, f.yuyv);
  return f;
}

// The default field (FACTS 3), for scenes.
inline const FieldDescription& standardField() {
  static const FieldDescription field{};
  return field;
}

// A robot standing upright at a field point, facing `heading`.
inline RenderRobot standingRobot(const Eigen::Vector2d& field, double heading, vision::JerseyColour jersey) {
  RenderRobot rb;
  rb.torsoToField = Eigen::Isometry3d::Identity();
  rb.torsoToField.translation() = Eigen::Vector3d(field.x(), field.y(), rb.torsoHeight);
  rb.torsoToField.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  rb.jersey = jersey;
  return rb;
}

inline RenderScene sceneWithBall(const Eigen::Vector2d& ball) {
  RenderScene s;
  s.field = &standardField();
  RenderBall b;
  b.centre = Eigen::Vector3d(ball.x(), ball.y(), b.radius);
  s.balls.push_back(b);
  return s;
}

}  // namespace splkit::visiontest

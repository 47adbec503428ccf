#include "modules/perception/TorsoPose.h"

#include <algorithm>
#include <cmath>

#include "motion/kinematics/ForwardKinematics.h"
#include "motion/kinematics/LegKinematics.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {

TorsoPose::TorsoPose(std::optional<motion::BodyModel> model, double standingHeight)
    : model_(std::move(model)), standingHeight_(standingHeight) {}

double TorsoPose::height(const SensorFrame& sensors) const {
  if (!model_) return standingHeight_;
  motion::JointAngles q{};
  for (std::size_t j = 0; j < q.size(); ++j)
    q[j] = sensors.position[j];
  const Eigen::Matrix3d attitude =
      vision::torsoToRobot(0.0, sensors.torsoAngle.x(), sensors.torsoAngle.y()).linear();
  double lowest = 0.0;
  bool first = true;
  for (motion::Side side : {motion::Side::Left, motion::Side::Right}) {
    const int ankle = model_->leg(side).links[5];
    const Eigen::Isometry3d sole = motion::ankleToSole(*model_, side, motion::linkPose(*model_, q, ankle));
    const double z = (attitude * sole.translation()).z();
    lowest = first ? z : std::min(lowest, z);
    first = false;
  }
  const double h = -lowest;
  // A torso below its soles is a robot lying down or a bad measurement: no ground plane to stand on.
  return std::isfinite(h) && h > 0.05 ? h : standingHeight_;
}

Eigen::Isometry3d TorsoPose::torsoToRobot(const SensorFrame* sensors) const {
  if (sensors == nullptr) return vision::torsoToRobot(standingHeight_);
  return vision::torsoToRobot(height(*sensors), sensors->torsoAngle.x(), sensors->torsoAngle.y());
}

}  // namespace splkit

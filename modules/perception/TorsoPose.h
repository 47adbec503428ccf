#pragma once

// Where the torso is over the ground, from what the body measures: its attitude from the IMU's torso
// angle, its height from the leg kinematics of the measured joints (the lower sole, after turning the
// soles into the gravity-aligned frame, is on the ground). This places the cameras in the robot frame
// (origin on the ground under the torso, z up, x along the torso's heading).

#include <Eigen/Geometry>
#include <optional>

#include "framework/Body.h"
#include "motion/kinematics/BodyModel.h"

namespace splkit {

class TorsoPose {
 public:
  // Without a model (a robot description without links) the height is the standing height.
  TorsoPose(std::optional<motion::BodyModel> model, double standingHeight);

  // Height of the torso origin above the ground (m).
  double height(const SensorFrame& sensors) const;
  // The torso in the robot frame; the standing height and an upright attitude without sensors.
  Eigen::Isometry3d torsoToRobot(const SensorFrame* sensors) const;

 private:
  std::optional<motion::BodyModel> model_;
  double standingHeight_;
};

}  // namespace splkit

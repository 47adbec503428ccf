#pragma once

// The parts of the own body the cameras see (feet, shins, thighs, forearms and hands) as boxes in the
// robot frame, for vision's body mask (perception/vision/BodyMask.h). The boxes come from the robot
// description's link shapes (config/robots/*.yaml), grown by a safety margin for joint-angle and
// calibration errors; they move with the link frames of the forward kinematics (motion/kinematics) and are
// placed in the robot frame by the same torso pose (TorsoPose) that places the cameras, so body and camera
// agree however the torso leans.

#include <Eigen/Geometry>
#include <vector>

#include "modules/robot/RobotDescription.h"
#include "motion/kinematics/BodyModel.h"
#include "motion/kinematics/ForwardKinematics.h"
#include "perception/vision/BodyMask.h"

namespace splkit {

class BodyMaskParts {
 public:
  // One part: a box fixed in a link's frame.
  struct Shape {
    int link = -1;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // in the link frame (link axes)
    Eigen::Vector3d halfSize = Eigen::Vector3d::Zero();  // m, margin included
  };

  // The links the mask covers: both feet, shins, thighs, forearms and hands.
  static constexpr const char* kLinks[] = {"LAnkleRoll", "RAnkleRoll", "LKneePitch", "RKneePitch",
                                           "LHipPitch",  "RHipPitch",  "LElbowRoll", "RElbowRoll",
                                           "LWristYaw",  "RWristYaw"};

  // `model` is kinematicModel(robot). Throws std::invalid_argument naming a link of kLinks the description
  // lacks or gives no shape, or a margin outside [0, 0.1] m.
  BodyMaskParts(const RobotDescription& robot, motion::BodyModel model, double margin);

  // The parts at joint angles q with the torso at `torsoToRobot` (TorsoPose::torsoToRobot), into `out`
  // (overwritten; its capacity is reused).
  void build(const motion::JointAngles& q, const Eigen::Isometry3d& torsoToRobot,
             std::vector<vision::BodyBox>& out);

  const std::vector<Shape>& shapes() const { return shapes_; }
  const motion::BodyModel& model() const { return model_; }

 private:
  motion::BodyModel model_;
  std::vector<Shape> shapes_;
  motion::Poses poses_;  // link frames, reused
};

}  // namespace splkit

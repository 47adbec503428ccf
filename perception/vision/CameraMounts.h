#pragma once

// Where the NAO's two cameras sit (FACTS 1) and the camera poses of a robot whose head and torso
// attitude are known: the link between the body's kinematics and the camera model. The real pipeline
// gets its camera-to-torso pose from the body with each frame; these functions serve the tools, tests
// and benchmarks that pose a camera by hand.

#include <Eigen/Geometry>
#include <cstdint>

#include "perception/vision/CameraModel.h"

namespace splkit::vision {

enum class Camera : std::uint8_t { Top = 0, Bottom = 1 };
const char* cameraName(Camera c);

struct CameraMountParameters {
  double neckOffsetZ = 0.1265;                 // torso origin to the HeadYaw axis
  Eigen::Vector3d top{0.05871, 0.0, 0.06364};  // in the HeadPitch frame
  double topPitch = 0.0209;                    // rad, down
  Eigen::Vector3d bottom{0.05071, 0.0, 0.01774};
  double bottomPitch = 0.6929;
  double horizontalFov = 60.9 * 3.14159265358979323846 / 180.0;  // Aldebaran V4 spec; HULKs measure ~56
  double verticalFov = 47.6 * 3.14159265358979323846 / 180.0;
};

// The camera's pose in the torso frame with the head at (yaw, pitch).
Eigen::Isometry3d cameraToTorso(Camera camera, double headYaw, double headPitch,
                                const CameraMountParameters& mounts = {});
// The torso's pose in the robot frame (origin on the ground under the torso, z up against gravity,
// x along the torso's heading) from its height above the ground and its attitude (roll about x, then
// pitch about y, as the IMU's torso angle gives them).
Eigen::Isometry3d torsoToRobot(double torsoHeight, double torsoRoll = 0.0, double torsoPitch = 0.0);
// The camera intrinsics for an image size from the mounts' field of view.
CameraIntrinsics cameraIntrinsics(int width, int height, const CameraMountParameters& mounts = {});

// A camera model in the robot frame for a robot standing upright: the usual pose for tools and tests.
// Standing height 0.32 m is the torso of a NAO in its walking stance.
CameraModel standingCamera(Camera camera, int width, int height, double headYaw = 0.0, double headPitch = 0.0,
                           double torsoHeight = 0.32, const CameraMountParameters& mounts = {});

}  // namespace splkit::vision

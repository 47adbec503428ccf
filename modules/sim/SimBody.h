#pragma once

// One simulated robot behind framework's Body interface: the world's ground truth for that robot (from
// a SimRobot or a KinematicRobot) turned into the LoLA-shaped sensor frame a NAO delivers every 12 ms,
// with seeded noise and biases, and the actuator frame passed on to the robot.
//
// - Joints: measured angles with Gaussian encoder noise; stiffness as commanded.
// - IMU: the gyro is the torso's mean angular velocity over the last body cycle in the torso frame, and
//   the accelerometer the specific force (acceleration minus gravity, so +9.81 on z when upright at
//   rest) over it, both plus bias and noise; the torso angle (roll, pitch) is the truth plus
//   noise, the way the NAO's own filter reports it when it is not drifting.
// - FSRs from contact forces (kg), foot bumpers from foot contacts, sonars as ray casts from the chest,
//   the chest button and head touch pressed by scripted events.
// - Temperatures, currents and the battery are constants: there is no thermal or electrical model.
// - Camera poses: the top and bottom camera (FACTS.md 1) on the HeadPitch link, in the torso and field
//   frames, with the ground truth.
// - Camera frames: rendered on request of the simulation loop (SimCameras decides when), from the
//   head pose of that instant; camera() hands out the newest frame of each camera. A run in truth
//   perception renders none, and camera() then says there is no frame.

#include <mutex>

#include "framework/Body.h"
#include "framework/Random.h"
#include "modules/sim/CameraRenderer.h"
#include "modules/sim/SimEmbodiment.h"
#include "modules/sim/SimWorld.h"

namespace splkit {

struct SensorNoise {
  double jointRad = 0.0005;
  double gyroRadPerS = 0.005;
  double gyroBiasRadPerS = 0.002;  // sigma of each axis's constant bias, drawn once per robot
  double accelMPerS2 = 0.05;
  double accelBiasMPerS2 = 0.05;
  double torsoAngleRad = 0.002;
  double fsrKg = 0.01;
  double sonarM = 0.01;
};

struct CameraMount {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // in the HeadPitch frame
  double pitch = 0.0;                                  // rad, positive looks down
};

// Ground truth of one robot at its last measurement, for evaluation (never for the robot's own use).
struct SimTruth {
  Time time = 0;
  Eigen::Vector3d torso = Eigen::Vector3d::Zero();  // position, field frame
  Eigen::Vector3d torsoRpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d groundPose = Eigen::Vector3d::Zero();  // x, y, yaw
  Eigen::Vector3d ball = Eigen::Vector3d::Zero();
  Eigen::Matrix4d topCameraToField = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d bottomCameraToField = Eigen::Matrix4d::Identity();
  bool fallen = false;

  template <class V>
  void visit(V&& v) const {
    v("time", time), v("torso", torso), v("torsoRpy", torsoRpy), v("groundPose", groundPose), v("ball", ball);
    v("topCameraToField", topCameraToField), v("bottomCameraToField", bottomCameraToField);
    v("fallen", fallen);
  }
};

// The other robots on the field as the simulator knows them, for modules that perceive from the truth
// (each robot's memory gets everyone but itself as the external key sim.robots).
struct SimRobotTruth {
  Eigen::Matrix4d torsoToField = Eigen::Matrix4d::Identity();
  int team = 0;  // 0 or 1, the scenario's order
  int player = 1;
  vision::JerseyColour jersey = vision::JerseyColour::Blue;
  bool fallen = false;

  template <class V>
  void visit(V&& v) const {
    v("torsoToField", torsoToField), v("team", team), v("player", player), v("jersey", jersey);
    v("fallen", fallen);
  }
};

struct SimRobotsTruth {
  std::vector<SimRobotTruth> robots;

  template <class V>
  void visit(V&& v) const {
    v("robots", robots);
  }
};

// How a body renders its cameras: image sizes (top, bottom) and the imaging effects. The seed in
// `imaging` is replaced per frame by the caller's.
struct SimCameraSettings {
  std::array<int, 2> width{640, 320};
  std::array<int, 2> height{480, 240};
  ImagingSettings imaging;
  // Each frame's imaging drawn from randomImaging (ImagingRandomiser.h) of the frame's seed mixed with
  // randomiseSeed, instead of `imaging` (scenario key cameras.randomise).
  bool randomise = false;
  std::uint64_t randomiseSeed = 0;
};

class SimBody final : public Body {
 public:
  SimBody(SimWorld& world, SimEmbodiment& robot, Time cycleTime, const SensorNoise& noise,
          std::uint64_t seed);

  std::string description() const override;
  Time cycleTime() const override { return cycle_; }
  SensorFrame sensors() override;
  void actuate(const ActuatorFrame& command) override;
  bool walksByVelocity() const override { return robot_.followsWalkVelocity(); }
  void walkVelocity(const Eigen::Vector3f& velocity) override;

  // The simulation loop: hand the newest command to the robot (before the physics steps), then
  // measure at time t (after them).
  void apply();
  void measure(Time t);
  void press(Touch touch, double seconds);

  SimTruth truth() const;
  Eigen::Isometry3d cameraToTorso(CameraId id) const;
  Eigen::Isometry3d cameraToField(CameraId id) const;

  std::optional<CameraFrame> camera(CameraId id) override;
  // Both cameras' poses now (top, bottom): read from the world, so taken before rendering starts.
  struct CameraPoses {
    std::array<Eigen::Isometry3d, 2> toField, toTorso;
  };
  CameraPoses cameraPoses() const;
  // Renders both cameras from `poses` as frames taken at time t (the simulation loop, while no
  // controller thread runs; several bodies may render at once, as this touches only the body's frames).
  // `scene` holds the field, the ball and the other robots; `seed` fixes this frame's sensor noise (the
  // caller mixes run, robot and frame number into it).
  void capture(const CameraRenderer& renderer, const RenderScene& scene, const SimCameraSettings& settings,
               const CameraPoses& poses, std::uint64_t seed, Time t);
  std::uint64_t framesCaptured(CameraId id) const;
  SimEmbodiment& robot() { return robot_; }

 private:
  SimWorld& world_;
  SimEmbodiment& robot_;
  Time cycle_;
  SensorNoise noise_;
  Random random_;
  Eigen::Vector3d gyroBias_, accelBias_;
  std::array<CameraMount, 2> cameras_;
  mutable std::mutex mutex_;
  SensorFrame frame_{};
  ActuatorFrame command_{};
  bool commandPending_ = false;
  Eigen::Vector3f walk_ = Eigen::Vector3f::Zero();
  bool walkPending_ = false;
  Eigen::Vector3d lastVelocity_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d lastRotation_ = Eigen::Matrix3d::Identity();
  Time lastTime_ = -1;
  std::array<Time, kTouchCount> pressedUntil_{};
  std::uint64_t sequence_ = 0;
  mutable std::mutex frameMutex_;
  std::array<std::optional<CameraFrame>, 2> frames_;
  std::array<std::uint64_t, 2> framesCaptured_{};
};

}  // namespace splkit

#include "modules/sim/SimBody.h"

#include <algorithm>
#include <cmath>

#include "framework/Random.h"
#include "modules/sim/ImagingRandomiser.h"
#include "perception/vision/CameraMounts.h"

namespace splkit {

namespace {

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2))),
          std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Isometry3d mountPose(const CameraMount& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = m.position;
  t.linear() = Eigen::AngleAxisd(m.pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}

}  // namespace

SimBody::SimBody(SimWorld& world, SimEmbodiment& robot, Time cycleTime, const SensorNoise& noise,
                 std::uint64_t seed)
    : world_(world), robot_(robot), cycle_(cycleTime), noise_(noise), random_(seed) {
  // FACTS.md 1: camera positions in the HeadPitch frame and their downward pitch.
  cameras_[0] = {{0.05871, 0.0, 0.06364}, 0.0209};
  cameras_[1] = {{0.05071, 0.0, 0.01774}, 0.6929};
  for (int i = 0; i < 3; ++i) {
    gyroBias_[i] = random_.normal(0.0, noise_.gyroBiasRadPerS);
    accelBias_[i] = random_.normal(0.0, noise_.accelBiasMPerS2);
  }
  frame_.batteryCharge = 1.0f;
}

std::string SimBody::description() const {
  return std::string("simulated NAO (Bullet, ") + robot_.fidelity() + ")";
}

SensorFrame SimBody::sensors() {
  std::lock_guard lock(mutex_);
  return frame_;
}

void SimBody::actuate(const ActuatorFrame& command) {
  std::lock_guard lock(mutex_);
  command_ = command;
  commandPending_ = true;
}

void SimBody::walkVelocity(const Eigen::Vector3f& velocity) {
  std::lock_guard lock(mutex_);
  walk_ = velocity;
  walkPending_ = true;
}

void SimBody::apply() {
  std::lock_guard lock(mutex_);
  if (commandPending_) robot_.command(command_);
  if (walkPending_) robot_.walk(walk_.cast<double>());
  commandPending_ = walkPending_ = false;
}

void SimBody::press(Touch touch, double seconds) {
  std::lock_guard lock(mutex_);
  pressedUntil_[static_cast<std::size_t>(touch)] = world_.time() + fromSeconds(seconds);
}

void SimBody::measure(Time t) {
  const JointArray<float> q = robot_.jointPositions();
  const Eigen::Isometry3d torso = robot_.torsoPose();
  const Eigen::Matrix3d Rt = torso.linear().transpose();
  const Eigen::Vector3d velocity = robot_.torsoVelocity();
  const double dt = lastTime_ >= 0 && t > lastTime_ ? toSeconds(t - lastTime_) : 0.0;
  const Eigen::Vector3d acceleration =
      dt > 0.0 ? Eigen::Vector3d((velocity - lastVelocity_) / dt) : Eigen::Vector3d::Zero();
  lastVelocity_ = velocity;
  lastTime_ = t;
  // The mean angular velocity over the cycle, from the rotation it made (the IMU's filter integrates over
  // its sampling interval; an instant's rate, taken once per 12 ms, aliases the jolts of foot impacts and
  // integrates to a heading the robot never had).
  Eigen::Vector3d gyro = Rt * robot_.torsoAngularVelocity();
  if (dt > 0.0) {
    const Eigen::AngleAxisd turn(lastRotation_.transpose() * torso.linear());
    gyro = turn.axis() * (turn.angle() / dt);
  }
  lastRotation_ = torso.linear();
  const ContactSense contact = robot_.contacts();

  std::lock_guard lock(mutex_);
  SensorFrame& f = frame_;
  f.time = t;
  f.sequence = ++sequence_;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    f.position[j] = q[j] + static_cast<float>(random_.normal(0.0, noise_.jointRad));
    f.stiffness[j] = command_.stiffness[j];
    f.temperature[j] = 30.0f;
  }
  const Eigen::Vector3d specificForce = Rt * (acceleration + Eigen::Vector3d(0, 0, world_.gravity()));
  for (int i = 0; i < 3; ++i) {
    f.gyroscope[i] = static_cast<float>(gyro[i] + gyroBias_[i] + random_.normal(0.0, noise_.gyroRadPerS));
    f.accelerometer[i] =
        static_cast<float>(specificForce[i] + accelBias_[i] + random_.normal(0.0, noise_.accelMPerS2));
  }
  const Eigen::Vector3d rpy = rollPitchYaw(torso.linear());
  f.torsoAngle = {static_cast<float>(rpy.x() + random_.normal(0.0, noise_.torsoAngleRad)),
                  static_cast<float>(rpy.y() + random_.normal(0.0, noise_.torsoAngleRad))};
  for (std::size_t k = 0; k < kFsrPerFoot; ++k) {
    f.fsrLeft[k] = std::max(0.0f, contact.fsr[k] + static_cast<float>(random_.normal(0.0, noise_.fsrKg)));
    f.fsrRight[k] =
        std::max(0.0f, contact.fsr[kFsrPerFoot + k] + static_cast<float>(random_.normal(0.0, noise_.fsrKg)));
  }
  for (std::size_t k = 0; k < kTouchCount; ++k)
    f.touch[k] = world_.time() < pressedUntil_[k] ? 1.0f : 0.0f;
  f.touch[static_cast<std::size_t>(Touch::LFootBumperLeft)] = contact.bumpers[0] ? 1.0f : 0.0f;
  f.touch[static_cast<std::size_t>(Touch::LFootBumperRight)] = contact.bumpers[1] ? 1.0f : 0.0f;
  f.touch[static_cast<std::size_t>(Touch::RFootBumperLeft)] = contact.bumpers[2] ? 1.0f : 0.0f;
  f.touch[static_cast<std::size_t>(Touch::RFootBumperRight)] = contact.bumpers[3] ? 1.0f : 0.0f;
  // Sonars: one ray each from the chest, 25 degrees out to its side, starting in front of the torso's
  // own collider; the NAO reports nothing nearer than 0.2 m reliably and at most about 5 m, and
  // measures about ten times a second (every 8th body cycle here; the frames in between repeat it).
  for (int side = 0; side < 2 && (sequence_ % 8 == 1); ++side) {
    if (!command_.sonarEnabled[static_cast<std::size_t>(side)]) continue;
    const double sign = side == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d from = torso * Eigen::Vector3d(0.07, sign * 0.04, 0.0);
    const Eigen::Vector3d dir =
        torso.linear() * Eigen::Vector3d(std::cos(0.436), sign * std::sin(0.436), 0.0);
    const double range = world_.rayCast(from, dir, 5.0) + random_.normal(0.0, noise_.sonarM);
    f.sonar[static_cast<std::size_t>(side)] = static_cast<float>(std::clamp(range, 0.2, 5.0));
  }
}

Eigen::Isometry3d SimBody::cameraToTorso(CameraId id) const {
  const Eigen::Isometry3d head = robot_.torsoPose().inverse() * robot_.linkPose("HeadPitch");
  return head * mountPose(cameras_[static_cast<std::size_t>(id)]);
}

Eigen::Isometry3d SimBody::cameraToField(CameraId id) const {
  return robot_.linkPose("HeadPitch") * mountPose(cameras_[static_cast<std::size_t>(id)]);
}

std::optional<CameraFrame> SimBody::camera(CameraId id) {
  std::lock_guard lock(frameMutex_);
  return frames_[static_cast<std::size_t>(id)];
}

std::uint64_t SimBody::framesCaptured(CameraId id) const {
  std::lock_guard lock(frameMutex_);
  return framesCaptured_[static_cast<std::size_t>(id)];
}

SimBody::CameraPoses SimBody::cameraPoses() const {
  CameraPoses p;
  for (std::size_t c = 0; c < 2; ++c) {
    p.toField[c] = cameraToField(static_cast<CameraId>(c));
    p.toTorso[c] = cameraToTorso(static_cast<CameraId>(c));
  }
  return p;
}

void SimBody::capture(const CameraRenderer& renderer, const RenderScene& scene,
                      const SimCameraSettings& settings, const CameraPoses& poses, std::uint64_t seed,
                      Time t) {
  for (std::size_t c = 0; c < 2; ++c) {
    const auto id = static_cast<CameraId>(c);
    const vision::CameraIntrinsics k = vision::cameraIntrinsics(settings.width[c], settings.height[c]);
    const vision::CameraModel model(k, poses.toField[c]);
    // One draw per frame for both cameras: they see the same hall and turn together.
    ImagingSettings imaging =
        settings.randomise ? randomImaging(mixSeeds(seed, settings.randomiseSeed)) : settings.imaging;
    // The two cameras' sensors are independent: their noise must not repeat each other's.
    imaging.seed = seed * 2 + c;
    auto pixels = std::make_shared<std::vector<std::uint8_t>>();
    renderer.render(scene, model, imaging, *pixels);
    CameraFrame f;
    f.camera = id;
    f.time = t;
    f.width = k.width;
    f.height = k.height;
    f.cameraToTorso = poses.toTorso[c];
    f.pixels = std::move(pixels);
    std::lock_guard lock(frameMutex_);
    f.sequence = ++framesCaptured_[c];
    frames_[c] = std::move(f);
  }
}

SimTruth SimBody::truth() const {
  SimTruth t;
  t.time = world_.time();
  const Eigen::Isometry3d torso = robot_.torsoPose();
  t.torso = torso.translation();
  t.torsoRpy = rollPitchYaw(torso.linear());
  const Eigen::Vector3d forward = torso.linear().col(0);
  t.groundPose = {torso.translation().x(), torso.translation().y(), std::atan2(forward.y(), forward.x())};
  t.ball = world_.ball().position;
  const Eigen::Isometry3d head = robot_.linkPose("HeadPitch");
  t.topCameraToField = (head * mountPose(cameras_[0])).matrix();
  t.bottomCameraToField = (head * mountPose(cameras_[1])).matrix();
  t.fallen = robot_.fallen();
  return t;
}

}  // namespace splkit

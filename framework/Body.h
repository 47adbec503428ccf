#pragma once

// The body interface: what any body (the minimal built-in one, the simulator, the real NAO through LoLA)
// delivers and accepts. Shaped after LoLA on the NAO V6 (FACTS.md 2): one sensor frame and one actuator
// frame per body cycle (12 ms), joints in LoLA order, plus camera frames with their capture time and
// camera pose. Nothing above this interface knows which body runs.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/Time.h"
#include "framework/ValueTraits.h"

namespace splkit {

// LoLA's joint order for its 25-element arrays (RHipYawPitch is absent: it follows LHipYawPitch).
enum class Joint : std::uint8_t {
  HeadYaw,
  HeadPitch,
  LShoulderPitch,
  LShoulderRoll,
  LElbowYaw,
  LElbowRoll,
  LWristYaw,
  LHipYawPitch,
  LHipRoll,
  LHipPitch,
  LKneePitch,
  LAnklePitch,
  LAnkleRoll,
  RHipRoll,
  RHipPitch,
  RKneePitch,
  RAnklePitch,
  RAnkleRoll,
  RShoulderPitch,
  RShoulderRoll,
  RElbowYaw,
  RElbowRoll,
  RWristYaw,
  LHand,
  RHand,
};
inline constexpr std::size_t kJointCount = 25;
const char* jointName(Joint j);
std::optional<Joint> jointFromName(const std::string& name);

template <class T>
using JointArray = std::array<T, kJointCount>;

// FSR order per foot: front left, front right, rear left, rear right.
inline constexpr std::size_t kFsrPerFoot = 4;
// LoLA's Touch order.
enum class Touch : std::uint8_t {
  ChestButton,
  HeadFront,
  HeadMiddle,
  HeadRear,
  LFootBumperLeft,
  LFootBumperRight,
  LHandBack,
  LHandLeft,
  LHandRight,
  RFootBumperLeft,
  RFootBumperRight,
  RHandBack,
  RHandLeft,
  RHandRight,
};
inline constexpr std::size_t kTouchCount = 14;

struct SensorFrame {
  Time time = 0;                 // when the body measured it (run clock)
  std::uint64_t sequence = 0;    // body cycle number
  JointArray<float> position{};  // rad (hands: open fraction)
  JointArray<float> stiffness{};
  JointArray<float> current{};      // A
  JointArray<float> temperature{};  // deg C
  JointArray<std::int32_t> status{};
  Eigen::Vector3f accelerometer = Eigen::Vector3f::Zero();  // m/s^2, torso frame
  Eigen::Vector3f gyroscope = Eigen::Vector3f::Zero();      // rad/s
  Eigen::Vector2f torsoAngle = Eigen::Vector2f::Zero();     // rad, body's own estimate (x roll, y pitch)
  std::array<float, kFsrPerFoot> fsrLeft{};                 // kg
  std::array<float, kFsrPerFoot> fsrRight{};
  std::array<float, kTouchCount> touch{};
  std::array<float, 2> sonar{};  // m, left and right
  float batteryCharge = 1.0f;    // 0..1
  float batteryCurrent = 0.0f;   // A
  float batteryTemperature = 0.0f;
  float batteryStatus = 0.0f;

  template <class V>
  void visit(V&& v) const {
    v("time", time), v("sequence", sequence), v("position", position), v("stiffness", stiffness);
    v("current", current), v("temperature", temperature), v("status", status);
    v("accelerometer", accelerometer), v("gyroscope", gyroscope), v("torsoAngle", torsoAngle);
    v("fsrLeft", fsrLeft), v("fsrRight", fsrRight), v("touch", touch), v("sonar", sonar);
    v("batteryCharge", batteryCharge), v("batteryCurrent", batteryCurrent);
    v("batteryTemperature", batteryTemperature), v("batteryStatus", batteryStatus);
  }
};

struct Leds {
  std::array<float, 3> chest{};     // RGB 0..1
  std::array<float, 24> leftEye{};  // 8 x RGB
  std::array<float, 24> rightEye{};
  std::array<float, 10> leftEar{};
  std::array<float, 10> rightEar{};
  std::array<float, 3> leftFoot{};
  std::array<float, 3> rightFoot{};
  std::array<float, 12> skull{};

  template <class V>
  void visit(V&& v) const {
    v("chest", chest), v("leftEye", leftEye), v("rightEye", rightEye), v("leftEar", leftEar);
    v("rightEar", rightEar), v("leftFoot", leftFoot), v("rightFoot", rightFoot), v("skull", skull);
  }
};

struct ActuatorFrame {
  JointArray<float> position{};   // rad targets
  JointArray<float> stiffness{};  // 0 (limp) .. 1
  Leds leds;
  std::array<bool, 2> sonarEnabled{true, true};

  template <class V>
  void visit(V&& v) const {
    v("position", position), v("stiffness", stiffness), v("leds", leds), v("sonarEnabled", sonarEnabled);
  }
};

enum class CameraId : std::uint8_t { Top, Bottom };
enum class PixelFormat : std::uint8_t { YUYV };

struct CameraFrame {
  CameraId camera = CameraId::Top;
  Time time = 0;  // capture time, run clock
  std::uint64_t sequence = 0;
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::YUYV;
  // Camera pose in the torso frame at capture time (the body knows its head joints then).
  Eigen::Isometry3d cameraToTorso = Eigen::Isometry3d::Identity();
  std::shared_ptr<const std::vector<std::uint8_t>> pixels;  // shared, never copied between threads

  template <class V>
  void visit(V&& v) const {
    v("camera", camera), v("time", time), v("sequence", sequence), v("width", width), v("height", height);
    v("format", format);
    const Eigen::Matrix4d pose = cameraToTorso.matrix();
    v("cameraToTorso", pose);
    v("pixels", pixels);
  }
};

class Body {
 public:
  virtual ~Body() = default;
  // Plain words on what this body is, for run summaries ("minimal body: joint servos, no physics").
  virtual std::string description() const = 0;
  virtual Time cycleTime() const = 0;  // 12 ms on V6
  // The newest sensor frame. Bodies are called from the action thread while their own loop may run in
  // another thread, so implementations are thread-safe.
  virtual SensorFrame sensors() = 0;
  virtual void actuate(const ActuatorFrame& command) = 0;
  // The newest frame of a camera, or nothing if the body has no such camera or none was taken yet.
  virtual std::optional<CameraFrame> camera(CameraId /*id*/) { return std::nullopt; }
  // Bodies that move by a walk velocity instead of leg joints (the simulator's kinematic mode) say so;
  // motion then hands them (vx, vy m/s, vtheta rad/s) and poses the legs. Real bodies do not.
  virtual bool walksByVelocity() const { return false; }
  virtual void walkVelocity(const Eigen::Vector3f& /*velocity*/) {}
};

}  // namespace splkit

#include "framework/Body.h"

namespace splkit {

namespace {
constexpr const char* kJointNames[kJointCount] = {
    "HeadYaw",    "HeadPitch",   "LShoulderPitch", "LShoulderRoll",  "LElbowYaw",
    "LElbowRoll", "LWristYaw",   "LHipYawPitch",   "LHipRoll",       "LHipPitch",
    "LKneePitch", "LAnklePitch", "LAnkleRoll",     "RHipRoll",       "RHipPitch",
    "RKneePitch", "RAnklePitch", "RAnkleRoll",     "RShoulderPitch", "RShoulderRoll",
    "RElbowYaw",  "RElbowRoll",  "RWristYaw",      "LHand",          "RHand"};
}

const char* jointName(Joint j) {
  return kJointNames[static_cast<std::size_t>(j)];
}

std::optional<Joint> jointFromName(const std::string& name) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (name == kJointNames[i]) return static_cast<Joint>(i);
  }
  return std::nullopt;
}

}  // namespace splkit

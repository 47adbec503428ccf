#pragma once

// Checks shared by `splkit vision` and `splkit render` for what their flags say: numbers within readable
// bounds, the camera's name, a head pose the NAO can take. The flags' own CLI11 validators (CliChecks.h)
// refuse most of it first; these also hold when the tools are called as functions (tests) and for values
// that come as lists ("x,y,heading").

#include <stdexcept>
#include <string>

#include "perception/vision/CameraMounts.h"

namespace splkit {

// A command-line mistake (exit code 2): the message names the flag and the value.
struct ToolUsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Positions beyond this from the field's centre are no longer on or near the carpet (±5.2 x ±3.7 m
// for the SPL field with its border), so they are mistakes.
inline constexpr double kFieldReach = 10.0;  // m

// Throws ToolUsageError "<what> nan is not a finite number" or "<what> 12 is out of range -10..10 m".
void checkWithin(double v, double lo, double hi, const std::string& what, const std::string& unit);

// The whole of `text` as one finite number, else ToolUsageError "<what> 'abc' is not a number".
double parseNumber(const std::string& text, const std::string& what);

vision::Camera parseCamera(const std::string& name);

// The NAO's head joint limits (the pitch range narrowing with yaw), the torso's height and tilt.
void checkCameraPose(double headYaw, double headPitch, double torsoHeight, double torsoRoll,
                     double torsoPitch);

}  // namespace splkit

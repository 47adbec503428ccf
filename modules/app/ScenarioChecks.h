#pragma once

// Checks of a scenario beyond the ranges of its own keys: its text (valid UTF-8), its modules section
// (known modules, each with a map of parameters), the ball's speed against what a NAO can do, and what
// it asks of the robot and field models it runs with (poses the robot knows, places on the carpet, clear
// of the goal posts and of the other robots). Each refusal is a ConfigError at the offending entry
// (file:line); what is legal but unusual is a warning naming file:line.

#include <string>
#include <vector>

#include "field/FieldDescription.h"
#include "framework/Config.h"
#include "framework/ModuleFactory.h"
#include "modules/robot/RobotDescription.h"

namespace splkit {

struct Scenario;

// A NAO's kick sends the ball at a few m/s (the strongest SPL kicks reach about 5 m/s): a ball faster
// than kUnusualBallSpeed is warned about, one faster than kMaxBallSpeed (no robot could) refused.
inline constexpr double kUnusualBallSpeed = 6.0;  // m/s
inline constexpr double kMaxBallSpeed = 15.0;     // m/s
// What a robot occupies on the ground (a NAO's feet and arms, seen from above): for the goal post check.
inline constexpr double kRobotRadius = 0.1;  // m
// Two robots' centres closer than this are inside each other (the robot list's own check uses it too).
inline constexpr double kMinRobotDistance = 0.3;  // m

// Every key and scalar of the tree is valid UTF-8 (JSON output and terminals need it).
void checkUtf8(const ConfigNode& node);
// `modules:` maps names in `known` to maps of parameters (or nothing).
void checkModulesSection(const ConfigNode& modules, const std::vector<std::string>& known);
// A ball velocity [vx, vy] written at `where`.
void checkBallSpeed(const ConfigNode& where, double vx, double vy);
// Each module's section of the run's combined `modules:` configures that module (names, types, ranges):
// what the run's controller would refuse, refused at load (and by `splkit scenarios`).
void checkModuleParameters(const ConfigNode& modules, const ModuleFactory& factory);
// The poses MotionScript's steps ask for (in the run's combined `modules:`) are the robot model's.
void checkScriptedPoses(const ConfigNode& modules, const RobotDescription& robot);
// Poses, positions and kidnaps of `s` against the models it runs with.
void checkScenarioAgainstModels(const Scenario& s, const RobotDescription& robot,
                                const FieldDescription& field);

}  // namespace splkit

#include "modules/sim/MotionTrials.h"

#include <algorithm>
#include <cmath>

#include "framework/Random.h"
#include "modules/sim/SimRobot.h"
#include "modules/sim/SimWorld.h"
#include "motion/special/KeyframeMotion.h"

namespace splkit {

GetUpTrialResult runGetUpTrial(const FieldDescription& field, const RobotDescription& robot,
                               const GetUpTrialOptions& options) {
  Random random(streamSeed(options.seed, options.front ? 1 : 2));
  const std::string fallPose = options.front ? "fall_front" : "fall_back";
  const bool fromFallPose = options.seed % 2 == 0 && robot.motions.count(fallPose) > 0;

  // The starting pose: the protective fall pose's last frame (what a robot lies in after a caught fall)
  // or the stand pose, every joint perturbed and clamped to its range.
  JointArray<float> start = robot.pose("stand");
  if (fromFallPose) {
    for (const auto& frame : robot.motion(fallPose).frames) {
      for (std::size_t j = 0; j < kJointCount; ++j) {
        if (frame.target[j]) start[j] = *frame.target[j];
      }
    }
  }
  for (std::size_t j = 0; j < kJointCount; ++j) {
    const float noise = static_cast<float>(random.uniform(-options.jointNoise, options.jointNoise));
    start[j] = robot.clamp(static_cast<Joint>(j), start[j] + noise);
  }

  SimWorld world(field);
  SimRobotPlacement placement;
  placement.position = {random.uniform(-options.positionRange, options.positionRange),
                        random.uniform(-options.positionRange, options.positionRange) * 2.0 / 3.0};
  placement.yaw = random.uniform(-M_PI, M_PI);
  placement.pose = "stand";
  placement.stiffness = 0.2f;
  placement.lying = options.front ? SimLying::Front : SimLying::Back;
  SimRobot nao(world, robot, placement);

  const double cycle = toSeconds(robot.cycleTime);
  double t = 0.0;
  auto step = [&] {
    t += cycle;
    world.advanceTo(fromSeconds(t));
  };
  ActuatorFrame settle;
  settle.position = start;
  settle.stiffness.fill(0.2f);
  nao.command(settle);
  while (t < options.settleTime)
    step();

  motion::KeyframeMotion motion;
  motion.start(robot.motion(options.front ? "getup_front" : "getup_back"), nao.jointPositions(),
               robot.maxSpeeds(), t);
  GetUpTrialResult result;
  result.getUpTime = motion.duration();
  result.minHeightWhileHolding = 1e9;
  const double end = t + motion.duration() + options.holdTime;
  bool up = true;
  while (t < end) {
    // The command for the coming cycle, as a motion thread sends it ahead of the step.
    const motion::JointCommand c = motion.at(t + cycle);
    ActuatorFrame a;
    a.position = c.position;
    a.stiffness = c.stiffness;
    nao.command(a);
    step();
    if (motion.done(t)) {
      const double z = nao.torsoPose().translation().z();
      result.minHeightWhileHolding = std::min(result.minHeightWhileHolding, z);
      if (nao.fallen() || z < options.minTorsoHeight) up = false;
    }
  }
  result.finalTorsoHeight = nao.torsoPose().translation().z();
  result.finalTilt = std::acos(std::clamp(nao.torsoPose().linear()(2, 2), -1.0, 1.0));
  result.success = up;
  return result;
}

bool getUpTrial(const FieldDescription& field, const RobotDescription& robot, bool front,
                std::uint64_t seed) {
  GetUpTrialOptions options;
  options.front = front;
  options.seed = seed;
  return runGetUpTrial(field, robot, options).success;
}

}  // namespace splkit

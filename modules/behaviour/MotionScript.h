#pragma once

// Scripted behaviour for scenarios and tests: requests key poses, walks and kicks at given times, e.g.
//   MotionScript: {steps: [{at: 0.5, pose: stand, duration: 2.0}, {at: 6, pose: crouch},
//                          {at: 8, walk: [0.1, 0, 0]}, {at: 10, walk_to: [0.5, 0.2, 1.57]},
//                          {at: 20, kick: {ball: [0.2, 0.05], target: [2, 0]}}]}
// The real behaviour layer (state machines, roles, allocation) replaces it in game scenarios.

#include <vector>

#include "framework/Module.h"
#include "modules/motion/MotionKeys.h"
#include "motion/MotionRequest.h"

namespace splkit {

class MotionScript final : public Module {
 public:
  static constexpr const char* kName = "MotionScript";
  static constexpr const char* kDescription =
      "Requests key poses and walks at scripted times (scenarios and tests)";

  MotionScript();
  void cycle() override;

  struct Step {
    double at = 0.0;
    motion::MotionRequest request;
  };
  const std::vector<Step>& steps() const { return steps_; }

 private:
  std::vector<std::string> extraConfigKeys() const override { return {"steps"}; }
  void configureExtra(const ConfigNode& section) override;
  std::size_t stepCount() const { return steps_.size(); }
  static motion::MotionRequest kickStep(const ConfigNode& kick, std::uint32_t id);
  static motion::MotionRequest walkToStep(const ConfigNode& walkTo, std::uint32_t id);

  Output<motion::MotionRequest> request_{this, keys::motionRequest};
  std::vector<Step> steps_;
  std::size_t next_ = 0;
};

}  // namespace splkit

#pragma once

// Truth perception: the simulator's ground truth (sim.truth, and the other robots in sim.robots) turned
// into the percepts the cameras would give (TruthPercepts), with seeded noise and dropout, written to
// vision.top and vision.bottom once a cycle of the perception thread. For fast experiments: no camera
// is rendered in this mode. The field model comes from the run's services (RobotModels).

#include <optional>

#include "framework/Module.h"
#include "framework/Random.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimKeys.h"
#include "modules/sim/TruthPercepts.h"

namespace splkit {

class TruthPerception final : public Module {
 public:
  static constexpr const char* kName = "TruthPerception";
  static constexpr const char* kDescription =
      "Camera percepts from the simulator's ground truth, with noise and dropout";

  TruthPerception();
  void init() override;
  void cycle() override;

 private:
  Input<SimTruth> truth_{this, keys::simTruth};
  Input<SimRobotsTruth> others_{this, keys::simRobots, Need::Optional};
  Output<vision::CameraPercepts> top_{this, keys::visionTop};
  Output<vision::CameraPercepts> bottom_{this, keys::visionBottom};

  Parameter<TruthPerceptionParameters> percepts_{
      this, "percepts", {}, "What is seen, where the pixels lie, and the noise (TruthPercepts.h)"};
  Parameter<std::uint64_t> seed_{this, "seed", 1, "noise seed (the simulator sets one per robot)"};

  std::optional<TruthPerceiver> perceiver_;
  Random random_;
  std::uint64_t sequence_ = 0;
};

}  // namespace splkit

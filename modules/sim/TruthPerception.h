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

  Parameter<std::array<int, 2>> topSize_{this, "top_size", {640, 480}, "top camera image [width, height]"};
  Parameter<std::array<int, 2>> bottomSize_{
      this, "bottom_size", {320, 240}, "bottom camera image [width, height]"};
  Parameter<double> maxDistance_{this, "max_distance", 6.0, "m; nothing farther is seen", 0.1, 50.0};
  Parameter<double> sigma_{this, "sigma", 0.01, "m; position noise (each axis) next to the robot", 0.0, 5.0};
  Parameter<double> sigmaPerMetre_{this, "sigma_per_metre", 0.02, "m of noise per m of distance", 0.0, 5.0};
  Parameter<double> dropout_{this, "dropout", 0.0, "probability that a percept is missing", 0.0, 1.0};
  Parameter<double> minLineLength_{this, "min_line_length", 0.2, "m of a line in view to report it", 0.0,
                                   10.0};
  Parameter<std::uint64_t> seed_{this, "seed", 1, "noise seed (the simulator sets one per robot)"};

  std::optional<TruthPerceiver> perceiver_;
  Random random_;
  std::uint64_t sequence_ = 0;
};

}  // namespace splkit

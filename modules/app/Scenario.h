#pragma once

// A scenario file (config/scenarios/*.yaml): what to run in the simulator, for how long, with which
// seed, at which fidelity, with which robots where, which game, and which scripted events.
//
//   name: lineup
//   description: Two teams of seven line up in READY and stand
//   duration: 20
//   seed: 1
//   fidelity: kinematic            # or dynamic (full articulated physics)
//   physics_hz: 500
//   robot_model: nao_v6            # config/robots/nao_v6.yaml
//   threads: threads.yaml          # relative to the configuration folder
//   game: {state: initial, kick_off: 0, half_seconds: 600, referee: true,
//          inactive_seconds: 20, fallen_seconds: 15}   # the referee's "inactive player" limits
//   ball: {at: [0, 0], velocity: [0, 0]}
//   sensors: {joint_rad: 0.0005, gyro_rad_per_s: 0.005, ...}
//   kinematic: {velocity_noise: 0.05, slip: 0.03}
//   network: {loss: 0.1, delay: 0.005, jitter: 0.01, duplicate: 0, reorder: 0, reorder_delay: 0.1,
//             corrupt: 0, gamecontroller: {loss: 0}}   # the simulated radio (per receiver)
//   teams:
//     - number: 5
//       robots: [{player: 1, at: [-4.2, 0, 0], pose: stand}, ...]   # lying: front | back | left | right
//                                    # starts it on the ground (belly, back or that side down, as if
//                                    # fallen from standing at `at`)
//     - number: 12
//       robots: [...]
//   events:                        # robot: 1-based position in the list above (team 0's first)
//     - {at: 3, robot: 1, pause: planning}        # or resume: planning
//     - {at: 20, robot: 2, silent: true}          # its radio stops (false: it talks again)
//     - {at: 30, robot: 3, fall: front}           # front | back | left | right: a push that fells it
//     - {at: 40, robot: 1, kidnap: [x, y, yaw]}
//     - {at: 10, robot: 1, touch: chest, seconds: 0.5}   # chest | head_front | head_middle | head_rear
//     - {at: 12, robot: 1, penalize: pushing}     # any penalty of FACTS.md 5, by the referee
//     - {at: 15, ball: [x, y, vx, vy]}
//   cameras: {top: [640, 480], bottom: [320, 240],   # 160x120, 320x240, 640x480 or 1280x960
//             exposure: 1.0, colour_temperature: 5000, noise: 2.0, blur: 0.0,   # camera perception only
//             randomise: true, randomise_seed: 7}   # or each frame's look drawn (docs/simulator.md lists
//                                                   # the other imaging keys: carpet, light, background)
//   (a team may add jersey: blue | red | yellow | black | white | green | orange | purple | brown | gray)
//   modules: {MotionScript: {steps: [...]}}     # module parameters, the same for every robot
//   pictures: {localisation: [1, 2]}   # with --out: localisation.png of these robots (1-based positions
//                                      # in the list above, as events' robot:)

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/Body.h"
#include "framework/Config.h"
#include "modules/sim/KinematicRobot.h"
#include "modules/sim/Referee.h"
#include "modules/sim/SimBody.h"
#include "teamcomm/SimNetwork.h"

namespace splkit {

struct ScenarioRobot {
  int team = 0;  // 0 or 1
  int player = 1;
  Eigen::Vector3d at = Eigen::Vector3d(-1.0, 0.0, 0.0);  // x, y, yaw
  std::string pose = "stand";
  SimLying lying = SimLying::None;  // dynamic fidelity only; the kinematic stand-in starts standing
  ConfigNode node;                  // where it was written (absent for the default robot), for the checks
};

struct ScenarioEvent {
  enum class Kind { Pause, Resume, Silent, Talk, Fall, Kidnap, Touch, Penalize, Ball, Kick, KickTo };
  double at = 0.0;
  Kind kind = Kind::Pause;
  int robot = 0;                                     // index into Scenario::robots (0-based here), -1: none
  std::string thread;                                // pause, resume
  Eigen::Vector4d values = Eigen::Vector4d::Zero();  // fall: direction (x, y); kidnap: x, y, yaw; ball; kick:
                                                     // vx, vy; kick_to: x, y
  Touch touch = Touch::ChestButton;
  double seconds = 0.5;
  Penalty penalty = Penalty::None;
  ConfigNode node;  // where it was written, for the checks against the models
  std::string describe() const;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;
  double duration = 10.0;
  std::uint64_t seed = 1;
  std::string robot = "nao_v6";
  std::string threads = "threads.yaml";
  std::string fidelity = "dynamic";
  double physicsHz = 500.0;
  bool referee = true;
  RefereeRules rules;
  int kickOffTeam = 0;
  std::array<std::uint8_t, 2> teamNumbers{5, 12};
  Eigen::Vector2d ball = Eigen::Vector2d::Zero();
  Eigen::Vector2d ballVelocity = Eigen::Vector2d::Zero();
  SensorNoise noise;
  KinematicOptions kinematic;
  LinkOptions network;  // team messages (and the GameController's, unless gameControllerLink says)
  LinkOptions gameControllerLink;
  SimCameraSettings cameras;  // image sizes and imaging effects when perception runs on cameras
  std::array<vision::JerseyColour, 2> jerseys{vision::JerseyColour::Blue, vision::JerseyColour::Red};
  std::vector<ScenarioRobot> robots;
  std::vector<ScenarioEvent> events;      // in time order
  std::vector<int> localisationPictures;  // robots (indices into robots) that localisation.png shows
  Config config;                          // the whole file, for its modules section
};

// A scenario from an already loaded file (file names it in the result): its own keys, text and modules
// section checked, not yet against the robot and field models (loadScenario does that).
Scenario parseScenario(const Config& config, const std::filesystem::path& file);
// NAME (a file in <config>/scenarios) or a path to a YAML file, checked against the robot and field
// models it runs with (ScenarioChecks.h). Errors name the file and line.
Scenario loadScenario(const std::filesystem::path& configDir, const std::string& nameOrFile);
// The built-in scenarios, sorted by name; broken files are listed with their error.
struct ScenarioListing {
  std::string name;
  std::string description;
  std::string error;
};
std::vector<ScenarioListing> listScenarios(const std::filesystem::path& configDir);

}  // namespace splkit

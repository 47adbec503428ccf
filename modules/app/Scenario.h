#pragma once

// A scenario file (config/scenarios/*.yaml): what to run, for how long, with which seed, on which body,
// with which module parameters, and which faults to inject when.
//
//   name: stand
//   description: Stand up from the crouch, hold, crouch again
//   duration: 8
//   seed: 1
//   robot_model: nao_v6            # config/robots/nao_v6.yaml (a `robot:` map overrides its data)
//   threads: threads.yaml          # relative to the configuration folder
//   body: {initial_pose: crouch, joint_noise_rad: 0.001}
//   faults: [{at: 3.0, pause: planning}, {at: 5.0, resume: planning}]
//   modules: {MotionScript: {steps: [{at: 0.5, pose: stand}]}}

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "framework/Config.h"

namespace splkit {

struct FaultEvent {
  double at = 0.0;
  std::string action;  // "pause" or "resume"
  std::string thread;
};

struct Scenario {
  std::string name;
  std::string description;
  std::filesystem::path file;
  double duration = 10.0;
  std::uint64_t seed = 1;
  std::string robot = "nao_v6";
  std::string threads = "threads.yaml";
  std::string initialPose;
  double jointNoiseRad = 0.0;
  std::vector<FaultEvent> faults;
  Config config;  // the whole file, for its modules section
};

// NAME (a file in <config>/scenarios) or a path to a YAML file. Errors name the file (and line).
Scenario loadScenario(const std::filesystem::path& configDir, const std::string& nameOrFile);
// The built-in scenarios, sorted by name; broken files are listed with their error.
struct ScenarioListing {
  std::string name;
  std::string description;
  std::string error;
};
std::vector<ScenarioListing> listScenarios(const std::filesystem::path& configDir);

}  // namespace splkit

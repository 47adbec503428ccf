#pragma once

// Runs a scenario in lockstep over the minimal built-in body and reports what happened. The simulator
// issue replaces the body with the Bullet world; the run loop and the summary stay.

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace splkit {

struct SimOptions {
  std::filesystem::path configDir;
  std::string scenario = "stand";
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  bool parallel = true;  // lockstep threads on their own OS threads (same results either way)
  // Called about every simulated second with (simulated seconds, total seconds).
  std::function<void(double, double)> progress;
};

// Throws ConfigError / ControllerError / std::runtime_error on bad input, before anything runs.
nlohmann::json runSimulation(const SimOptions& options);

}  // namespace splkit

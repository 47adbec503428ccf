#include "modules/app/SimRun.h"

#include <chrono>

#include "framework/Broker.h"
#include "framework/Controller.h"
#include "framework/Hash.h"
#include "modules/app/ModuleRegistry.h"
#include "modules/app/Scenario.h"
#include "modules/body/MinimalBody.h"
#include "motion/MotionRequest.h"

namespace splkit {

nlohmann::json runSimulation(const SimOptions& options) {
  const Scenario scenario = loadScenario(options.configDir, options.scenario);
  const double duration = options.duration.value_or(scenario.duration);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);

  // Layers: module defaults, then the robot, then the scenario.
  const Config config =
      Config::loadFile((options.configDir / "modules.yaml").string())
          .overlay(Config::loadFile((options.configDir / "robots" / (scenario.robot + ".yaml")).string()))
          .overlay(scenario.config);
  const RobotDescription robot = RobotDescription::fromConfig(config.root()["robot"]);
  MinimalBody body(robot, {scenario.initialPose, scenario.jointNoiseRad, seed});

  Memory memory;
  Broker broker;
  ModuleFactory factory;
  registerModules(factory);
  Controller controller(memory, broker, factory, ModuleEnvironment{nullptr, nullptr, &body, &config});
  const Config threads = Config::loadFile((options.configDir / scenario.threads).string());
  controller.configure(threads.root(), config.root()["modules"]);
  for (const auto& f : scenario.faults)
    controller.order(f.thread);  // unknown thread: error before running

  ControllerOptions copts;
  copts.mode = ClockMode::Lockstep;
  copts.parallel = options.parallel;
  const auto wallStart = std::chrono::steady_clock::now();
  controller.start(copts);

  nlohmann::json events = nlohmann::json::array();
  std::size_t nextFault = 0;
  const Time end = fromSeconds(duration);
  const Time cycle = body.cycleTime();
  Time nextProgress = kNanosPerSecond;
  controller.stepTo(0);  // the cycles due at t = 0 see the body's first frame
  for (Time t = cycle; t <= end; t += cycle) {
    while (nextFault < scenario.faults.size() && fromSeconds(scenario.faults[nextFault].at) <= t) {
      const FaultEvent& f = scenario.faults[nextFault++];
      controller.setPaused(f.thread, f.action == "pause");
      events.push_back({{"time", toSeconds(t)}, {"event", f.action}, {"thread", f.thread}});
    }
    body.step(t);
    controller.stepTo(t);
    if (options.progress && t >= nextProgress) {
      options.progress(toSeconds(t), duration);
      nextProgress += kNanosPerSecond;
    }
  }
  controller.stop();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  const double simSeconds = toSeconds(controller.now());

  nlohmann::json threadStats = nlohmann::json::array();
  std::uint64_t errors = 0;
  for (const auto& s : controller.stats()) {
    errors += s.errors;
    threadStats.push_back({{"name", s.name},
                           {"cycles", s.cycles},
                           {"skipped", s.skipped},
                           {"errors", s.errors},
                           {"cycle_mean_us", s.durationMeanUs},
                           {"cycle_p99_us", s.durationP99Us},
                           {"cycle_max_us", s.durationMaxUs},
                           {"modules", controller.order(s.name)}});
  }
  std::uint64_t writes = 0;
  for (int p = 0; p < memory.producerCount(); ++p)
    writes += memory.view(p).writesPublished();

  nlohmann::json summary = {
      {"scenario", scenario.name},
      {"scenario_file", scenario.file.string()},
      {"seed", seed},
      {"sim_seconds", simSeconds},
      {"wall_seconds", wall},
      {"rtf", wall > 0 ? simSeconds / wall : 0.0},
      {"log_digest", toHex(controller.digest())},
      {"clock", "lockstep"},
      {"body", body.description()},
      {"physics", false},
      {"threads", threadStats},
      {"memory_writes", writes},
      {"module_errors", errors},
      {"events", events},
  };
  if (memory.hasKey("motion.status")) {
    auto status = memory.getData<motion::MotionStatus>("motion.status");
    if (status) summary["final_motion"] = valueToJson(*status);
  }
  return summary;
}

}  // namespace splkit

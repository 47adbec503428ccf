// The splkit program: one executable, subcommands (DESIGN.md, command-line contract).

#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "framework/Config.h"
#include "framework/Controller.h"
#include "framework/Logging.h"
#include "modules/app/AhpTool.h"
#include "modules/app/Benchmarks.h"
#include "modules/app/GcTool.h"
#include "modules/app/Paths.h"
#include "modules/app/Scenario.h"
#include "modules/app/SimRun.h"
#include "modules/app/VisionTool.h"

#ifndef SPLKIT_VERSION
#define SPLKIT_VERSION "0.0.0"
#endif

namespace fs = std::filesystem;
using namespace splkit;

namespace {

void writeJson(const std::string& file, const nlohmann::json& j) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file + ": cannot write");
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(file + ": write failed");
}

int runSim(const std::string& configDir, const std::string& scenario, std::optional<double> duration,
           std::optional<std::uint64_t> seed, std::optional<std::string> fidelity, const std::string& outDir,
           bool sequential, bool realtime, bool quiet, int physicsThreads, const std::string& perception) {
  SimOptions options;
  options.perception = perception;
  options.physicsThreads = physicsThreads;
  options.configDir = findConfigDir(configDir);
  options.scenario = scenario;
  options.duration = duration;
  options.seed = seed;
  options.fidelity = std::move(fidelity);
  options.parallel = !sequential;
  options.realtime = realtime;
  options.pictures = outDir;
  const bool tty = isatty(fileno(stderr)) != 0;
  if (!quiet) {
    options.progress = [tty](double t, double total) {
      if (tty) {
        std::fprintf(stderr, "\rsim %.0f / %.0f s", t, total);
      } else if (static_cast<int>(t) % 10 == 0) {
        std::fprintf(stderr, "sim %.0f / %.0f s\n", t, total);
      }
    };
  }
  const nlohmann::json summary = runSimulation(options);
  if (!quiet && tty) std::fprintf(stderr, "\n");
  if (!outDir.empty()) {
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec) throw std::runtime_error(outDir + ": cannot create folder: " + ec.message());
    writeJson((fs::path(outDir) / "summary.json").string(), summary);
  }
  std::printf("scenario %s (seed %llu, %s): %.1f s simulated in %.3f s wall (rtf %.1f)\n",
              summary["scenario"].get<std::string>().c_str(),
              static_cast<unsigned long long>(summary["seed"].get<std::uint64_t>()),
              summary["fidelity"].get<std::string>().c_str(), summary["sim_seconds"].get<double>(),
              summary["wall_seconds"].get<double>(), summary["rtf"].get<double>());
  std::printf("body: %s; %zu robots, %d falls, ball travelled %.2f m\n",
              summary["body"].get<std::string>().c_str(), summary["robots"].size(),
              summary["falls"].get<int>(), summary["ball_distance_m"].get<double>());
  if (summary.contains("game_state")) {
    std::printf("game: %s, score %d:%d\n", summary["game_state"].get<std::string>().c_str(),
                summary["score"][0].get<int>(), summary["score"][1].get<int>());
  }
  std::printf("log_digest %s, %llu module errors\n", summary["log_digest"].get<std::string>().c_str(),
              static_cast<unsigned long long>(summary["module_errors"].get<std::uint64_t>()));
  if (!outDir.empty()) std::printf("wrote %s\n", (fs::path(outDir) / "summary.json").string().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"splkit: a robot program framework for RoboCup SPL teams, with a simulated NAO"};
  app.set_version_flag("--version", std::string("splkit ") + SPLKIT_VERSION);
  app.require_subcommand(1);
  std::string configDir;
  app.add_option("--config", configDir, "Configuration folder (default: found beside the executable)");
  std::string logLevel;
  app.add_option("--log-level", logLevel,
                 "trace, debug, info, warn, error or off (default: $SPLKIT_LOG_LEVEL or info)");

  auto* sim = app.add_subcommand("sim", "Run a simulated scenario in lockstep and write a summary");
  std::string scenario = "stand";
  std::optional<double> duration;
  std::optional<std::uint64_t> seed;
  std::string outDir;
  std::optional<std::string> fidelity;
  std::string perception = "truth";
  bool realtime = false, sequential = false, quiet = false;
  int physicsThreads = defaultPhysicsThreads();
  sim->add_option("--scenario", scenario, "Built-in scenario name or a YAML file")->capture_default_str();
  sim->add_option("--duration", duration, "Simulated seconds (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  sim->add_option("--seed", seed, "Random seed (default: the scenario's)");
  sim->add_option("--out", outDir, "Folder for summary.json");
  sim->add_option("--fidelity", fidelity, "dynamic|kinematic (default: the scenario's)")
      ->check(CLI::IsMember({"dynamic", "kinematic"}));
  sim->add_option("--perception", perception,
                  "camera (render the cameras, run vision) | truth (percepts from the ground truth)")
      ->check(CLI::IsMember({"camera", "truth"}));
  sim->add_flag("--realtime", realtime,
                "Pace the lockstep run on the wall clock (to watch it; the results do not change)");
  sim->add_flag("--sequential", sequential, "Run lockstep threads one after another on one OS thread");
  sim->add_flag("--quiet", quiet, "No progress output");
  sim->add_option("--physics-threads", physicsThreads,
                  "Threads for the physics step's per-robot work (default: 2 on a machine with two or more "
                  "cores; the results do not change)")
      ->check(CLI::Range(1, 64));

  auto* scenarios = app.add_subcommand("scenarios", "List the built-in scenarios");

  auto* bench = app.add_subcommand(
      "bench", "Run a benchmark (memory, controller, sim, teamcomm, allocation, walk, vision)");
  std::string benchName;
  std::string jsonFile;
  BenchOptions benchOptions;
  bench->add_option("name", benchName, "memory | controller | sim | teamcomm | allocation | walk | vision")
      ->required()
      ->check(CLI::IsMember({"memory", "controller", "sim", "teamcomm", "allocation", "walk", "vision"}));
  bench->add_option("--json", jsonFile, "Write the figures as JSON to this file");
  bench->add_option("--seconds", benchOptions.seconds, "Seconds per timed phase (controller)")
      ->check(CLI::Range(0.5, 3600.0));
  bench->add_flag("--quick", benchOptions.quick, "Short run (smoke test)");
  bench
      ->add_option("--settings", benchOptions.settings,
                   "vision: only these imaging settings (nominal, noisiest, darkest, bright, warm_3000K, "
                   "cool_8000K, blurred)")
      ->delimiter(',');

  auto* visionTool = app.add_subcommand(
      "vision",
      "Run the vision pipeline on one image (PNG/JPG, or raw YUYV with --size) and write its percepts");
  VisionToolOptions visionOptions;
  visionTool->add_option("image", visionOptions.image, "Image file")->required();
  visionTool->add_option("--camera", visionOptions.camera, "top|bottom")->capture_default_str();
  visionTool->add_option("--json", visionOptions.json, "Write the percepts as JSON to this file");
  visionTool->add_option("--annotate", visionOptions.annotate,
                         "Write the image with the percepts drawn (PNG)");
  visionTool->add_option("--size", visionOptions.size, "WxH of a raw YUYV image (e.g. 640x480)");
  visionTool->add_option("--head-yaw", visionOptions.headYaw, "rad")->capture_default_str();
  visionTool->add_option("--head-pitch", visionOptions.headPitch, "rad, positive looks down")
      ->capture_default_str();
  visionTool->add_option("--torso-height", visionOptions.torsoHeight, "m above the ground")
      ->capture_default_str();
  visionTool->add_option("--torso-roll", visionOptions.torsoRoll, "rad")->capture_default_str();
  visionTool->add_option("--torso-pitch", visionOptions.torsoPitch, "rad")->capture_default_str();
  visionTool
      ->add_option("--fov", visionOptions.fov,
                   "Horizontal,vertical field of view in degrees (default 60.9,47.6)")
      ->delimiter(',')
      ->expected(2);

  auto* renderTool = app.add_subcommand(
      "render", "Render one simulated camera image of a scene (PNG/JPG, or raw YUYV with a .yuv name)");
  RenderToolOptions renderOptions;
  renderTool->add_option("out", renderOptions.out, "Output file")->required();
  renderTool->add_option("--camera", renderOptions.camera, "top|bottom")->capture_default_str();
  renderTool->add_option("--size", renderOptions.size, "WxH")->capture_default_str();
  renderTool->add_option("--robot", renderOptions.robot, "x,y,heading of the robot whose camera it is")
      ->delimiter(',')
      ->expected(3);
  renderTool->add_option("--ball", renderOptions.ball, "x,y of the ball on the field")
      ->delimiter(',')
      ->expected(2);
  bool noBall = false;
  renderTool->add_flag("--no-ball", noBall, "No ball in the scene");
  renderTool->add_option("--other", renderOptions.others,
                         "Another robot: x,y,heading,jersey colour (repeatable)");
  renderTool->add_option("--head-yaw", renderOptions.headYaw, "rad")->capture_default_str();
  renderTool->add_option("--head-pitch", renderOptions.headPitch, "rad")->capture_default_str();
  renderTool->add_option("--exposure", renderOptions.exposure, "Gain on the light")->capture_default_str();
  renderTool->add_option("--colour-temperature", renderOptions.colourTemperature, "K")->capture_default_str();
  renderTool->add_option("--noise", renderOptions.noise, "Sensor noise sigma on Y")->capture_default_str();
  renderTool->add_option("--blur", renderOptions.blur, "0..1")->capture_default_str();
  renderTool->add_option("--seed", renderOptions.seed, "Noise seed")->capture_default_str();

  auto* gc = app.add_subcommand("gc", "GameController packets");
  gc->require_subcommand(1);
  auto* gcDecode = gc->add_subcommand(
      "decode", "Decode a GameController packet (118 bytes; a 32-byte return packet with --return) to JSON");
  std::string gcFile;
  std::string gcLeague = "spl";
  int gcVersion = 18;
  int gcReturnVersion = 4;
  bool gcReturn = false;
  gcDecode->add_option("file", gcFile, "Packet file, or - for standard input")->required();
  gcDecode->add_option("--league", gcLeague, "League whose protocol the packet follows")
      ->capture_default_str();
  gcDecode->add_option("--version", gcVersion, "RoboCupGameControlData version")->capture_default_str();
  gcDecode->add_option("--return-version", gcReturnVersion, "RoboCupGameControlReturnData version")
      ->capture_default_str();
  gcDecode->add_flag("--return", gcReturn, "The file is a robot's return packet (RGrt)");

  auto* ahpTool = app.add_subcommand(
      "ahp", "Work through one AHP decision (task nature, costs, winner) from a YAML file");
  std::string ahpFile;
  std::string ahpJson;
  ahpTool->add_option("file", ahpFile, "YAML file: the task nature and the options' costs")->required();
  ahpTool->add_option("--json", ahpJson, "Write the weights, CRs, fitness and winner as JSON to this file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (!logLevel.empty()) {
    spdlog::level::level_enum level;
    if (!parseLogLevel(logLevel, level)) {
      std::cerr << "splkit: --log-level: unknown level '" << logLevel << "'\n";
      return 2;
    }
    setLogLevel(level);
  }

  try {
    if (*sim) {
      return runSim(configDir, scenario, duration, seed, fidelity, outDir, sequential, realtime, quiet,
                    physicsThreads, perception);
    }
    if (*scenarios) {
      for (const auto& s : listScenarios(findConfigDir(configDir))) {
        if (s.error.empty()) {
          std::printf("%-16s %s\n", s.name.c_str(), s.description.c_str());
        } else {
          std::printf("%-16s (broken: %s)\n", s.name.c_str(), s.error.c_str());
        }
      }
      return 0;
    }
    if (*ahpTool) return runAhp(ahpFile, ahpJson, std::cout, std::cerr);
    if (*visionTool) return runVision(visionOptions, std::cout, std::cerr);
    if (*renderTool) {
      if (noBall) renderOptions.ball.clear();
      return runRender(renderOptions, findConfigDir(configDir).string(), std::cout, std::cerr);
    }
    if (*gcDecode) {
      return runGcDecode(gcFile, gcLeague, gcVersion, std::cout, std::cerr, gcReturn, gcReturnVersion);
    }
    if (*bench) {
      nlohmann::json result = benchName == "memory"       ? benchMemory(benchOptions)
                              : benchName == "controller" ? benchController(benchOptions)
                              : benchName == "teamcomm"
                                  ? benchTeamComm(benchOptions, findConfigDir(configDir))
                              : benchName == "allocation" ? benchAllocation(benchOptions)
                              : benchName == "walk"       ? benchWalk(benchOptions, findConfigDir(configDir))
                              : benchName == "vision" ? benchVision(benchOptions, findConfigDir(configDir))
                                                      : benchSim(benchOptions, findConfigDir(configDir));
      result["benchmark"] = benchName;
      if (!jsonFile.empty()) {
        writeJson(jsonFile, result);
        std::printf("wrote %s\n", jsonFile.c_str());
      }
      return 0;
    }
  } catch (const ConfigError& e) {
    std::cerr << "splkit: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "splkit: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

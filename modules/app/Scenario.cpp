#include "modules/app/Scenario.h"

#include <algorithm>
#include <system_error>

namespace splkit {

namespace fs = std::filesystem;

namespace {

Scenario parse(const Config& config, const fs::path& file) {
  const ConfigNode root = config.root();
  if (!root.isMap()) root.fail("a scenario file is a map (name, duration, seed, ...)");
  root.checkKeys({"name", "description", "duration", "seed", "robot_model", "robot", "threads", "body",
                  "faults", "modules"});
  Scenario s;
  s.file = file;
  s.config = config;
  s.name = root.get<std::string>("name", file.stem().string());
  s.description = root.get<std::string>("description", "");
  if (root.has("duration")) s.duration = root["duration"].asInRange<double>(0.001, 86400.0);
  s.seed = root.get<std::uint64_t>("seed", 1);
  s.robot = root.get<std::string>("robot_model", s.robot);
  s.threads = root.get<std::string>("threads", s.threads);
  if (root.has("body")) {
    const ConfigNode body = root["body"];
    body.checkKeys({"initial_pose", "joint_noise_rad"});
    s.initialPose = body.get<std::string>("initial_pose", "");
    if (body.has("joint_noise_rad")) s.jointNoiseRad = body["joint_noise_rad"].asInRange<double>(0.0, 0.5);
  }
  if (root.has("faults")) {
    const ConfigNode faults = root["faults"];
    if (!faults.isSequence()) faults.fail("expected a list of {at, pause|resume: thread}");
    for (const auto& f : faults.elements()) {
      f.checkKeys({"at", "pause", "resume"});
      FaultEvent e;
      e.at = f["at"].asInRange<double>(0.0, 86400.0);
      if (f.has("pause") == f.has("resume")) f.fail("a fault needs exactly one of 'pause' or 'resume'");
      e.action = f.has("pause") ? "pause" : "resume";
      e.thread = f.required<std::string>(e.action);
      s.faults.push_back(e);
    }
    std::stable_sort(s.faults.begin(), s.faults.end(),
                     [](const auto& a, const auto& b) { return a.at < b.at; });
  }
  return s;
}

}  // namespace

Scenario loadScenario(const fs::path& configDir, const std::string& nameOrFile) {
  fs::path file = nameOrFile;
  std::error_code ec;
  const bool looksLikeFile =
      nameOrFile.find('/') != std::string::npos || file.extension() == ".yaml" || file.extension() == ".yml";
  if (!looksLikeFile) {
    file = configDir / "scenarios" / (nameOrFile + ".yaml");
    if (!fs::exists(file, ec)) {
      std::string known;
      for (const auto& l : listScenarios(configDir))
        known += (known.empty() ? "" : ", ") + l.name;
      throw ConfigError({file.string(), 0, 0},
                        "no scenario named '" + nameOrFile + "' (built-in: " + known + ")");
    }
  }
  return parse(Config::loadFile(file.string()), file);
}

std::vector<ScenarioListing> listScenarios(const fs::path& configDir) {
  std::vector<ScenarioListing> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(configDir / "scenarios", ec)) {
    if (entry.path().extension() != ".yaml") continue;
    ScenarioListing l;
    l.name = entry.path().stem().string();
    try {
      const Scenario s = parse(Config::loadFile(entry.path().string()), entry.path());
      l.description = s.description;
    } catch (const ConfigError& e) {
      l.error = e.what();
    }
    out.push_back(l);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

}  // namespace splkit

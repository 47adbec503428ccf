#include "modules/app/Scenario.h"

#include "framework/InputLimits.h"
#include "framework/Logging.h"

#include <fmt/format.h>
#include <algorithm>
#include <map>
#include <sstream>
#include <system_error>

#include "modules/app/ModuleRegistry.h"
#include "modules/app/ScenarioChecks.h"
#include "modules/app/ScenarioSections.h"
#include "modules/assembly/RobotConfig.h"
#include "modules/teamcomm/TeamNumber.h"

namespace splkit {

namespace fs = std::filesystem;

namespace {

// A name from a fixed list; anything else is "unknown <what> 'x' (the names)".
template <class T>
T byName(const ConfigNode& n, const std::map<std::string, T>& names, const char* what) {
  const auto s = n.as<std::string>();
  const auto it = names.find(s);
  if (it == names.end()) {
    std::string known;
    for (const auto& entry : names)
      known += (known.empty() ? "" : ", ") + entry.first;
    n.fail(std::string("unknown ") + what + " '" + s + "' (" + known + ")");
  }
  return it->second;
}

GameState parseState(const ConfigNode& n) {
  static const std::map<std::string, GameState> names = {{"initial", GameState::Initial},
                                                         {"standby", GameState::Standby},
                                                         {"ready", GameState::Ready},
                                                         {"set", GameState::Set},
                                                         {"playing", GameState::Playing}};
  return byName(n, names, "game state");
}

Penalty parsePenalty(const ConfigNode& n) {
  static const std::map<std::string, Penalty> names = {
      {"illegal_ball_contact", Penalty::IllegalBallContact},
      {"pushing", Penalty::PlayerPushing},
      {"illegal_motion_in_set", Penalty::IllegalMotionInSet},
      {"inactive", Penalty::InactivePlayer},
      {"illegal_position", Penalty::IllegalPosition},
      {"leaving_the_field", Penalty::LeavingTheField},
      {"request_for_pickup", Penalty::RequestForPickup},
      {"local_game_stuck", Penalty::LocalGameStuck},
      {"illegal_position_in_set", Penalty::IllegalPositionInSet},
      {"player_stance", Penalty::PlayerStance}};
  return byName(n, names, "penalty");
}

vision::JerseyColour parseJersey(const ConfigNode& n) {
  using J = vision::JerseyColour;
  static const std::map<std::string, J> names = {
      {"blue", J::Blue},   {"red", J::Red},     {"yellow", J::Yellow}, {"black", J::Black},
      {"white", J::White}, {"green", J::Green}, {"orange", J::Orange}, {"purple", J::Purple},
      {"brown", J::Brown}, {"gray", J::Gray}};
  return byName(n, names, "jersey colour");
}

void parseGame(const ConfigNode& g, Scenario& s) {
  g.checkKeys({"state", "kick_off", "team_numbers", "referee", "initial_seconds", "standby_seconds",
               "ready_seconds", "set_seconds", "half_seconds", "penalty_seconds", "second_half",
               "inactive_seconds", "fallen_seconds"});
  s.referee = g.get<bool>("referee", true);
  if (g.has("kick_off")) s.kickOffTeam = g["kick_off"].asInRange<int>(0, 1);
  if (g.has("team_numbers")) {
    const ConfigNode t = g["team_numbers"];
    if (!t.isSequence() || t.size() != 2) t.fail("expected [team number, team number]");
    for (std::size_t i = 0; i < 2; ++i)
      s.teamNumbers[i] = teamNumberFrom(t[i]);
    if (s.teamNumbers[0] == s.teamNumbers[1]) g["team_numbers"].fail("the two teams need different numbers");
  }
  RefereeRules& r = s.rules;
  auto seconds = [&](const char* key, double& value) {
    if (g.has(key)) value = g[key].asInRange<double>(0.0, 3600.0);
  };
  seconds("initial_seconds", r.initialSeconds);
  seconds("standby_seconds", r.standbySeconds);
  seconds("ready_seconds", r.readySeconds);
  seconds("set_seconds", r.setSeconds);
  seconds("half_seconds", r.halfSeconds);
  seconds("penalty_seconds", r.penaltySeconds);
  seconds("inactive_seconds", r.inactiveLimitSeconds);
  seconds("fallen_seconds", r.fallenLimitSeconds);
  r.secondHalf = g.get<bool>("second_half", r.secondHalf);
  if (g.has("state")) {
    // Starting later in the timeline: the states before it take no time.
    const GameState start = parseState(g["state"]);
    const GameState order[] = {GameState::Initial, GameState::Standby, GameState::Ready, GameState::Set,
                               GameState::Playing};
    double* durations[] = {&r.initialSeconds, &r.standbySeconds, &r.readySeconds, &r.setSeconds};
    for (int i = 0; i < 4 && order[i] != start; ++i)
      *durations[i] = 0.0;
  }
  if (r.halfSeconds <= 0.0) g["half_seconds"].fail("a half lasts more than 0 s");
}

ScenarioEvent parseEvent(const ConfigNode& e, std::size_t robotCount) {
  e.checkKeys({"at", "robot", "pause", "resume", "silent", "fall", "kidnap", "touch", "seconds", "penalize",
               "ball", "kick", "kick_to"});
  ScenarioEvent ev;
  ev.node = e;
  ev.at = e.required<double>("at");
  if (!(ev.at >= 0.0 && ev.at <= limits::kSimSeconds))
    e["at"].fail(fmt::format("an event's time is within 0..{:g} s", limits::kSimSeconds));
  int kinds = 0;
  for (const char* k :
       {"pause", "resume", "silent", "fall", "kidnap", "touch", "penalize", "ball", "kick", "kick_to"})
    kinds += e.has(k) ? 1 : 0;
  if (kinds != 1)
    e.fail(
        "an event needs exactly one of pause, resume, silent, fall, kidnap, touch, penalize, ball, kick, "
        "kick_to");
  const bool needsRobot = !e.has("ball") && !e.has("kick") && !e.has("kick_to");
  ev.robot = -1;
  if (needsRobot) {
    const int r = e.required<int>("robot");
    if (r < 1 || static_cast<std::size_t>(r) > robotCount)
      e["robot"].fail("robot " + std::to_string(r) + " does not exist (the scenario has " +
                      std::to_string(robotCount) + ", numbered from 1)");
    ev.robot = r - 1;
  } else if (e.has("robot")) {
    e["robot"].fail("a ball or kick event is for no robot");
  }
  if (e.has("pause") || e.has("resume")) {
    ev.kind = e.has("pause") ? ScenarioEvent::Kind::Pause : ScenarioEvent::Kind::Resume;
    ev.thread = e.required<std::string>(e.has("pause") ? "pause" : "resume");
  } else if (e.has("silent")) {
    ev.kind = e["silent"].as<bool>() ? ScenarioEvent::Kind::Silent : ScenarioEvent::Kind::Talk;
  } else if (e.has("fall")) {
    ev.kind = ScenarioEvent::Kind::Fall;
    const auto dir = e["fall"].as<std::string>();
    if (dir == "front")
      ev.values.head<2>() = Eigen::Vector2d(1, 0);
    else if (dir == "back")
      ev.values.head<2>() = Eigen::Vector2d(-1, 0);
    else if (dir == "left")
      ev.values.head<2>() = Eigen::Vector2d(0, 1);
    else if (dir == "right")
      ev.values.head<2>() = Eigen::Vector2d(0, -1);
    else
      e["fall"].fail("a fall is front, back, left or right, not '" + dir + "'");
  } else if (e.has("kidnap")) {
    ev.kind = ScenarioEvent::Kind::Kidnap;
    ev.values.head<3>() = scenarioNumbers<3>(e["kidnap"], "[x, y, yaw]");
  } else if (e.has("touch")) {
    ev.kind = ScenarioEvent::Kind::Touch;
    static const std::map<std::string, Touch> names = {{"chest", Touch::ChestButton},
                                                       {"head_front", Touch::HeadFront},
                                                       {"head_middle", Touch::HeadMiddle},
                                                       {"head_rear", Touch::HeadRear}};
    ev.touch = byName(e["touch"], names, "touch");
    if (e.has("seconds")) ev.seconds = e["seconds"].asInRange<double>(0.01, 60.0);
  } else if (e.has("penalize")) {
    ev.kind = ScenarioEvent::Kind::Penalize;
    ev.penalty = parsePenalty(e["penalize"]);
  } else if (e.has("ball")) {
    ev.kind = ScenarioEvent::Kind::Ball;
    ev.values = scenarioNumbers<4>(e["ball"], "[x, y, vx, vy]");
    checkBallSpeed(e["ball"], ev.values[2], ev.values[3]);
  } else if (e.has("kick")) {
    // The ball given a velocity where it lies, as a kick gives it: the ball moves, it does not jump.
    ev.kind = ScenarioEvent::Kind::Kick;
    ev.values.head<2>() = scenarioNumbers<2>(e["kick"], "[vx, vy]");
    checkBallSpeed(e["kick"], ev.values[0], ev.values[1]);
  } else {
    // Kicked where it lies just hard enough to come to rest at (x, y): a pass to a place.
    ev.kind = ScenarioEvent::Kind::KickTo;
    ev.values.head<2>() = scenarioNumbers<2>(e["kick_to"], "[x, y]");
  }
  if (e.has("seconds") && ev.kind != ScenarioEvent::Kind::Touch) e["seconds"].fail("only a touch lasts");
  return ev;
}

void parseBall(const ConfigNode& b, Scenario& s) {
  b.checkKeys({"at", "velocity"});
  if (b.has("at")) s.ball = scenarioNumbers<2>(b["at"], "[x, y]");
  if (b.has("velocity")) {
    s.ballVelocity = scenarioNumbers<2>(b["velocity"], "[vx, vy]");
    checkBallSpeed(b["velocity"], s.ballVelocity.x(), s.ballVelocity.y());
  }
}

ScenarioRobot parseRobot(const ConfigNode& r, int team, const std::vector<ScenarioRobot>& earlier) {
  r.checkKeys({"player", "at", "pose", "lying"});
  ScenarioRobot robot;
  robot.node = r;
  robot.team = team;
  robot.player = r.required<int>("player");
  if (robot.player < 1 || robot.player > static_cast<int>(kMaxPlayers))
    r["player"].fail("player numbers are 1.." + std::to_string(kMaxPlayers));
  for (const auto& other : earlier) {
    if (other.team == team && other.player == robot.player)
      r["player"].fail("player " + std::to_string(robot.player) + " is listed twice in this team");
  }
  if (!r.has("at")) r.fail("missing required key 'at' ([x, y, yaw])");
  robot.at = scenarioNumbers<3>(r["at"], "[x, y, yaw]");
  for (std::size_t k = 0; k < earlier.size(); ++k) {
    // Two NAOs placed inside each other would be blown apart by the physics.
    if ((earlier[k].at.head<2>() - robot.at.head<2>()).norm() < kMinRobotDistance)
      r["at"].fail("closer than 0.3 m to robot " + std::to_string(k + 1) + " of the list");
  }
  robot.pose = r.get<std::string>("pose", robot.pose);
  if (r.has("lying")) {
    const auto lying = r["lying"].as<std::string>();
    if (lying == "front") {
      robot.lying = SimLying::Front;
    } else if (lying == "back") {
      robot.lying = SimLying::Back;
    } else if (lying == "left") {
      robot.lying = SimLying::Left;
    } else if (lying == "right") {
      robot.lying = SimLying::Right;
    } else {
      r["lying"].fail("expected front, back, left or right, got '" + lying + "'");
    }
  }
  return robot;
}

void parseTeams(const ConfigNode& teams, Scenario& s) {
  if (!teams.isSequence() || teams.elements().empty() || teams.elements().size() > 2)
    teams.fail("expected a list of one or two teams, each {number, robots}");
  int t = 0;
  for (const auto& team : teams.elements()) {
    team.checkKeys({"number", "robots", "jersey"});
    if (team.has("jersey")) s.jerseys[static_cast<std::size_t>(t)] = parseJersey(team["jersey"]);
    if (team.has("number")) s.teamNumbers[static_cast<std::size_t>(t)] = teamNumberFrom(team["number"]);
    if (!team.has("robots")) team.fail("missing required key 'robots'");
    const ConfigNode robots = team["robots"];
    if (!robots.isSequence() || robots.elements().size() > 7)
      robots.fail("expected a list of at most 7 robots (an SPL team)");
    for (const auto& r : robots.elements())
      s.robots.push_back(parseRobot(r, t, s.robots));
    ++t;
  }
  if (s.teamNumbers[0] == s.teamNumbers[1]) teams.fail("the two teams need different numbers");
}

void parseEvents(const ConfigNode& events, Scenario& s) {
  if (!events.isSequence()) events.fail("expected a list of events, each {at, ...}");
  for (const auto& e : events.elements())
    s.events.push_back(parseEvent(e, s.robots.size()));
  std::stable_sort(s.events.begin(), s.events.end(),
                   [](const auto& a, const auto& b) { return a.at < b.at; });
}

const ModuleFactory& moduleFactory() {
  static const ModuleFactory factory = [] {
    ModuleFactory f;
    registerModules(f);
    return f;
  }();
  return factory;
}

const std::vector<std::string>& knownModules() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& e : moduleFactory().entries())
      out.push_back(e.name);
    return out;
  }();
  return names;
}

Scenario parse(const Config& config, const fs::path& file) {
  const ConfigNode root = config.root();
  if (!root.isMap()) root.fail("a scenario file is a map (name, duration, seed, ...)");
  if (root.size() == 0) {
    throw ConfigError({file.string(), 0, 0},
                      "an empty scenario (it needs at least one robot: teams: [{number: 5, robots: "
                      "[{player: 1, at: [-1, 0, 0]}]}])");
  }
  checkUtf8(root);
  root.checkKeys({"name", "description", "duration", "seed", "robot_model", "robot", "threads", "fidelity",
                  "physics_hz", "game", "ball", "sensors", "kinematic", "network", "teams", "events",
                  "modules", "cameras", "pictures"});
  checkModulesSection(root["modules"], knownModules());
  Scenario s;
  s.file = file;
  s.config = config;
  s.name = root.get<std::string>("name", file.stem().string());
  s.description = root.get<std::string>("description", "");
  // The same bound as --duration's (InputLimits.h).
  if (root.has("duration")) s.duration = root["duration"].asInRange<double>(0.001, limits::kSimSeconds);
  s.seed = root.get<std::uint64_t>("seed", 1);
  s.robot = root.get<std::string>("robot_model", s.robot);
  s.threads = root.get<std::string>("threads", s.threads);
  s.fidelity = root.get<std::string>("fidelity", s.fidelity);
  if (s.fidelity != "dynamic" && s.fidelity != "kinematic")
    root["fidelity"].fail("fidelity is dynamic or kinematic, not '" + s.fidelity + "'");
  if (root.has("physics_hz")) s.physicsHz = root["physics_hz"].asInRange<double>(100.0, 10000.0);
  if (root.has("game")) parseGame(root["game"], s);
  if (root.has("ball")) parseBall(root["ball"], s);
  if (root.has("sensors")) parseSensorsSection(root["sensors"], s.noise);
  if (root.has("kinematic")) parseKinematicSection(root["kinematic"], s.kinematic);
  if (root.has("network")) parseNetworkSection(root["network"], s.network, s.gameControllerLink);
  if (root.has("cameras")) parseCamerasSection(root["cameras"], s.cameras);
  if (root.has("teams")) parseTeams(root["teams"], s);
  if (s.robots.empty()) {
    // Kept for the short scenarios the tests write; every shipped scenario names its teams.
    log().warn("{}: no teams: one robot, player 1 of team {} at (-1, 0)", file.string(), s.teamNumbers[0]);
    s.robots.push_back(ScenarioRobot{});
  }
  if (root.has("events")) parseEvents(root["events"], s);
  if (root.has("pictures")) parsePicturesSection(root["pictures"], s.robots.size(), s.localisationPictures);
  return s;
}

// The file parsed, then checked against the robot and field models it runs with (the same layers the
// run loads: the scenario over the robot model, so a scenario's own `robot:` section counts).
Scenario parseChecked(const fs::path& configDir, const fs::path& file) {
  Scenario s = parse(Config::loadFile(file.string()), file);
  std::error_code ec;
  if (!fs::is_regular_file(configDir / "robots" / (s.robot + ".yaml"), ec)) {
    const ConfigNode where = s.config.root()["robot_model"];
    where.fail("no robot model '" + s.robot + "' (" + (configDir / "robots").string() + " has no " + s.robot +
               ".yaml)");
  }
  if (!fs::is_regular_file(configDir / s.threads, ec)) {
    s.config.root()["threads"].fail("no threads file '" + s.threads + "' (" + configDir.string() +
                                    " has none)");
  }
  const RobotConfig models = loadRobotConfig({configDir, s.robot, "spl2025", s.config, ""});
  checkScenarioAgainstModels(s, models.robot, models.field);
  checkModuleParameters(models.config.root()["modules"], moduleFactory());
  checkScriptedPoses(models.config.root()["modules"], models.robot);
  return s;
}

}  // namespace

Scenario parseScenario(const Config& config, const fs::path& file) {
  return parse(config, file);
}

std::string ScenarioEvent::describe() const {
  static const char* names[] = {"pause", "resume",   "silent", "talk", "fall",   "kidnap",
                                "touch", "penalize", "ball",   "kick", "kick_to"};
  std::ostringstream out;
  out << names[static_cast<int>(kind)];
  if (robot >= 0) out << " robot " << robot + 1;
  if (!thread.empty()) out << " " << thread;
  return out.str();
}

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
  return parseChecked(configDir, file);
}

std::vector<ScenarioListing> listScenarios(const fs::path& configDir) {
  std::vector<ScenarioListing> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(configDir / "scenarios", ec)) {
    if (entry.path().extension() != ".yaml") continue;
    ScenarioListing l;
    l.name = entry.path().stem().string();
    try {
      const Scenario s = parseChecked(configDir, entry.path());
      l.description = s.description;
    } catch (const ConfigError& e) {
      l.error = e.what();
    } catch (const std::exception& e) {  // a module's own check of its section, without a place
      l.error = entry.path().string() + ": " + e.what();
    }
    out.push_back(l);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

}  // namespace splkit

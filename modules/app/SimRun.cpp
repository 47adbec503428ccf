#include "modules/app/SimRun.h"

#include <chrono>
#include <deque>
#include <memory>
#include <thread>

#include "framework/Broker.h"
#include "framework/Controller.h"
#include "framework/Hash.h"
#include "framework/Services.h"
#include "modules/app/AllocationReport.h"
#include "modules/app/ModuleRegistry.h"
#include "modules/app/Scenario.h"
#include "modules/behaviour/AuctionTraffic.h"
#include "modules/perception/PerceptionKeys.h"
#include "modules/perception/TruthPercepts.h"
#include "modules/sim/KinematicRobot.h"
#include "modules/sim/Referee.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimCameras.h"
#include "modules/sim/SimRobot.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "motion/MotionRequest.h"
#include "teamcomm/GameControllerCodec.h"
#include "teamcomm/SimNetwork.h"
#include "teamcomm/TeamMessage.h"

namespace splkit {

namespace {

// Everything one simulated robot owns. Declaration order is destruction order in reverse: the
// controller goes before the memory, broker and body it uses.
struct RobotRun {
  ScenarioRobot spec;
  std::unique_ptr<SimEmbodiment> embodiment;
  KinematicRobot* kinematic = nullptr;
  std::unique_ptr<SimBody> body;
  Memory memory;
  Broker broker;
  Config config;  // the run's, with this robot's identity
  std::uint32_t address = 0;
  std::unique_ptr<DatagramNetwork> network;
  Services services;
  std::unique_ptr<Controller> controller;
  Key<GameControlData> gameKey;
  Key<SimTruth> truthKey;
  std::optional<Key<SimRobotsTruth>> robotsKey;  // when a module reads the other robots' truth
  // Vision against the truth: the recent truths (percepts carry their capture time), and per camera the
  // last percepts counted, the frames with a ball, and the summed error of the best ball.
  std::deque<SimTruth> recentTruth;
  std::array<std::uint64_t, 2> perceptsSeen{}, lastPerceptSequence{}, ballFrames{};
  std::array<double, 2> ballError{};
  std::optional<Key<vision::CameraPercepts>> perceptKeys[2];
  bool silent = false;
  bool penalized = false;
  bool wasFallen = false;
  int falls = 0;
  Eigen::Vector2d lastPosition = Eigen::Vector2d::Zero();
  Time lastMoved = 0;
  // The walk's odometry against the ground truth: where the robot stood when its odometry began, and the
  // path it has walked since (sampled once a second, so the sway of the torso does not count as walking).
  bool odometryStarted = false;
  Eigen::Vector3d odometryStart = Eigen::Vector3d::Zero();
  Eigen::Vector2d pathLast = Eigen::Vector2d::Zero();
  double pathLength = 0.0;
  double turned = 0.0;  // rad, unwrapped heading change since the odometry began
  double lastHeading = 0.0;
};

const char* kGameKey = "gamecontroller.data";
const char* kTruthKey = "sim.truth";
const char* kRobotsKey = "sim.robots";
const char* kVisionModule = "VisionModule";
const char* kTruthModule = "TruthPerception";

// The perception mode picks the module of the perception thread: the threads file names one of the two,
// and the run puts the mode's in its place. Returns the thread that holds it (it paces the cameras).
std::optional<ThreadSpec> selectPerception(ControllerSpec& spec, const std::string& mode) {
  const std::string want = mode == "camera" ? kVisionModule : kTruthModule;
  std::optional<ThreadSpec> holder;
  for (ThreadSpec& t : spec.threads) {
    for (std::string& m : t.modules) {
      if (m == kVisionModule || m == kTruthModule) {
        m = want;
        holder = t;
      }
    }
  }
  return holder;
}

// The run's summary of what vision saw, per camera.
nlohmann::json visionSummary(const RobotRun& r) {
  nlohmann::json v;
  for (std::size_t c = 0; c < 2; ++c) {
    nlohmann::json cam = {{"frames_rendered", r.body->framesCaptured(static_cast<CameraId>(c))},
                          {"percepts", r.perceptsSeen[c]},
                          {"ball_frames", r.ballFrames[c]}};
    if (r.ballFrames[c] > 0) cam["ball_error_mean_m"] = r.ballError[c] / static_cast<double>(r.ballFrames[c]);
    v[c == 0 ? "top" : "bottom"] = cam;
  }
  return v;
}
void hashDouble(Hasher& h, double v) {
  h.bytes(&v, sizeof v);
}

nlohmann::json vec(const Eigen::Vector2d& v) {
  return nlohmann::json::array({v.x(), v.y()});
}

}  // namespace

int defaultPhysicsThreads() {
  return std::thread::hardware_concurrency() >= 2 ? 2 : 1;
}

nlohmann::json runSimulation(const SimOptions& options) {
  const Scenario scenario = loadScenario(options.configDir, options.scenario);
  const double duration = options.duration.value_or(scenario.duration);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  const std::string fidelity = options.fidelity.value_or(scenario.fidelity);
  if (fidelity != "dynamic" && fidelity != "kinematic")
    throw std::invalid_argument("fidelity is dynamic or kinematic, not '" + fidelity + "'");
  const std::string perception = options.perception.empty() ? "truth" : options.perception;
  if (perception != "truth" && perception != "camera")
    throw std::invalid_argument("perception is camera or truth, not '" + perception + "'");

  // Layers: the field (for modules that know the markings), module defaults, then the robot, then the
  // scenario.
  const Config fieldConfig = Config::loadFile((options.configDir / "fields" / "spl2025.yaml").string());
  const Config config =
      fieldConfig.overlay(Config::loadFile((options.configDir / "modules.yaml").string()))
          .overlay(Config::loadFile((options.configDir / "robots" / (scenario.robot + ".yaml")).string()))
          .overlay(scenario.config)
          .overlay(options.overrides.empty() ? Config() : Config::fromString(options.overrides, "overrides"));
  const RobotDescription robotModel = RobotDescription::fromConfig(config.root()["robot"]);
  const FieldDescription field = FieldDescription::fromConfig(fieldConfig.root()["field"]);
  const Config threads = Config::loadFile((options.configDir / scenario.threads).string());
  ControllerSpec threadSpec = parseControllerSpec(threads.root());
  const std::optional<ThreadSpec> perceptionThread = selectPerception(threadSpec, perception);
  if (perception == "camera" && !perceptionThread)
    throw std::invalid_argument("camera perception needs a thread with " + std::string(kVisionModule) +
                                " in " + (options.configDir / scenario.threads).string());
  const SimCameraSettings& cameraSettings = scenario.cameras;
  // The modules expect the images the scenario's cameras take.
  auto sizeText = [&](std::size_t c) {
    return "[" + std::to_string(cameraSettings.width[c]) + ", " + std::to_string(cameraSettings.height[c]) +
           "]";
  };
  const std::string cameraSizes = "top_size: " + sizeText(0) + ", bottom_size: " + sizeText(1);

  SimWorldOptions worldOptions;
  worldOptions.stepHz = scenario.physicsHz;
  worldOptions.threads = options.physicsThreads;
  SimWorld world(field, worldOptions);
  world.rollBall(scenario.ball, scenario.ballVelocity);
  std::optional<Referee> referee;
  if (scenario.referee) referee.emplace(field, scenario.rules, scenario.teamNumbers, scenario.kickOffTeam);

  // The radio: one simulated network for everyone, its losses drawn from the run's seed. The
  // GameController is a host of its own; it broadcasts the referee's packets on 3838 and listens on
  // both teams' ports (to count their budget) and on 3939 (return packets).
  SimNetwork network(scenario.network, seed * 0x9E3779B97F4A7C15ULL + 0x7E47);
  network.setLink(kGameControllerPort, scenario.gameControllerLink);
  const std::uint32_t gcAddress = (10u << 24) | 1u;
  auto gcHost = network.host(gcAddress);
  std::unique_ptr<DatagramSocket> gcOut, gcReturns;
  std::uint64_t returnsValid = 0, returnsRejected = 0;
  // Team packets as they are sent (before any loss), per team, for the referee's count.
  std::array<std::vector<std::size_t>, 2> teamPackets;
  std::array<std::vector<std::uint32_t>, 2> teamPacketsPerMinute;
  if (referee) {
    gcOut = gcHost->open(kGameControllerPort + 1000);  // any port but the robots'
    gcReturns = gcHost->open(kGameControllerReturnPort);
    network.setTap([&](const Endpoint&, const Endpoint& to, std::size_t bytes) {
      for (std::size_t i = 0; i < 2; ++i)
        if (to.port == kTeamPortBase + scenario.teamNumbers[i]) teamPackets[i].push_back(bytes);
    });
  }
  const GameControllerProtocol protocol;

  ModuleFactory factory;
  registerModules(factory);
  std::vector<std::unique_ptr<RobotRun>> robots;
  std::vector<KinematicRobot*> kinematics;
  for (std::size_t i = 0; i < scenario.robots.size(); ++i) {
    auto r = std::make_unique<RobotRun>();
    r->spec = scenario.robots[i];
    SimRobotPlacement placement{r->spec.at.head<2>(), r->spec.at.z(), r->spec.pose};
    placement.lying = r->spec.lying;
    // Each robot draws from its own stream, so adding a robot does not change the others' noise.
    const std::uint64_t robotSeed = seed * 1000003ULL + i;
    if (fidelity == "dynamic") {
      r->embodiment = std::make_unique<SimRobot>(world, robotModel, placement);
    } else {
      KinematicOptions k = scenario.kinematic;
      k.seed = robotSeed ^ 0x5bd1e995ULL;
      auto kin = std::make_unique<KinematicRobot>(world, robotModel, placement, k);
      r->kinematic = kin.get();
      kinematics.push_back(kin.get());
      r->embodiment = std::move(kin);
    }
    r->body =
        std::make_unique<SimBody>(world, *r->embodiment, robotModel.cycleTime, scenario.noise, robotSeed);
    r->gameKey = r->memory.key<GameControlData>(kGameKey);
    r->truthKey = r->memory.key<SimTruth>(kTruthKey);
    const int teamNumber = scenario.teamNumbers[static_cast<std::size_t>(r->spec.team)];
    // The first sequence number a robot would draw from its clock, drawn from the seed instead.
    const std::uint64_t firstSequence = (robotSeed * 0x9E3779B97F4A7C15ULL) >> 48;
    r->config = config.overlay(
        Config::fromString("identity: {team_number: " + std::to_string(teamNumber) +
                               ", player_number: " + std::to_string(r->spec.player) +
                               "}\nmodules: {TeamComm: {first_sequence: " + std::to_string(firstSequence) +
                               "}, VisionModule: {" + cameraSizes + "}, TruthPerception: {" + cameraSizes +
                               ", seed: " + std::to_string(robotSeed) + "}}\n",
                           "identity of robot " + std::to_string(i + 1)));
    r->address = (10u << 24) | (static_cast<std::uint32_t>(teamNumber) << 8) |
                 static_cast<std::uint32_t>(r->spec.player);
    r->network = network.host(r->address);
    r->services.provide<DatagramNetwork>(r->network.get());
    r->controller = std::make_unique<Controller>(
        r->memory, r->broker, factory,
        ModuleEnvironment{nullptr, nullptr, r->body.get(), &r->config, &r->services});
    r->controller->configure(threadSpec, r->config.root()["modules"]);
    if (r->memory.hasKey(kRobotsKey)) r->robotsKey = r->memory.existingKey<SimRobotsTruth>(kRobotsKey);
    for (std::size_t c = 0; c < 2; ++c) {
      const char* key = c == 0 ? kVisionTopKey : kVisionBottomKey;
      if (r->memory.hasKey(key)) r->perceptKeys[c] = r->memory.existingKey<vision::CameraPercepts>(key);
    }
    r->lastPosition = r->spec.at.head<2>();
    robots.push_back(std::move(r));
  }
  for (const auto& e : scenario.events) {
    if (e.kind == ScenarioEvent::Kind::Pause || e.kind == ScenarioEvent::Kind::Resume)
      robots[static_cast<std::size_t>(e.robot)]->controller->order(e.thread);  // unknown thread: error now
  }

  ControllerOptions copts;
  copts.mode = ClockMode::Lockstep;
  copts.parallel = options.parallel;
  const auto wallStart = std::chrono::steady_clock::now();
  for (auto& r : robots)
    r->controller->start(copts);

  nlohmann::json events = nlohmann::json::array();
  nlohmann::json timeline = nlohmann::json::array();
  auto logEvent = [&](Time t, nlohmann::json e) {
    e["time"] = toSeconds(t);
    events.push_back(std::move(e));
  };
  auto removeFromField = [&](RobotRun& r) {
    // Penalised robots wait beside the field, off the carpet's playing area, on their own side line.
    const double side = r.spec.team == 0 ? 1.0 : -1.0;
    r.embodiment->teleport({-side * 0.5 * r.spec.player, side * (field.width / 2 + field.border / 2)},
                           -side * M_PI / 2);
  };

  std::size_t nextEvent = 0;
  const Time end = fromSeconds(duration);
  const Time cycle = robotModel.cycleTime;
  Time nextProgress = kNanosPerSecond;
  GameState lastState = GameState::Finished;
  std::uint64_t lastPacket = 0;
  Time lastDelivery = 0;
  std::uint64_t packetsSent = 0;
  auto deliverGame = [&](Time t) {
    if (!referee) return;
    const GameControlData& gc = referee->data();
    if (gc.state != lastState) {
      timeline.push_back({{"time", toSeconds(t)}, {"state", gameStateName(gc.state)}});
      lastState = gc.state;
    }
    // The GameController broadcasts twice a second; a change goes out at once. The packet number
    // counts the packets sent, so it takes no part in deciding whether the content changed.
    GameControlData out = gc;
    // What changes by itself between the 2 Hz packets (clocks, the budget the teams spend) does not
    // make the GameController send at once; a state, set play, score or penalty does.
    out.packetNumber = 0;
    out.secsRemaining = 0;
    out.secondaryTime = 0;
    for (TeamInfo& team : out.teams) {
      team.messageBudget = 0;
      for (RobotInfo& p : team.players)
        p.secsTillUnpenalised = 0;
    }
    Hasher h;
    hashValue(h, out);
    const std::uint64_t packet = h.digest();
    if (t != 0 && packet == lastPacket && t - lastDelivery < fromSeconds(0.5)) return;
    lastPacket = packet;
    lastDelivery = t;
    GameControlData sent = gc;
    sent.packetNumber = static_cast<std::uint8_t>(packetsSent++);
    const auto bytes = encodeGameControlData(sent);
    gcOut->send(bytes, Endpoint{network.broadcastAddress(), kGameControllerPort});
  };
  // After each exchange: what the GameController heard (team packets count against the budget).
  auto listenGame = [&](Time t) {
    if (!referee) return;
    for (int i = 0; i < 2; ++i) {
      auto& perMinute = teamPacketsPerMinute[static_cast<std::size_t>(i)];
      for (const std::size_t bytes : teamPackets[static_cast<std::size_t>(i)]) {
        const std::uint64_t before = referee->countedMessages(i);
        if (auto e = referee->teamMessage(t, i, bytes))
          logEvent(t, {{"event", "referee"}, {"what", e->describe()}});
        if (referee->countedMessages(i) != before) {
          const auto minute = static_cast<std::size_t>(toSeconds(t) / 60.0);
          if (perMinute.size() <= minute) perMinute.resize(minute + 1, 0);
          ++perMinute[minute];
        }
      }
      teamPackets[static_cast<std::size_t>(i)].clear();
    }
    while (auto d = gcReturns->receive()) {
      if (decodeReturnData(d->bytes, protocol).ok()) {
        ++returnsValid;
      } else {
        ++returnsRejected;
      }
    }
  };
  std::optional<SimCameras> cameras;
  std::vector<SimCameraRobot> cameraRobots;
  if (perception == "camera") {
    cameras.emplace(field, cameraSettings, *perceptionThread, seed,
                    options.parallel ? defaultPhysicsThreads() : 1);
    for (auto& r : robots)
      cameraRobots.push_back({r->body.get(), scenario.jerseys[static_cast<std::size_t>(r->spec.team)]});
  }
  auto measureAll = [&](Time t) {
    for (auto& r : robots) {
      r->body->measure(t);
      SimTruth truth = r->body->truth();
      r->recentTruth.push_back(truth);
      if (r->recentTruth.size() > 8) r->recentTruth.pop_front();
      r->memory.insertData(r->truthKey, std::move(truth));
    }
    for (std::size_t i = 0; i < robots.size(); ++i) {
      RobotRun& r = *robots[i];
      if (!r.robotsKey) continue;
      SimRobotsTruth others;
      for (std::size_t j = 0; j < robots.size(); ++j) {
        if (j == i) continue;
        const RobotRun& o = *robots[j];
        others.robots.push_back({o.embodiment->torsoPose().matrix(), o.spec.team, o.spec.player,
                                 scenario.jerseys[static_cast<std::size_t>(o.spec.team)],
                                 o.embodiment->fallen()});
      }
      r.memory.insertData(*r.robotsKey, std::move(others));
    }
  };
  // What perception reported since the last look, against the truth at the percepts' capture time.
  auto scoreVision = [&]() {
    for (auto& rp : robots) {
      RobotRun& r = *rp;
      for (std::size_t c = 0; c < 2; ++c) {
        if (!r.perceptKeys[c]) continue;
        const auto sample = r.memory.getData(*r.perceptKeys[c]);
        if (!sample || sample->sequence == r.lastPerceptSequence[c]) continue;
        r.lastPerceptSequence[c] = sample->sequence;
        ++r.perceptsSeen[c];
        if (sample->balls.empty()) continue;
        const SimTruth* truth = &r.recentTruth.back();
        for (const SimTruth& old : r.recentTruth)
          if (old.time == sample->time) truth = &old;
        Eigen::Isometry3d torso = Eigen::Isometry3d::Identity();
        torso.translation() = truth->torso;
        torso.linear() =
            Eigen::AngleAxisd(truth->groundPose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        const Eigen::Vector3d ball = robotToField(torso).inverse() * truth->ball;
        ++r.ballFrames[c];
        r.ballError[c] += (sample->balls.front().position - ball.head<2>()).norm();
      }
    }
  };

  // t = 0: the first frames, the first game packet, the first cycles.
  measureAll(0);
  if (referee) referee->update(0, {});
  deliverGame(0);
  network.exchange(0);
  listenGame(0);
  if (cameras) cameras->update(0, cycle, cameraRobots, world.ball());
  for (auto& r : robots)
    r->controller->stepTo(0);
  scoreVision();

  AllocationReport allocation;
  Time nextAllocationSample = 0;
  Time nextPathSample = 0;
  for (Time t = cycle; t <= end; t += cycle) {
    // Scripted events due by now.
    while (nextEvent < scenario.events.size() && fromSeconds(scenario.events[nextEvent].at) <= t) {
      const ScenarioEvent& e = scenario.events[nextEvent++];
      RobotRun* r = e.robot >= 0 ? robots[static_cast<std::size_t>(e.robot)].get() : nullptr;
      nlohmann::json j = {{"event", e.describe()}};
      switch (e.kind) {
        case ScenarioEvent::Kind::Pause:
        case ScenarioEvent::Kind::Resume:
          r->controller->setPaused(e.thread, e.kind == ScenarioEvent::Kind::Pause);
          break;
        case ScenarioEvent::Kind::Silent:
        case ScenarioEvent::Kind::Talk:
          r->silent = e.kind == ScenarioEvent::Kind::Silent;
          network.setSilent(r->address, r->silent);
          break;
        case ScenarioEvent::Kind::Fall: {
          const Eigen::Matrix3d R = r->embodiment->torsoPose().linear();
          const Eigen::Vector3d dir = R * Eigen::Vector3d(e.values.x(), e.values.y(), 0.0);
          // About 1.5 m/s on the torso: enough to fell a standing NAO that does not step.
          r->embodiment->push(dir.normalized() * 8.0);
          break;
        }
        case ScenarioEvent::Kind::Kidnap:
          r->embodiment->teleport(e.values.head<2>(), e.values.z());
          j["to"] = {e.values.x(), e.values.y(), e.values.z()};
          break;
        case ScenarioEvent::Kind::Touch:
          r->body->press(e.touch, e.seconds);
          break;
        case ScenarioEvent::Kind::Penalize:
          // The referee's call by hand: the robot leaves at once (the referee's own calls come back
          // from update() as events and are handled below).
          if (referee) {
            referee->penalize(t, r->spec.team, r->spec.player, e.penalty);
            r->penalized = true;
            removeFromField(*r);
          }
          break;
        case ScenarioEvent::Kind::Ball:
          world.rollBall(e.values.head<2>(), e.values.tail<2>());
          break;
      }
      logEvent(t, j);
    }

    // Commands from the last cycles, then physics up to t.
    for (auto& r : robots)
      r->body->apply();
    world.advanceTo(t);
    KinematicRobot::separate(kinematics, field);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      // A diverged physics state must stop the run with a clear message, not feed NaN to the robots.
      const Eigen::Isometry3d pose = robots[i]->embodiment->torsoPose();
      if (!pose.matrix().allFinite() || !world.ball().position.allFinite())
        throw std::runtime_error("the simulation diverged at " + std::to_string(toSeconds(t)) + " s (robot " +
                                 std::to_string(i + 1) + " or the ball is no longer finite)");
    }

    // What the radio carried since the last cycle, and the team packets sent in it, which the referee
    // counts under the state they were sent in (before it looks at the field again).
    network.exchange(t);
    listenGame(t);

    // The referee sees the truth and acts on it.
    if (referee) {
      RefereeInput in;
      in.ball = world.ball().position;
      for (auto& r : robots) {
        const Eigen::Vector2d p = r->embodiment->torsoPose().translation().head<2>();
        if ((p - r->lastPosition).norm() > 0.02) {
          r->lastPosition = p;
          r->lastMoved = t;
        }
        in.robots.push_back(
            {r->spec.team, r->spec.player, p, r->embodiment->fallen(), t - r->lastMoved < fromSeconds(5.0)});
      }
      for (const RefereeEvent& re : referee->update(t, in)) {
        logEvent(t, {{"event", "referee"}, {"what", re.describe()}});
        switch (re.kind) {
          case RefereeEvent::Kind::Goal:
          case RefereeEvent::Kind::BallOut:
            world.rollBall(re.placement, Eigen::Vector2d::Zero());
            break;
          case RefereeEvent::Kind::Penalty:
            for (auto& r : robots) {
              if (r->spec.team == re.team && r->spec.player == re.player) {
                r->penalized = true;
                removeFromField(*r);
              }
            }
            break;
          case RefereeEvent::Kind::Unpenalised:
            for (auto& r : robots) {
              if (r->spec.team == re.team && r->spec.player == re.player) {
                r->penalized = false;
                r->embodiment->teleport(re.placement, re.placement.y() > 0 ? -M_PI / 2 : M_PI / 2);
              }
            }
            break;
          default:
            break;
        }
      }
      deliverGame(t);
    }

    for (auto& r : robots) {
      const bool f = r->embodiment->fallen();
      if (f && !r->wasFallen) {
        ++r->falls;
        logEvent(t, {{"event", "fallen"}, {"robot", &r - &robots[0] + 1}});
      }
      r->wasFallen = f;
    }
    measureAll(t);
    for (auto& r : robots)
      r->controller->stepTo(t);
    scoreVision();
    // Frames for the perception ticks before the next body instant (no controller thread runs now).
    if (cameras) cameras->update(t, cycle, cameraRobots, world.ball());
    if (t >= nextAllocationSample) {
      // The allocator's state, four times a second, for the scenario's plots.
      nextAllocationSample += kNanosPerSecond / 4;
      for (std::size_t i = 0; i < robots.size(); ++i) {
        RobotRun& r = *robots[i];
        if (!r.memory.hasKey("behaviour.allocation")) continue;
        if (auto st = r.memory.getData<AllocationStatus>("behaviour.allocation"))
          allocation.sample(toSeconds(t), static_cast<int>(i), *st);
      }
    }

    if (t >= nextPathSample) {
      nextPathSample += kNanosPerSecond;
      for (auto& rp : robots) {
        RobotRun& r = *rp;
        if (!r.memory.hasKey("motion.odometry")) continue;
        const Eigen::Vector3d ground = r.body->truth().groundPose;
        if (!r.odometryStarted) {
          if (!r.memory.getData<motion::Odometry>("motion.odometry")) continue;
          r.odometryStarted = true;
          r.odometryStart = ground;
        } else {
          r.pathLength += (ground.head<2>() - r.pathLast).norm();
          r.turned += std::remainder(ground.z() - r.lastHeading, 2.0 * M_PI);
        }
        r.lastHeading = ground.z();
        r.pathLast = ground.head<2>();
      }
    }
    if (options.realtime) {
      std::this_thread::sleep_until(wallStart + std::chrono::nanoseconds(t));
    }
    if (options.progress && t >= nextProgress) {
      options.progress(toSeconds(t), duration);
      nextProgress += kNanosPerSecond;
    }
  }
  for (auto& r : robots)
    r->controller->stop();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  const double simSeconds = toSeconds(robots.front()->controller->now());

  // One digest for the run: every robot's memory digest, then the world's ground truth.
  Hasher digest;
  nlohmann::json robotSummaries = nlohmann::json::array();
  std::uint64_t errors = 0;
  int falls = 0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotRun& r = *robots[i];
    digest.u64(r.controller->digest());
    nlohmann::json threadStats = nlohmann::json::array();
    for (const auto& s : r.controller->stats()) {
      errors += s.errors;
      threadStats.push_back({{"name", s.name},
                             {"cycles", s.cycles},
                             {"skipped", s.skipped},
                             {"errors", s.errors},
                             {"cycle_mean_us", s.durationMeanUs},
                             {"cycle_p99_us", s.durationP99Us},
                             {"cycle_max_us", s.durationMaxUs},
                             {"modules", r.controller->order(s.name)}});
    }
    const SimTruth truth = r.body->truth();
    for (int k = 0; k < 3; ++k) {
      hashDouble(digest, truth.torso[k]);
      hashDouble(digest, truth.torsoRpy[k]);
    }
    falls += r.falls;
    nlohmann::json rs = {{"robot", i + 1},
                         {"team", r.spec.team},
                         {"player", r.spec.player},
                         {"falls", r.falls},
                         {"fallen_at_end", truth.fallen},
                         {"penalized_at_end", r.penalized},
                         {"silent_at_end", r.silent},
                         {"final_pose", {truth.groundPose.x(), truth.groundPose.y(), truth.groundPose.z()}},
                         {"threads", threadStats}};
    if (r.perceptKeys[0] || r.perceptKeys[1]) rs["vision"] = visionSummary(r);
    // What reached the robot's memory from the referee (its last GameController packet).
    if (auto gc = r.memory.getData(r.gameKey)) {
      rs["game_packet"] = {
          {"state", gameStateName(gc->state)},
          {"secsRemaining", gc->secsRemaining},
          {"messageBudget", gc->teams[static_cast<std::size_t>(r.spec.team)].messageBudget},
          {"penalty", static_cast<int>(gc->teams[static_cast<std::size_t>(r.spec.team)]
                                           .players[static_cast<std::size_t>(r.spec.player - 1)]
                                           .penalty)}};
    }
    if (r.odometryStarted) {
      if (auto odo = r.memory.getData<motion::Odometry>("motion.odometry")) {
        // The ground truth's motion since the odometry began, in the frame the robot stood in then.
        const Eigen::Vector3d last = truth.groundPose;
        const Eigen::Vector2d moved =
            Eigen::Rotation2Dd(-r.odometryStart.z()) * (last.head<2>() - r.odometryStart.head<2>());
        const double turned = std::remainder(last.z() - r.odometryStart.z(), 2.0 * M_PI);
        const double error = (moved - odo->pose.head<2>().cast<double>()).norm();
        rs["odometry"] = {{"pose", {odo->pose.x(), odo->pose.y(), odo->pose.z()}},
                          {"steps", odo->steps},
                          {"truth", {moved.x(), moved.y(), turned}},
                          {"path_length", r.pathLength + (last.head<2>() - r.pathLast).norm()},
                          {"turned", r.turned + std::remainder(last.z() - r.lastHeading, 2.0 * M_PI)},
                          {"position_error", error},
                          {"heading_error", std::abs(std::remainder(turned - odo->pose.z(), 2.0 * M_PI))}};
      }
    }
    if (r.memory.hasKey("motion.status")) {
      if (auto st = r.memory.getData<motion::MotionStatus>("motion.status")) rs["motion"] = valueToJson(*st);
    }
    if (r.memory.hasKey("teamcomm.status")) {
      if (auto st = r.memory.getData<TeamCommStatus>("teamcomm.status")) rs["teamcomm"] = valueToJson(*st);
    }
    if (r.memory.hasKey("teamcomm.teammates")) {
      if (auto mates = r.memory.getData<Teammates>("teamcomm.teammates")) {
        nlohmann::json heard = nlohmann::json::array();
        for (const TeammateEntry& m : mates->robots)
          heard.push_back({{"player", m.player},
                           {"last_heard", m.lastHeard},
                           {"packets", m.packets},
                           {"pose", {m.state.x, m.state.y, m.state.theta}}});
        rs["teammates"] = heard;
      }
    }
    if (r.memory.hasKey("traffic.status")) {
      if (auto st = r.memory.getData<AuctionTrafficStatus>("traffic.status"))
        rs["traffic"] = valueToJson(*st);
    }
    if (r.memory.hasKey("gamecontroller.status")) {
      if (auto st = r.memory.getData<GameControllerStatus>("gamecontroller.status"))
        rs["gamecontroller"] = valueToJson(*st);
    }
    if (r.memory.hasKey("motion.status")) {
      auto status = r.memory.getData<motion::MotionStatus>("motion.status");
      if (status) rs["final_motion"] = valueToJson(*status);
    }
    robotSummaries.push_back(std::move(rs));
  }
  const BallState ball = world.ball();
  for (int k = 0; k < 3; ++k)
    hashDouble(digest, ball.position[k]);

  nlohmann::json summary = {
      {"scenario", scenario.name},
      {"scenario_file", scenario.file.string()},
      {"seed", seed},
      {"fidelity", fidelity},
      {"perception", perception},
      {"physics_hz", scenario.physicsHz},
      {"physics_threads", options.physicsThreads},
      {"sim_seconds", simSeconds},
      {"wall_seconds", wall},
      {"rtf", wall > 0 ? simSeconds / wall : 0.0},
      {"log_digest", toHex(digest.digest())},
      {"clock", options.realtime ? "lockstep, paced on the wall clock" : "lockstep"},
      {"body", robots.front()->body->description()},
      {"physics", true},
      {"robot_count", robots.size()},
      {"falls", falls},
      {"ball_distance_m", world.ballDistanceTravelled()},
      {"ball_final", vec(ball.position.head<2>())},
      {"module_errors", errors},
      {"robots", robotSummaries},
      {"events", events},
  };
  const SimNetworkStats& ns = network.stats();
  summary["network"] = {{"sent", ns.sent},
                        {"delivered", ns.delivered},
                        {"lost", ns.lost},
                        {"duplicated", ns.duplicated},
                        {"reordered", ns.reordered},
                        {"corrupted", ns.corrupted},
                        {"overflowed", ns.overflowed},
                        {"silenced", ns.silenced}};
  if (referee) {
    const GameControlData& gc = referee->data();
    summary["score"] = {gc.teams[0].score, gc.teams[1].score};
    summary["teams"] = {gc.teams[0].teamNumber, gc.teams[1].teamNumber};
    summary["game_state"] = gameStateName(gc.state);
    summary["state_timeline"] = timeline;
    nlohmann::json teams = nlohmann::json::array();
    for (int i = 0; i < 2; ++i) {
      teams.push_back({{"team", gc.teams[static_cast<std::size_t>(i)].teamNumber},
                       {"packets_counted", referee->countedMessages(i)},
                       {"message_budget_left", gc.teams[static_cast<std::size_t>(i)].messageBudget},
                       {"illegal_communication", referee->illegalCommunication(i)},
                       {"packets_per_minute", teamPacketsPerMinute[static_cast<std::size_t>(i)]}});
    }
    summary["teamcomm"] = {
        {"teams", teams}, {"gc_returns_valid", returnsValid}, {"gc_returns_rejected", returnsRejected}};
  } else {
    summary["score"] = {0, 0};
    summary["state_timeline"] = nlohmann::json::array();
  }
  if (!allocation.empty()) {
    summary["allocation"] = allocation.summary();
    if (!options.pictures.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(options.pictures, ec);
      if (ec) throw std::runtime_error(options.pictures.string() + ": cannot create folder: " + ec.message());
      summary["pictures"] = allocation.writePictures(options.pictures);
    }
  }
  return summary;
}

}  // namespace splkit

#pragma once

// The pieces of one simulated run (SimRun.h's runSimulation): the world, the referee and its
// GameController, the radio, and every robot with its body and controller; set up from a scenario, then
// stepped in lockstep body cycle by body cycle. Internal to modules/app (SimRun.cpp, SimSummary.cpp).

#include <array>
#include <chrono>
#include <deque>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "framework/ControllerSpec.h"
#include "framework/ModuleFactory.h"
#include "modules/app/LocalisationReport.h"
#include "modules/app/Scenario.h"
#include "modules/app/SimRun.h"
#include "modules/app/plot/AllocationReport.h"
#include "modules/assembly/RobotConfig.h"
#include "modules/assembly/RobotController.h"
#include "modules/nao/camera/CameraStream.h"
#include "modules/sim/KinematicRobot.h"
#include "modules/sim/LolaServer.h"
#include "modules/sim/Referee.h"
#include "modules/sim/SimBody.h"
#include "modules/sim/SimCameras.h"
#include "modules/sim/SimGameController.h"
#include "modules/sim/SimWorld.h"
#include "teamcomm/GameControlData.h"
#include "teamcomm/SimNetwork.h"

namespace splkit {

// Everything one simulated robot owns, and what the run measures of it. Declaration order is
// destruction order in reverse: the controller goes before the body and network it uses.
struct RobotRun {
  ScenarioRobot spec;
  std::unique_ptr<SimEmbodiment> embodiment;
  KinematicRobot* kinematic = nullptr;
  std::unique_ptr<SimBody> body;
  std::uint32_t address = 0;
  std::unique_ptr<DatagramNetwork> network;
  std::unique_ptr<RobotController> robot;  // null when a robot process drives the body over LoLA
  std::unique_ptr<LolaServer> lola;        // that robot's LoLA, when served
  std::unique_ptr<CameraStreamServer> cameraStream;
  std::array<std::uint64_t, 2> framesStreamed{};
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
  // Localisation and the world model against the truth (LocalisationReport): the truth of the last
  // second (estimates carry the time of their newest input), and the last sequence compared per key.
  std::deque<SimTruth> truthHistory;
  std::uint64_t lastPoseSequence = 0, lastBallSequence = 0, lastTeamBallSequence = 0;

  bool served() const { return lola != nullptr; }
  Memory& memory() { return robot->memory(); }
  Controller& controller() { return robot->controller(); }
};

class SimRunner {
 public:
  // Loads and checks everything; throws on bad input before anything runs.
  explicit SimRunner(const SimOptions& options);
  SimRunner(const SimRunner&) = delete;
  SimRunner& operator=(const SimRunner&) = delete;

  void run();                      // from t = 0 to the end of the run
  nlohmann::json summary() const;  // after run()

 private:
  void setUpRadio();
  void setUpRobots(const RobotConfig& robotConfig);
  void addRobot(std::size_t i, const RobotConfig& robotConfig, const std::string& cameraSizes);
  void setUpCameras();
  void start();
  void step(Time t);
  void applyEvent(Time t, const ScenarioEvent& e);
  Eigen::Vector2d kickToward(const Eigen::Vector2d& target) const;
  void checkFinite(Time t) const;
  void refereeStep(Time t);
  void applyRefereeEvent(const RefereeEvent& re);
  void countFalls(Time t);
  void measureAll(Time t);
  void scoreVision();
  // Every new localisation.pose, world.ball and world.team_ball against the truth at its time, in the
  // robot's team frame (SimRunSteps.cpp).
  void scoreLocalisation();
  void sampleAllocation(Time t);
  void samplePaths(Time t);
  void removeFromField(RobotRun& r);
  void logEvent(Time t, nlohmann::json e);
  void listenGame(Time t);
  void finish();
  // Serving LoLA (SimLola.cpp): the robots' sockets and layer files, waiting for the robot processes,
  // each cycle's exchange, the camera frames, and what the summary says of it.
  void addServedRobot(RobotRun& r, int teamNumber);
  void waitForClients();
  void serveCycle(Time t);
  DatagramCounts awaitDatagrams();
  void logLolaNews(Time t);
  void streamFrames();
  nlohmann::json lolaSummary(const RobotRun& r) const;

  nlohmann::json robotSummary(std::size_t i, std::uint64_t& errors) const;
  nlohmann::json runSummary(const nlohmann::json& robots, std::uint64_t errors) const;
  // The allocator's figures, and its plots when the run draws pictures.
  void addAllocation(nlohmann::json& summary) const;
  // The localisation pictures the scenario asks for (pictures: {localisation: [...]}).
  void addLocalisationPictures(nlohmann::json& summary) const;

  const SimOptions& options_;
  Scenario scenario_;
  double duration_ = 0;
  std::uint64_t seed_ = 0;
  std::string fidelity_, perception_;
  RobotDescription robotModel_;
  FieldDescription field_;
  ControllerSpec threadSpec_;
  std::optional<ThreadSpec> perceptionThread_;
  std::unique_ptr<SimWorld> world_;
  std::optional<Referee> referee_;
  std::unique_ptr<SimNetwork> network_;
  std::unique_ptr<DatagramNetwork> gcHost_;
  std::unique_ptr<DatagramNetwork> udp_;  // serving LoLA: real UDP on loopback for the GameController
  std::unique_ptr<SimGameController> gameController_;
  ModuleFactory factory_;
  std::vector<std::unique_ptr<RobotRun>> robots_;
  std::vector<KinematicRobot*> kinematics_;
  std::optional<SimCameras> cameras_;
  std::vector<SimCameraRobot> cameraRobots_;
  AllocationReport allocation_;
  LocalisationReport localisation_;
  nlohmann::json events_ = nlohmann::json::array();
  std::size_t nextEvent_ = 0;
  Time cycle_ = 0;
  Time lastStep_ = 0;
  Time nextProgress_ = kNanosPerSecond, nextAllocationSample_ = 0, nextPathSample_ = 0;
  std::chrono::steady_clock::time_point wallStart_;
  double wallSeconds_ = 0, simSeconds_ = 0;
};

}  // namespace splkit

// The summary of a simulated run (summary.json): the run's digest, every robot's figures, the game and
// the radio.

#include "framework/Hash.h"
#include "modules/app/SimRunner.h"
#include "modules/behaviour/AuctionTraffic.h"
#include "modules/behaviour/BehaviourKeys.h"
#include "modules/motion/MotionKeys.h"
#include "modules/teamcomm/TeamCommKeys.h"
#include "modules/teamcomm/TeamCommTypes.h"
#include "motion/MotionRequest.h"

namespace splkit {

namespace {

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

nlohmann::json threadSummaries(const Controller& controller, std::uint64_t& errors) {
  nlohmann::json threadStats = nlohmann::json::array();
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
  return threadStats;
}

// What reached the robot's memory from the referee (its last GameController packet).
void addGamePacket(const RobotRun& r, Memory& memory, nlohmann::json& rs) {
  if (auto gc = memory.getData(r.gameKey)) {
    const TeamInfo& team = gc->teams[static_cast<std::size_t>(r.spec.team)];
    rs["game_packet"] = {
        {"state", gameStateName(gc->state)},
        {"secsRemaining", gc->secsRemaining},
        {"messageBudget", team.messageBudget},
        {"penalty", static_cast<int>(team.players[static_cast<std::size_t>(r.spec.player - 1)].penalty)}};
  }
}

// The walk's odometry against the ground truth's motion since the odometry began, in the frame the
// robot stood in then.
void addOdometry(const RobotRun& r, Memory& memory, const SimTruth& truth, nlohmann::json& rs) {
  if (!r.odometryStarted) return;
  auto odo = memory.getData<motion::Odometry>(keys::odometry);
  if (!odo) return;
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

template <class T>
void addStatus(Memory& memory, KeyName<T> key, const char* name, nlohmann::json& rs) {
  if (!memory.hasKey(key)) return;
  if (auto st = memory.getData(key)) rs[name] = valueToJson(*st);
}

void addTeammates(Memory& memory, nlohmann::json& rs) {
  if (!memory.hasKey(keys::teammates)) return;
  auto mates = memory.getData<Teammates>(keys::teammates);
  if (!mates) return;
  nlohmann::json heard = nlohmann::json::array();
  for (const TeammateEntry& m : mates->robots)
    heard.push_back({{"player", m.player},
                     {"last_heard", m.lastHeard},
                     {"packets", m.packets},
                     {"pose", {m.state.x, m.state.y, m.state.theta}}});
  rs["teammates"] = heard;
}

}  // namespace

nlohmann::json SimRunner::robotSummary(std::size_t i, std::uint64_t& errors) const {
  RobotRun& r = *robots_[i];
  const SimTruth truth = r.body->truth();
  nlohmann::json rs = {{"robot", i + 1},
                       {"team", r.spec.team},
                       {"player", r.spec.player},
                       {"falls", r.falls},
                       {"fallen_at_end", truth.fallen},
                       {"penalized_at_end", r.penalized},
                       {"silent_at_end", r.silent},
                       {"final_pose", {truth.groundPose.x(), truth.groundPose.y(), truth.groundPose.z()}},
                       {"torso_height_at_end", truth.torso.z()}};
  if (r.served()) {
    // Its controller is in its own process (which writes its own summary); here: its LoLA link.
    rs["lola"] = lolaSummary(r);
    return rs;
  }
  Memory& memory = r.memory();
  rs["threads"] = threadSummaries(r.controller(), errors);
  if (r.perceptKeys[0] || r.perceptKeys[1]) rs["vision"] = visionSummary(r);
  addGamePacket(r, memory, rs);
  addOdometry(r, memory, truth, rs);
  addStatus<motion::MotionStatus>(memory, keys::motionStatus, "motion", rs);
  addStatus<TeamCommStatus>(memory, keys::teamCommStatus, "teamcomm", rs);
  addTeammates(memory, rs);
  if (localisation_.seen(static_cast<int>(i)))
    rs["localisation"] = localisation_.summary(static_cast<int>(i));
  addStatus<AuctionTrafficStatus>(memory, keys::trafficStatus, "traffic", rs);
  addStatus<GameControllerStatus>(memory, keys::gameControllerStatus, "gamecontroller", rs);
  addStatus<motion::MotionStatus>(memory, keys::motionStatus, "final_motion", rs);
  return rs;
}

nlohmann::json SimRunner::summary() const {
  // One digest for the run: every robot's memory digest and final torso pose, then the ball.
  Hasher digest;
  nlohmann::json robots = nlohmann::json::array();
  std::uint64_t errors = 0;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRun& r = *robots_[i];
    digest.u64(r.served() ? r.lola->digest() : r.controller().digest());
    const SimTruth truth = r.body->truth();
    for (int k = 0; k < 3; ++k) {
      hashDouble(digest, truth.torso[k]);
      hashDouble(digest, truth.torsoRpy[k]);
    }
    robots.push_back(robotSummary(i, errors));
  }
  const BallState ball = world_->ball();
  for (int k = 0; k < 3; ++k)
    hashDouble(digest, ball.position[k]);
  nlohmann::json summary = runSummary(robots, errors);
  summary["log_digest"] = toHex(digest.digest());
  return summary;
}

nlohmann::json SimRunner::runSummary(const nlohmann::json& robots, std::uint64_t errors) const {
  int falls = 0;
  for (const auto& r : robots_)
    falls += r->falls;
  const BallState ball = world_->ball();
  nlohmann::json summary = {
      {"scenario", scenario_.name},
      {"scenario_file", scenario_.file.string()},
      {"seed", seed_},
      {"fidelity", fidelity_},
      {"perception", perception_},
      {"physics_hz", scenario_.physicsHz},
      {"physics_threads", options_.physicsThreads},
      {"sim_seconds", simSeconds_},
      {"wall_seconds", wallSeconds_},
      {"rtf", wallSeconds_ > 0 ? simSeconds_ / wallSeconds_ : 0.0},
      {"log_digest", ""},
      {"clock", options_.realtime ? "lockstep, paced on the wall clock" : "lockstep"},
      {"body", robots_.front()->body->description()},
      {"physics", true},
      {"robot_count", robots_.size()},
      {"falls", falls},
      {"ball_distance_m", world_->ballDistanceTravelled()},
      {"ball_final", vec(ball.position.head<2>())},
      {"module_errors", errors},
      {"robots", robots},
      {"events", events_},
  };
  if (!options_.serveLola.empty())
    summary["lola"] = {
        {"folder", options_.serveLola.string()},
        {"pacing", options_.lolaRealtime ? "real time" : "lockstep"},
        {"datagram_barrier_timeouts", gameController_ ? gameController_->barrierTimeouts() : 0}};
  const SimNetworkStats& ns = network_->stats();
  summary["network"] = {{"sent", ns.sent},
                        {"delivered", ns.delivered},
                        {"lost", ns.lost},
                        {"duplicated", ns.duplicated},
                        {"reordered", ns.reordered},
                        {"corrupted", ns.corrupted},
                        {"overflowed", ns.overflowed},
                        {"silenced", ns.silenced}};
  if (referee_) {
    const GameControlData& gc = referee_->data();
    summary["score"] = {gc.teams[0].score, gc.teams[1].score};
    summary["teams"] = {gc.teams[0].teamNumber, gc.teams[1].teamNumber};
    summary["game_state"] = gameStateName(gc.state);
    summary["state_timeline"] = gameController_->stateTimeline();
    summary["teamcomm"] = gameController_->teamcommSummary();
  } else {
    summary["score"] = {0, 0};
    summary["state_timeline"] = nlohmann::json::array();
  }
  addAllocation(summary);
  addLocalisationPictures(summary);
  return summary;
}

void SimRunner::addAllocation(nlohmann::json& summary) const {
  if (allocation_.empty()) return;
  summary["allocation"] = allocation_.summary();
  if (options_.pictures.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(options_.pictures, ec);
  if (ec) throw std::runtime_error(options_.pictures.string() + ": cannot create folder: " + ec.message());
  summary["pictures"] = allocation_.writePictures(options_.pictures);
}

void SimRunner::addLocalisationPictures(nlohmann::json& summary) const {
  if (options_.pictures.empty() || scenario_.localisationPictures.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(options_.pictures, ec);
  if (ec) throw std::runtime_error(options_.pictures.string() + ": cannot create folder: " + ec.message());
  for (const std::string& file :
       localisation_.writePictures(options_.pictures, field_, scenario_.localisationPictures))
    summary["pictures"].push_back(file);
}

}  // namespace splkit

// Serving LoLA (SimRun.h's serveLola): each simulated robot driven by a robot process over its own
// LoLA socket, the simulator pacing them in lockstep or in real time.

#include <poll.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "framework/Logging.h"
#include "modules/app/SimRunner.h"

#include <cmath>

namespace splkit {

namespace {

std::string robotName(int teamNumber, int player) {
  return "team" + std::to_string(teamNumber) + "-player" + std::to_string(player);
}

// The ids a NAO V6 reports are 20 characters; the simulator's say which robot they are.
lola::RobotIds simulatedIds(int teamNumber, int player) {
  auto id = [&](const std::string& part) {
    std::string s = "SIM" + part + "T" + std::to_string(teamNumber) + "P" + std::to_string(player);
    s.resize(20, '0');
    return s;
  };
  return {id("BODY"), "6.0.0", id("HEAD"), "6.0.0"};
}

// The robot process's own layer: who it is, where it starts (localisation's start, in its team's frame:
// a team places its robots where its configuration says, so this is no ground truth), and its first
// team-message sequence number drawn from the run's seed. `sign` is +1 where the team attacks +x.
void writeRobotLayer(const std::filesystem::path& file, const RobotRun& r, int teamNumber, int sign,
                     std::uint64_t seed) {
  const double theta = sign > 0 ? r.spec.at.z() : std::remainder(r.spec.at.z() + M_PI, 2 * M_PI);
  std::ofstream out(file);
  out << "# Written by splkit sim --serve-lola for the robot process of "
      << robotName(teamNumber, r.spec.player) << ".\nidentity: {team_number: " << teamNumber
      << ", player_number: " << r.spec.player << "}\n"
      << "modules:\n  Localisation: {start_known: true, start_pose: [" << sign * r.spec.at.x() << ", "
      << sign * r.spec.at.y() << ", " << theta << "]}\n  TeamComm: {first_sequence: " << seed << "}\n";
  if (!out) throw std::runtime_error(file.string() + ": cannot write the robot's layer");
}

}  // namespace

void SimRunner::addServedRobot(RobotRun& r, int teamNumber) {
  const std::filesystem::path dir = options_.serveLola;
  const std::string name = robotName(teamNumber, r.spec.player);
  LolaServerOptions lo;
  lo.ids = simulatedIds(teamNumber, r.spec.player);
  r.lola = std::make_unique<LolaServer>(dir / name, lo);
  if (perception_ == "camera")
    r.cameraStream = std::make_unique<CameraStreamServer>(dir / (name + ".camera"));
  const std::uint64_t robotSeed = seed_ * 1000003ULL + robots_.size();
  const int sign = referee_ ? referee_->attackSign(r.spec.team) : (r.spec.team == 0 ? 1 : -1);
  writeRobotLayer(dir / (name + ".yaml"), r, teamNumber, sign, streamSeed(robotSeed, 0) >> 48);
  log().info(
      "serving LoLA for robot {} at {}: splkit-robot --socket {} --layer {} --layer {}{} --udp-loopback",
      robots_.size() + 1, (dir / name).string(), (dir / name).string(), scenario_.file.string(),
      (dir / (name + ".yaml")).string(), options_.lolaRealtime ? "" : " --clock body");
}

// Lockstep: the game starts when every robot process is there (or the wait is over), so that no run
// depends on how fast the processes came up.
void SimRunner::waitForClients() {
  if (options_.lolaRealtime) return;
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(options_.lolaConnectSeconds);
  for (;;) {
    bool all = true;
    for (auto& r : robots_) {
      if (!r->served()) continue;
      r->lola->acceptWaiting();
      all = all && r->lola->stats().connected;
    }
    if (all) return;
    if (std::chrono::steady_clock::now() >= until) {
      log().warn("serving LoLA: not every robot process connected within {} s; starting without them",
                 options_.lolaConnectSeconds);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// One body cycle for the served robots: each gets its sensor map; in lockstep the simulator then waits
// for every connected client's answer, in real time it takes what comes until the cycle is over.
void SimRunner::serveCycle(Time t) {
  const DatagramCounts totals = awaitDatagrams();
  std::vector<LolaServer*> servers;
  for (auto& r : robots_) {
    if (!r->served()) continue;
    if (!totals.empty()) r->lola->sendPermit(totals);
    r->lola->sendSensors(r->body->sensors(), t);
    servers.push_back(r->lola.get());
  }
  if (servers.empty()) return;
  const auto deadline = options_.lolaRealtime ? wallStart_ + std::chrono::nanoseconds(t + cycle_) -
                                                    std::chrono::microseconds(500)
                                              : std::chrono::steady_clock::time_point::max();
  for (;;) {
    // Take what has come (a client that stopped answering is read too: it may be back).
    std::vector<pollfd> fds;
    std::chrono::microseconds patience{0};
    for (LolaServer* s : servers) {
      s->receive();
      if (s->fd() >= 0) fds.push_back({s->fd(), POLLIN, 0});
      patience = std::max(patience, s->patienceLeft());
    }
    const auto now = std::chrono::steady_clock::now();
    if ((!options_.lolaRealtime && patience.count() == 0) || now >= deadline || fds.empty()) break;
    // Lockstep: each client's answer is waited for as long as its LolaServer allows (patienceLeft).
    const auto left = options_.lolaRealtime
                          ? std::chrono::duration_cast<std::chrono::microseconds>(deadline - now)
                          : patience;
    const int timeoutMs = static_cast<int>(left.count() / 1000) + 1;
    if (::poll(fds.data(), fds.size(), timeoutMs) <= 0 && !options_.lolaRealtime) break;
  }
  for (LolaServer* s : servers)
    s->endCycle();
  logLolaNews(t);
}

// Clients coming and going, with the body's state at that moment (how a stopped or crashed robot
// process left its robot: sitting low and soft, or standing stiff, or already fallen).
void SimRunner::logLolaNews(Time t) {
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotRun& r = *robots_[i];
    if (!r.served()) continue;
    if (r.lola->takeConnected())
      logEvent(t, {{"event", "lola"}, {"robot", i + 1}, {"what", "client connected"}});
    if (!r.lola->takeGone()) continue;
    const SimTruth truth = r.body->truth();
    logEvent(t, {{"event", "lola"},
                 {"robot", i + 1},
                 {"what", "client gone"},
                 {"fallen", r.embodiment->fallen()},
                 {"torso_height", truth.torso.z()},
                 {"last_answer_stiffness_max", r.lola->lastAnswerStiffnessMax()},
                 {"joints", r.embodiment->jointPositions()}});
  }
}

// Lockstep over real UDP: before a step starts, every datagram the robot processes reported sending in
// the steps before it, and the GameController's own broadcasts, have arrived (StepReport.h).
// Called at the start of a step (before the referee hears the team's packets) and before the sensor
// maps go out: returns the running totals per port that every process must have received before the
// step (its permit), once the simulator has received them itself.
DatagramCounts SimRunner::awaitDatagrams() {
  if (options_.lolaRealtime || !gameController_ || !udp_) return {};
  DatagramCounts expected;
  for (auto& r : robots_)
    if (r->served())
      for (const auto& [port, count] : r->lola->reportedSent())
        expected[port] += count;
  gameController_->awaitHeard(expected, std::chrono::milliseconds(500));
  expected[kGameControllerPort] += gameController_->packetsSent();
  return expected;
}

// The frames just rendered, to the robots' processes, stamped in each one's body clock.
void SimRunner::streamFrames() {
  for (auto& r : robots_) {
    if (!r->cameraStream) continue;
    for (int c = 0; c < 2; ++c) {
      const auto frame = r->body->camera(static_cast<CameraId>(c));
      if (!frame || frame->sequence == r->framesStreamed[static_cast<std::size_t>(c)]) continue;
      r->framesStreamed[static_cast<std::size_t>(c)] = frame->sequence;
      RawCameraFrame raw{frame->width, frame->height, frame->sequence, r->lola->clientTime(frame->time),
                         frame->pixels};
      r->cameraStream->send(c, raw);
    }
  }
}

nlohmann::json SimRunner::lolaSummary(const RobotRun& r) const {
  const LolaServerStats& s = r.lola->stats();
  nlohmann::json rejected = nlohmann::json::object();
  for (std::size_t i = 0; i < lola::kRejectKinds; ++i)
    if (s.rejected[i] > 0) rejected[lola::rejectName(static_cast<lola::Reject>(i))] = s.rejected[i];
  nlohmann::json j = {{"socket", r.lola->path().string()},
                      {"connected", s.connections > 0},
                      {"connected_at_end", s.connected},
                      {"connections", s.connections},
                      {"packets_sent", s.packetsSent},
                      {"answers", s.answers},
                      {"missed", s.missed},
                      {"limp_periods", s.limpPeriods},
                      {"limp_cycles", s.limpCycles},
                      {"limp_at_end", r.lola->limp()},
                      {"rejected", rejected},
                      {"last_rejection", s.lastRejection},
                      {"digest", toHex(r.lola->digest())}};
  j["last_answer_stiffness_max"] = r.lola->lastAnswerStiffnessMax();
  std::vector<float> rtt = r.lola->roundtripsUs();
  std::sort(rtt.begin(), rtt.end());
  auto at = [&](double q) {
    return rtt.empty() ? 0.0
                       : static_cast<double>(rtt[std::min(
                             rtt.size() - 1, static_cast<std::size_t>(q * static_cast<double>(rtt.size())))]);
  };
  j["roundtrip_us_p50"] = at(0.5);
  j["roundtrip_us_p99"] = at(0.99);
  j["roundtrip_us_max"] = rtt.empty() ? 0.0 : static_cast<double>(rtt.back());
  std::uint64_t reported = 0;
  for (const auto& [port, count] : r.lola->reportedSent())
    reported += count;
  j["datagrams_reported"] = reported;
  if (r.cameraStream) j["frames_streamed"] = {r.cameraStream->sent(), r.cameraStream->dropped()};
  return j;
}

}  // namespace splkit

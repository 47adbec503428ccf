#pragma once

// One simulated robot's LoLA (FACTS.md 2), for a robot process to drive it exactly as it would drive a
// NAO V6: a Unix stream socket (DIR/team<N>-player<M>) on which the simulator sends the 896-byte sensor
// map of every body cycle and takes the actuator map that comes back (any subset of the keys, each laid
// over what was commanded before; a map LolaCodec rejects is counted with its reason and changes
// nothing). Until a client first answers, the body holds its placement (the simulator's switched-on
// robot). After that, a client that misses `limpAfterMisses` cycles in a row, or is gone, has its body go
// limp (stiffness 0, as LoLA does); it takes its commands again when a client answers again.
//
// Pacing is the caller's: in lockstep the simulator waits for every connected client's answer before it
// steps on (awaitAnswers), so runs reproduce; in real time it takes whatever came in the cycle.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "framework/Body.h"
#include "modules/nao/LolaCodec.h"
#include "modules/nao/StepReport.h"
#include "modules/nao/UnixSocket.h"

namespace splkit {

struct LolaServerOptions {
  int limpAfterMisses = 3;
  lola::RobotIds ids;
  // Lockstep: how long to wait for a connected client's answer before counting a miss. After a miss
  // the client gets only `lateAnswerTimeout` (wall clock, about a real LoLA cycle) until it answers
  // again: a hung process costs the game real time, not 2 s a cycle, and a slow one (a crash handler
  // taking over, a loaded machine) still has the time a real LoLA would give it.
  std::chrono::milliseconds answerTimeout{2000};
  std::chrono::milliseconds lateAnswerTimeout{12};
};

struct LolaServerStats {
  bool connected = false;
  std::uint64_t connections = 0, packetsSent = 0, sendFailures = 0, answers = 0, missed = 0;
  std::uint64_t limpCycles = 0, limpPeriods = 0;
  std::array<std::uint64_t, lola::kRejectKinds> rejected{};
  std::uint64_t rejectedTotal = 0;
  std::string lastRejection;
};

class LolaServer {
 public:
  LolaServer(const std::filesystem::path& path, const LolaServerOptions& options);
  const std::filesystem::path& path() const { return path_; }

  // Takes a waiting client (a newer one replaces the old).
  void acceptWaiting() { acceptClient(); }
  // A body cycle begins: take a waiting client (a newer one replaces the old), send it the frame.
  // `now` is the sim time of the frame (the client's body clock starts at its first packet).
  void sendSensors(const SensorFrame& frame, Time now);
  // Lockstep: true while a sent packet awaits its answer and the client's time to answer is not over.
  bool awaiting() const { return patienceLeft().count() > 0; }
  // Lockstep: how much longer this cycle's answer is waited for (zero: not waiting).
  std::chrono::microseconds patienceLeft() const;
  // Reads what the client sent (non-blocking); answers lay over the command.
  void receive();
  // The cycle ends: counts a miss when no answer came, and limps the body after several.
  void endCycle();
  // What the body gets: the client's commands, or limp; nothing before a client first answered.
  bool commands() const { return everAnswered_; }
  ActuatorFrame command() const;
  bool limp() const { return limp_; }
  int fd() const { return client_.valid() ? client_.fd() : -1; }
  const LolaServerStats& stats() const { return stats_; }
  // Sensor map out to actuator map back, per answer (microseconds, wall clock).
  const std::vector<float>& roundtripsUs() const { return roundtrips_; }
  // The client's body clock at sim time t (for the camera frames' times); -1 before its first packet.
  Time clientTime(Time t) const { return firstPacket_ < 0 ? -1 : t - firstPacket_; }
  // The datagrams its client reported sending, per port, over the run (StepReport.h; empty when the
  // client does not report).
  const DatagramCounts& reportedSent() const { return reported_; }
  // Before the step's sensor map: the running totals of datagrams per port its client must have received
  // before it starts the step (StepReport.h). Nothing when the client does not report.
  void sendPermit(const DatagramCounts& totals);
  // One-shot news for the run's event log: a client connected, a client went away.
  bool takeConnected() { return std::exchange(justConnected_, false); }
  bool takeGone() { return std::exchange(justGone_, false); }
  // The last answer's largest stiffness (what the client last asked for, limp or not).
  float lastAnswerStiffnessMax() const;
  // Every byte exchanged, hashed in order: two lockstep runs with the same digest moved the same bodies.
  std::uint64_t digest() const { return digest_; }

 private:
  void acceptClient();
  void dropClient(const std::string& why);
  void takeMaps();

  std::filesystem::path path_;
  LolaServerOptions options_;
  void takeReports();

  UnixSocket listener_, client_;
  UnixSocket syncListener_, syncClient_;
  std::vector<std::uint8_t> syncInbox_;
  DatagramCounts reported_;
  std::vector<std::uint8_t> out_, inbox_;
  ActuatorFrame command_{};
  bool answered_ = true, waitFor_ = false, limp_ = false, everAnswered_ = false;
  bool justConnected_ = false, justGone_ = false;
  int misses_ = 0;
  Time firstPacket_ = -1;
  std::chrono::steady_clock::time_point sentAt_{};
  std::vector<float> roundtrips_;
  LolaServerStats stats_;
  std::uint64_t digest_ = 0xcbf29ce484222325ULL;
};

}  // namespace splkit

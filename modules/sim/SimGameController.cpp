#include "modules/sim/SimGameController.h"

#include "framework/Hash.h"
#include "framework/ValueTraits.h"
#include "teamcomm/TeamMessage.h"

namespace splkit {

SimGameController::SimGameController(SimNetwork& network, DatagramNetwork& host, Referee& referee,
                                     const std::array<std::uint8_t, 2>& teamNumbers)
    : network_(network), referee_(referee), teamNumbers_(teamNumbers) {
  out_ = host.open(kGameControllerPort + 1000);  // any port but the robots'
  returns_ = host.open(kGameControllerReturnPort);
  network_.setTap([this](const Endpoint&, const Endpoint& to, std::size_t bytes) {
    for (std::size_t i = 0; i < 2; ++i)
      if (to.port == kTeamPortBase + teamNumbers_[i]) teamPackets_[i].push_back(bytes);
  });
}

void SimGameController::deliver(Time t) {
  const GameControlData& gc = referee_.data();
  if (gc.state != lastState_) {
    timeline_.push_back({{"time", toSeconds(t)}, {"state", gameStateName(gc.state)}});
    lastState_ = gc.state;
  }
  // What changes by itself between the 2 Hz packets (the packet number, clocks, the budget the teams
  // spend) takes no part in deciding whether the content changed; a state, set play, score or penalty
  // does.
  GameControlData out = gc;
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
  if (t != 0 && packet == lastPacket_ && t - lastDelivery_ < fromSeconds(0.5)) return;
  lastPacket_ = packet;
  lastDelivery_ = t;
  GameControlData sent = gc;
  sent.packetNumber = static_cast<std::uint8_t>(packetsSent_++);
  out_->send(encodeGameControlData(sent), Endpoint{network_.broadcastAddress(), kGameControllerPort});
}

std::vector<std::string> SimGameController::listen(Time t) {
  std::vector<std::string> said;
  for (int i = 0; i < 2; ++i) {
    auto& perMinute = packetsPerMinute_[static_cast<std::size_t>(i)];
    for (const std::size_t bytes : teamPackets_[static_cast<std::size_t>(i)]) {
      const std::uint64_t before = referee_.countedMessages(i);
      if (auto e = referee_.teamMessage(t, i, bytes)) said.push_back(e->describe());
      if (referee_.countedMessages(i) != before) {
        const auto minute = static_cast<std::size_t>(toSeconds(t) / 60.0);
        if (perMinute.size() <= minute) perMinute.resize(minute + 1, 0);
        ++perMinute[minute];
      }
    }
    teamPackets_[static_cast<std::size_t>(i)].clear();
  }
  while (auto d = returns_->receive()) {
    if (decodeReturnData(d->bytes, protocol_).ok()) {
      ++returnsValid_;
    } else {
      ++returnsRejected_;
    }
  }
  return said;
}

nlohmann::json SimGameController::teamcommSummary() const {
  const GameControlData& gc = referee_.data();
  nlohmann::json teams = nlohmann::json::array();
  for (int i = 0; i < 2; ++i) {
    teams.push_back({{"team", gc.teams[static_cast<std::size_t>(i)].teamNumber},
                     {"packets_counted", referee_.countedMessages(i)},
                     {"message_budget_left", gc.teams[static_cast<std::size_t>(i)].messageBudget},
                     {"illegal_communication", referee_.illegalCommunication(i)},
                     {"packets_per_minute", packetsPerMinute_[static_cast<std::size_t>(i)]}});
  }
  return {{"teams", teams}, {"gc_returns_valid", returnsValid_}, {"gc_returns_rejected", returnsRejected_}};
}

}  // namespace splkit

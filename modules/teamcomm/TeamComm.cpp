#include "modules/teamcomm/TeamComm.h"

#include <chrono>

#include "framework/Logging.h"

namespace splkit {

TeamComm::TeamComm() : Module(kName, kDescription) {
  bindMethod("status", "Counters and budget as JSON", {}, &TeamComm::statusJson);
}

TeamComm::~TeamComm() = default;

void TeamComm::init() {
  identity_ = requireIdentity(environment().services, "TeamComm");
  DatagramNetwork* network =
      environment().services ? environment().services->find<DatagramNetwork>() : nullptr;
  if (network == nullptr)
    throw std::runtime_error(
        "TeamComm needs a network (the run provides UDP on the robot, the simulated "
        "network in lockstep runs)");
  TeamChannelOptions o;
  o.teamNumber = identity_.teamNumber;
  o.playerNumber = identity_.playerNumber;
  o.maxPending = static_cast<std::size_t>(maxPending_());
  // A new number at every start, so teammates do not drop a restarted robot's packets as duplicates.
  o.firstSequence = static_cast<std::uint16_t>(
      firstSequence_() >= 0 ? firstSequence_()
                            : std::chrono::steady_clock::now().time_since_epoch().count() & 0xFFFF);
  o.budget.gameBudget = gameBudget_();
  o.budget.floor = floor_();
  o.budget.stoppageSecondsPerHalf = stoppage_();
  o.budget.halfSeconds = halfSeconds_();
  o.budget.creditCap = creditCap_();
  o.budget.routineReserve = routineReserve_();
  o.budget.allocationBorrow = borrow_();
  o.budget.minRoutineInterval = minRoutine_();
  o.budget.minAllocationInterval = minAllocation_();
  o.budget.uncountedInterval = uncounted_();
  o.validate();  // cross-parameter checks (the reserve below the cap)
  const auto port = static_cast<std::uint16_t>(kTeamPortBase + identity_.teamNumber);
  socket_ = network->open(port);
  channel_ = std::make_unique<TeamChannel>(o, *socket_, Endpoint{network->broadcastAddress(), port});
}

void TeamComm::cycle() {
  const double t = toSeconds(now());
  const auto game = game_();
  const bool newGame = game.written() && game.sequence() != lastGameSequence_;
  if (newGame) lastGameSequence_ = game.sequence();
  const auto outbox = outbox_();
  if (outbox.written() && outbox.sequence() != lastOutboxSequence_) {
    lastOutboxSequence_ = outbox.sequence();
    for (const OutgoingMessage& m : outbox->messages) {
      if (!channel_->post(m.message, t + m.dueIn, t + m.expiresIn) && channel_->stats().invalidDropped == 1)
        log().warn(
            "a queued {} has fields the team message cannot carry; dropped (counted in teamcomm.status)",
            messageKindName(m.message));
    }
  }
  RobotStateMessage self;
  if (const RobotStateMessage* s = self_().get()) self = *s;
  const auto& received = channel_->cycle(t, self, game.get(), newGame);

  TeamInbox inbox;
  inbox.messages.reserve(received.size());
  for (const ReceivedMessage& m : received)
    inbox.messages.push_back({m.player, m.time, m.message});
  const bool heard = !inbox.messages.empty();
  inbox_.set(std::move(inbox));
  if (heard || !teammates_.get()) {
    Teammates mates;
    for (int p = 1; p <= 20; ++p) {
      const TeammateInfo& info = channel_->teammates()[static_cast<std::size_t>(p)];
      if (info.heard) mates.robots.push_back({p, info.lastHeard, info.packets, info.hasState, info.state});
    }
    teammates_.set(std::move(mates));
  }
  const TeamChannelStats& s = channel_->stats();
  TeamCommStatus st;
  st.packetsSent = s.packetsSent;
  st.packetsSentCounted = s.packetsSentCounted;
  st.sendFailures = s.sendFailures;
  st.packetsReceived = s.packetsReceived;
  st.packetsRejected = s.packetsRejected;
  st.maxPacketBytes = s.maxPacketBytes;
  for (std::size_t k = 1; k < s.messagesSent.size(); ++k)
    st.allocationMessagesSent += s.messagesSent[k];
  st.pendingDropped = s.pendingDropped;
  st.pendingExpired = s.pendingExpired;
  st.pending = channel_->pending();
  st.invalidDropped = s.invalidDropped;
  st.invalidState = s.invalidState;
  st.allocationDelayMean =
      s.allocationSent ? s.allocationDelaySum / static_cast<double>(s.allocationSent) : 0.0;
  st.allocationDelayMax = s.allocationDelayMax;
  st.allocationDelayedOver1s = s.allocationDelayedOver1s;
  st.budgetLeft = channel_->governor().budgetLeft();
  st.credit = channel_->governor().credit();
  st.ratePerSecond = channel_->governor().rate();
  st.counting = channel_->governor().counting();
  st.lastRejection = channel_->receiver().lastRejection();
  if (s.sendFailures != 0 && status_.get() && status_.get()->sendFailures != s.sendFailures)
    log().warn("team message not sent: {}", channel_->lastSendError());
  lastStatus_ = st;
  status_.set(std::move(st));
}

nlohmann::json TeamComm::statusJson() const {
  return valueToJson(lastStatus_);
}

}  // namespace splkit

#include "teamcomm/TeamChannel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace splkit {

namespace {

// Each player starts at its own point of the pace, unless the caller chose one.
BudgetOptions phased(const TeamChannelOptions& o) {
  BudgetOptions b = o.budget;
  if (b.phase == 0.0 && o.playerNumber >= 1 && b.teamSize >= 1)
    b.phase = static_cast<double>((o.playerNumber - 1) % b.teamSize) / b.teamSize;
  return b;
}

}  // namespace

void TeamChannelOptions::validate() const {
  if (playerNumber < 1 || playerNumber > kMaxPlayers)
    throw std::invalid_argument("team channel: player number " + std::to_string(playerNumber) +
                                " is not 1..20");
  if (maxPending < 1 || maxPending > 1024)
    throw std::invalid_argument("team channel: max_pending must be 1..1024");
  budget.validate();
}

TeamChannel::TeamChannel(TeamChannelOptions options, DatagramSocket& socket, Endpoint broadcast)
    : o_(options),
      socket_(socket),
      broadcast_(broadcast),
      receiver_(options.teamNumber, options.playerNumber),
      governor_(phased(options)),
      sequence_(options.firstSequence) {
  o_.validate();
}

bool TeamChannel::post(const TeamMessage& message, double due, double expires) {
  if (!isValid(message)) {
    ++stats_.invalidDropped;
    return false;
  }
  if (pending_.size() >= o_.maxPending) {
    pending_.pop_front();
    ++stats_.pendingDropped;
  }
  pending_.push_back({message, due, expires, order_++});
  return true;
}

std::uint64_t TeamChannel::sentSinceLastHeard(std::uint8_t player, std::uint16_t sequence) {
  // The GameController counts every packet a teammate sent, including those lost or damaged on the
  // way to us: the gap in its sequence numbers says how many that was. A damaged packet is paid
  // this way too, when the sender's next one arrives. A late packet (behind, inside the receiver's
  // window) was paid in the gap that passed it; one further behind is a sender that restarted, paid
  // as one. Counting too many is harmless with a GameController, whose budget replaces the count.
  std::optional<std::uint16_t>& newest = newestSequence_[player];
  if (!newest) {
    newest = sequence;
    return 1;
  }
  const auto ahead = static_cast<std::uint16_t>(sequence - *newest);
  if (ahead >= 0x8000 && static_cast<std::uint16_t>(*newest - sequence) < 64) return 0;
  newest = sequence;
  // A jump of 64 or more is a restart (a new first sequence number), paid as one.
  return ahead >= 1 && ahead < 64 ? ahead : 1;
}

void TeamChannel::receiveAll(double now) {
  while (auto d = socket_.receive()) {
    std::optional<TeamPacket> p = receiver_.accept(d->bytes);
    if (!p) {
      ++stats_.packetsRejected;
      continue;
    }
    ++stats_.packetsReceived;
    const std::uint64_t sent = sentSinceLastHeard(p->playerNumber, p->sequence);
    governor_.heard(sent);
    const bool late = sent == 0;  // overtaken by a newer packet: its messages count, its state is old
    TeammateInfo& t = teammates_[p->playerNumber];
    t.heard = true;
    t.lastHeard = now;
    ++t.packets;
    for (std::size_t i = 0; i < p->count; ++i) {
      const TeamMessage& m = p->messages[i];
      ++stats_.messagesReceived[m.index()];
      if (const auto* s = std::get_if<RobotStateMessage>(&m); s && !late) {
        t.hasState = true;
        t.state = *s;
        t.stateTime = now;
      }
      inbox_.push_back({p->playerNumber, now, m});
    }
  }
}

bool TeamChannel::sendPacket(double now, const RobotStateMessage& self) {
  TeamPacket packet;
  packet.teamNumber = o_.teamNumber;
  packet.playerNumber = o_.playerNumber;
  packet.sequence = sequence_;
  // The state first (teammates always want it), then queued messages by due time and order. A state
  // the encoder would refuse (a NaN from a broken estimate) is left out rather than hold back the
  // allocation messages.
  if (isValid(self)) {
    packet.add(self);
  } else {
    ++stats_.invalidState;
  }
  std::vector<std::size_t> order(pending_.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pending_[a].due < pending_[b].due; });
  std::vector<bool> taken(pending_.size(), false);
  for (std::size_t i : order) {
    if (packet.add(pending_[i].message)) taken[i] = true;
  }
  if (packet.count == 0) return false;  // no state to tell and nothing queued: a header is not worth a packet
  std::array<std::uint8_t, kTeamPacketMaxBytes> bytes{};
  const std::size_t n = encodeTeamPacket(packet, bytes);
  if (n == 0) {
    // Only a message with invalid fields gets here: drop the queue rather than retry it forever.
    ++stats_.sendFailures;
    lastSendError_ = "a queued message has invalid fields; " + std::to_string(pending_.size()) + " dropped";
    stats_.pendingDropped += pending_.size();
    pending_.clear();
    return false;
  }
  if (!socket_.send(std::span<const std::uint8_t>(bytes.data(), n), broadcast_)) {
    ++stats_.sendFailures;
    lastSendError_ = socket_.lastError();
    return false;
  }
  ++sequence_;
  const bool counted = governor_.counting();
  governor_.sent(now);
  ++stats_.packetsSent;
  if (counted) ++stats_.packetsSentCounted;
  stats_.maxPacketBytes = std::max(stats_.maxPacketBytes, n);
  for (std::size_t i = 0; i < packet.count; ++i)
    ++stats_.messagesSent[packet.messages[i].index()];
  std::deque<Pending> rest;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    if (!taken[i]) {
      rest.push_back(std::move(pending_[i]));
      continue;
    }
    const double delay = std::max(0.0, now - pending_[i].due);
    ++stats_.allocationSent;
    stats_.allocationDelaySum += delay;
    stats_.allocationDelayMax = std::max(stats_.allocationDelayMax, delay);
    if (delay > 1.0) ++stats_.allocationDelayedOver1s;
  }
  pending_.swap(rest);
  return true;
}

const std::vector<ReceivedMessage>& TeamChannel::cycle(double now, const RobotStateMessage& self,
                                                       const GameControlData* game, bool newGamePacket) {
  inbox_.clear();
  receiveAll(now);
  int team = -1;
  if (game) {
    for (int i = 0; i < 2; ++i)
      if (game->teams[static_cast<std::size_t>(i)].teamNumber == o_.teamNumber) team = i;
  }
  governor_.update(now, team >= 0 ? game : nullptr, team, newGamePacket);
  const auto expired =
      std::remove_if(pending_.begin(), pending_.end(), [&](const Pending& p) { return p.expires < now; });
  stats_.pendingExpired += static_cast<std::uint64_t>(pending_.end() - expired);
  pending_.erase(expired, pending_.end());
  const bool urgent =
      std::any_of(pending_.begin(), pending_.end(), [&](const Pending& p) { return p.due <= now; });
  if (urgent && governor_.mayAllocation(now)) {
    sendPacket(now, self);
  } else if (governor_.mayRoutine(now)) {
    sendPacket(now, self);
  }
  return inbox_;
}

}  // namespace splkit

#include "teamcomm/TeamReceiver.h"

namespace splkit {

TeamReceiver::TeamReceiver(std::uint8_t teamNumber, std::uint8_t playerNumber)
    : team_(teamNumber), player_(playerNumber) {}

std::uint64_t TeamReceiver::rejectedTotal() const {
  std::uint64_t n = 0;
  for (auto c : rejected_)
    n += c;
  return n;
}

const std::optional<TeamPacket>& TeamReceiver::last(std::uint8_t player) const {
  static const std::optional<TeamPacket> none;
  return player >= 1 && player <= kMaxPlayers ? last_[player] : none;
}

TeamReceiver::Fresh TeamReceiver::fresh(Window& w, std::uint16_t sequence) {
  if (!w.any) {
    w = {true, sequence, 1};
    return Fresh::Newest;
  }
  // Distance in the 16-bit circle: ahead of the newest is new; up to 63 behind is checked against the
  // window; further behind is a sender that restarted (its sequence began again), which is accepted.
  const auto ahead = static_cast<std::uint16_t>(sequence - w.newest);
  if (ahead != 0 && ahead < 0x8000) {
    w.seen = ahead >= 64 ? 1 : (w.seen << ahead) | 1;
    w.newest = sequence;
    return Fresh::Newest;
  }
  const auto behind = static_cast<std::uint16_t>(w.newest - sequence);
  if (behind >= 64) {
    w = {true, sequence, 1};
    return Fresh::Newest;
  }
  const std::uint64_t bit = 1ull << behind;
  if (w.seen & bit) return Fresh::Duplicate;
  w.seen |= bit;
  return Fresh::Late;
}

std::optional<TeamPacket> TeamReceiver::accept(std::span<const std::uint8_t> bytes) {
  auto reject = [&](TeamPacketError e, const std::string& detail) -> std::optional<TeamPacket> {
    ++rejected_[static_cast<std::size_t>(e)];
    lastRejection_ = std::string(teamPacketErrorName(e)) + ": " + detail;
    return std::nullopt;
  };
  TeamPacketResult r = decodeTeamPacket(bytes);
  if (!r.ok()) return reject(r.error, r.detail);
  const TeamPacket& p = r.packet;
  if (p.teamNumber != team_)
    return reject(TeamPacketError::ForeignTeam,
                  "team " + std::to_string(p.teamNumber) + " on team " + std::to_string(team_) + "'s port");
  if (p.playerNumber == player_) return reject(TeamPacketError::Own, "our own packet");
  const Fresh f = fresh(windows_[p.playerNumber], p.sequence);
  if (f == Fresh::Duplicate)
    return reject(TeamPacketError::Duplicate,
                  "player " + std::to_string(p.playerNumber) + " sequence " + std::to_string(p.sequence));
  ++accepted_;
  if (f == Fresh::Newest) last_[p.playerNumber] = p;
  return p;
}

}  // namespace splkit

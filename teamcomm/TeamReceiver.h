#pragma once

// The receiving end of the team channel: decodes, drops what is not for us (another team's number,
// our own broadcast coming back, a duplicate), counts every rejection by reason, and keeps the last
// valid packet of each teammate. Duplicates are recognised per sender by a 64-packet window of
// sequence numbers, so packets that arrive out of order are still accepted once each; a sender that
// restarts picks a new first sequence number (TeamChannelOptions::firstSequence), which is accepted
// unless it happens to land in the 64 behind its old newest one.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "teamcomm/TeamMessage.h"

namespace splkit {

class TeamReceiver {
 public:
  TeamReceiver(std::uint8_t teamNumber, std::uint8_t playerNumber);

  // The packet if it is valid and new, else nullopt (the reason is counted and in lastRejection()).
  std::optional<TeamPacket> accept(std::span<const std::uint8_t> bytes);

  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected(TeamPacketError e) const { return rejected_[static_cast<std::size_t>(e)]; }
  std::uint64_t rejectedTotal() const;
  const std::string& lastRejection() const { return lastRejection_; }
  // A teammate's newest valid packet (player 1..20), if any arrived: a late one (overtaken by a newer
  // sequence number) is returned by accept() for its messages but does not replace it.
  const std::optional<TeamPacket>& last(std::uint8_t player) const;

 private:
  struct Window {
    bool any = false;
    std::uint16_t newest = 0;
    std::uint64_t seen = 0;  // bit k: newest - k was accepted
  };
  enum class Fresh { Newest, Late, Duplicate };
  Fresh fresh(Window& w, std::uint16_t sequence);

  std::uint8_t team_;
  std::uint8_t player_;
  std::uint64_t accepted_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(TeamPacketError::kCount)> rejected_{};
  std::string lastRejection_;
  std::array<Window, 21> windows_{};
  std::array<std::optional<TeamPacket>, 21> last_{};
};

}  // namespace splkit

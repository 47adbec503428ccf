// Any bytes as a team packet: the decoder must answer with a status, never crash or read outside the
// input. Accepted packets must be represented exactly: re-encoding gives the input bytes back, and
// decoding those again gives the same packet. The receivers (which live across inputs, so sequences of
// inputs exercise their duplicate windows) must count every input once and never let a rejected packet
// change what they keep.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "teamcomm/BitStream.h"
#include "teamcomm/TeamMessage.h"
#include "teamcomm/TeamReceiver.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

bool samePacket(const splkit::TeamPacket& a, const splkit::TeamPacket& b) {
  if (a.teamNumber != b.teamNumber || a.playerNumber != b.playerNumber || a.sequence != b.sequence ||
      a.count != b.count)
    return false;
  for (std::size_t i = 0; i < a.count; ++i)
    if (!(a.messages[i] == b.messages[i])) return false;
  return true;
}

bool isDecoderError(splkit::TeamPacketError e) {
  using E = splkit::TeamPacketError;
  return e == E::TooShort || e == E::TooLong || e == E::BadMagic || e == E::BadVersion ||
         e == E::BadChecksum || e == E::Malformed;
}

void checkReceiver(splkit::TeamReceiver& rx, std::uint8_t team, std::uint8_t self,
                   std::span<const std::uint8_t> bytes, const splkit::TeamPacketResult& decoded) {
  const std::uint64_t total = rx.accepted() + rx.rejectedTotal();
  const std::uint8_t player = decoded.ok() ? decoded.packet.playerNumber : 0;
  const bool had = player != 0 && rx.last(player).has_value();
  const splkit::TeamPacket before = had ? *rx.last(player) : splkit::TeamPacket{};
  const auto p = rx.accept(bytes);
  check(rx.accepted() + rx.rejectedTotal() == total + 1);
  if (p) {
    check(decoded.ok() && samePacket(*p, decoded.packet));
    check(p->teamNumber == team && p->playerNumber != self);
    // The newest packet replaces what was kept; a late one (behind the newest) leaves it.
    check(rx.last(player).has_value());
    check(samePacket(*rx.last(player), *p) || (had && samePacket(*rx.last(player), before)));
  } else {
    check(!rx.lastRejection().empty());
    if (!decoded.ok()) check(rx.rejected(decoded.error) > 0);
    if (player != 0) {
      check(rx.last(player).has_value() == had);
      if (had) check(samePacket(*rx.last(player), before));
    }
  }
  check(!rx.last(0).has_value() && !rx.last(21).has_value());
}

void checkDecoder(std::span<const std::uint8_t> bytes, const splkit::TeamPacketResult& r) {
  if (r.ok()) {
    check(r.packet.playerNumber >= 1 && r.packet.playerNumber <= 20);
    check(r.packet.count <= splkit::kMaxMessagesPerPacket);
    std::array<std::uint8_t, splkit::kTeamPacketMaxBytes> out{};
    const std::size_t n = splkit::encodeTeamPacket(r.packet, out);
    check(n == bytes.size() &&
          std::equal(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), bytes.begin()));
    check(r.packet.encodedBytes() == n);
    const splkit::TeamPacketResult again =
        splkit::decodeTeamPacket(std::span<const std::uint8_t>(out.data(), n));
    check(again.ok() && samePacket(again.packet, r.packet));
    std::array<std::uint8_t, splkit::kTeamPacketMaxBytes> out2{};
    check(splkit::encodeTeamPacket(again.packet, out2) == n && out2 == out);
    for (std::size_t i = 0; i < r.packet.count; ++i)
      check(splkit::messageKindName(r.packet.messages[i]) != nullptr);
  } else {
    check(!r.detail.empty() && isDecoderError(r.error) && r.packet.count == 0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  const splkit::TeamPacketResult r = splkit::decodeTeamPacket(bytes);
  checkDecoder(bytes, r);

  // Random bytes almost never carry a valid CRC, which would leave the field checks unexplored: the
  // same bytes with their CRC made right go through the decoder too.
  std::vector<std::uint8_t> fixed(bytes.begin(), bytes.end());
  if (size >= 2 && size <= splkit::kTeamPacketMaxBytes) {
    const std::uint16_t crc = splkit::crc16(std::span<const std::uint8_t>(fixed.data(), size - 2));
    fixed[size - 2] = static_cast<std::uint8_t>(crc >> 8);
    fixed[size - 1] = static_cast<std::uint8_t>(crc & 0xFF);
  }
  const splkit::TeamPacketResult f = splkit::decodeTeamPacket(fixed);
  checkDecoder(fixed, f);

  // One receiver for the team most seeds use and one for team 0; both keep state across inputs and
  // see both versions.
  static splkit::TeamReceiver team5(5, 3);
  static splkit::TeamReceiver team0(0, 1);
  checkReceiver(team5, 5, 3, bytes, r);
  checkReceiver(team0, 0, 1, bytes, r);
  checkReceiver(team5, 5, 3, fixed, f);
  checkReceiver(team0, 0, 1, fixed, f);
  return 0;
}

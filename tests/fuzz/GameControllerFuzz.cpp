// Any bytes as a GameController packet and as a return packet: the decoders must answer with a status
// (or a value), never crash or read outside the input. Accepted packets must be represented exactly:
// re-encoding gives the input bytes back, and decoding those again gives the same bytes. The receiver
// must never let a rejected packet change its state.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "teamcomm/GameControllerCodec.h"

namespace {

const splkit::GameControllerProtocol& protocol() {
  static const splkit::GameControllerProtocol p = splkit::GameControllerProtocol::make("spl", 18, 4);
  return p;
}

void check(bool ok) {
  if (!ok) std::abort();
}

template <class Array>
bool sameBytes(const Array& a, std::span<const std::uint8_t> b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
}

void checkReceiver(splkit::GameControllerReceiver& rx, std::span<const std::uint8_t> bytes) {
  const bool had = rx.last().has_value();
  const auto before = had ? splkit::encodeGameControlData(*rx.last()) : std::array<std::uint8_t, 118>{};
  const std::uint64_t total = rx.accepted() + rx.rejectedTotal();
  const bool accepted = rx.accept(bytes);
  check(rx.accepted() + rx.rejectedTotal() == total + 1);
  if (accepted) {
    check(rx.last().has_value() && sameBytes(splkit::encodeGameControlData(*rx.last()), bytes));
  } else {
    check(rx.last().has_value() == had);
    if (had) check(splkit::encodeGameControlData(*rx.last()) == before);
    check(!rx.lastRejection().empty());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);

  const splkit::GcDecodeResult r = splkit::decodeGameControlData(bytes, protocol());
  if (r.ok()) {
    const auto encoded = splkit::encodeGameControlData(r.data);
    check(sameBytes(encoded, bytes));
    const splkit::GcDecodeResult again = splkit::decodeGameControlData(encoded, protocol());
    check(again.ok() && splkit::encodeGameControlData(again.data) == encoded);
  } else {
    check(!r.detail.empty() && r.error != splkit::GcError::ForeignTeam);
  }

  const splkit::GcReturnDecodeResult rr = splkit::decodeReturnData(bytes, protocol());
  if (rr.ok()) {
    const auto encoded = splkit::encodeReturnData(rr.data, protocol());
    check(sameBytes(encoded, bytes));
    const splkit::GcReturnDecodeResult again = splkit::decodeReturnData(encoded, protocol());
    check(again.ok() && splkit::encodeReturnData(again.data, protocol()) == encoded);
  } else {
    check(!rr.detail.empty());
  }

  // Receivers live across inputs, so a sequence of inputs exercises state kept from earlier packets.
  static splkit::GameControllerReceiver anyTeam(0, protocol());
  static splkit::GameControllerReceiver team5(5, protocol());
  checkReceiver(anyTeam, bytes);
  checkReceiver(team5, bytes);
  if (team5.last().has_value()) {
    const int i = team5.ownTeamIndex();
    check((i == 0 || i == 1) && team5.last()->teams[static_cast<std::size_t>(i)].teamNumber == 5);
  }
  return 0;
}

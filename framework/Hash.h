#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "framework/Random.h"

namespace splkit {

// A streaming 64-bit hash for run digests. Not cryptographic: it only has to make two runs that wrote
// different bytes disagree. Word-at-a-time so that hashing a camera image stays cheap.
class Hasher {
 public:
  // Words go round-robin into four independent lanes, so that consecutive words do not wait for each
  // other's multiplies (with one chain, a 14-robot kinematic run spent a fifth of its time here). A word's
  // lane and its place in the lane both follow from its position, so the digest still depends on the order of
  // the words.
  void u64(std::uint64_t v) {
    std::uint64_t& lane = lanes_[count_ & 3];
    lane = rotl(lane + v * kPrime2, 31) * kPrime1;
    ++count_;
  }
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= size; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      u64(w);
    }
    std::uint64_t tail = 0;
    if (size > i) std::memcpy(&tail, p + i, size - i);  // an empty vector's data() may be null
    u64(tail ^ (static_cast<std::uint64_t>(size) << 56));
  }
  void string(const std::string& s) { bytes(s.data(), s.size()); }
  std::uint64_t digest() const {
    std::uint64_t h = mix(count_ ^ 0xD6E8FEB86659FD93ULL);
    for (const std::uint64_t lane : lanes_)
      h = mix(h ^ mix(lane));
    return h;
  }
  std::string hex() const;

  static std::uint64_t mix(std::uint64_t z) { return splitmixFinalise(z); }

 private:
  static constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ULL;
  static constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4FULL;
  static std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

  std::uint64_t lanes_[4] = {0x243F6A8885A308D3ULL, 0x13198A2E03707344ULL, 0xA4093822299F31D0ULL,
                             0x082EFA98EC4E6C89ULL};
  std::uint64_t count_ = 0;
};

std::string toHex(std::uint64_t value);
inline std::string Hasher::hex() const {
  return toHex(digest());
}

}  // namespace splkit

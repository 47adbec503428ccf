#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace splkit {

// A streaming 64-bit hash for run digests. Not cryptographic: it only has to make two runs that wrote
// different bytes disagree. Word-at-a-time so that hashing a camera image stays cheap.
class Hasher {
 public:
  void u64(std::uint64_t v) {
    state_ ^= v + 0x9E3779B97F4A7C15ULL + (state_ << 6) + (state_ >> 2);
    state_ = mix(state_);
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
    std::memcpy(&tail, p + i, size - i);
    u64(tail ^ (static_cast<std::uint64_t>(size) << 56));
  }
  void string(const std::string& s) { bytes(s.data(), s.size()); }
  std::uint64_t digest() const { return mix(state_ ^ 0xD6E8FEB86659FD93ULL); }
  std::string hex() const;

  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_ = 0x243F6A8885A308D3ULL;
};

std::string toHex(std::uint64_t value);
inline std::string Hasher::hex() const {
  return toHex(digest());
}

}  // namespace splkit

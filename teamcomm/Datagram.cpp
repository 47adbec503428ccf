#include "teamcomm/Datagram.h"

namespace splkit {

std::optional<std::uint32_t> parseIpv4(const std::string& text) {
  std::uint32_t address = 0;
  std::size_t i = 0;
  for (int part = 0; part < 4; ++part) {
    if (part > 0) {
      if (i >= text.size() || text[i] != '.') return std::nullopt;
      ++i;
    }
    const std::size_t start = i;
    unsigned value = 0;
    // Hand-rolled rather than stoi/strtoul/inet_aton: those accept spaces, signs, hex or octal, and an
    // address from a configuration file that silently means something else is worse than an error.
    while (i < text.size() && text[i] >= '0' && text[i] <= '9' && i - start < 3) {
      value = value * 10 + static_cast<unsigned>(text[i] - '0');
      ++i;
    }
    const std::size_t digits = i - start;
    if (digits == 0 || value > 255) return std::nullopt;
    // inet_aton and ping read "010" as octal 8; refusing it keeps us from disagreeing with them.
    if (digits > 1 && text[start] == '0') return std::nullopt;
    address = (address << 8) | value;
  }
  if (i != text.size()) return std::nullopt;
  return address;
}

std::string formatIpv4(std::uint32_t address) {
  std::string text;
  text.reserve(15);
  for (int shift = 24; shift >= 0; shift -= 8) {
    text += std::to_string((address >> shift) & 0xFFu);
    if (shift > 0) text += '.';
  }
  return text;
}

}  // namespace splkit

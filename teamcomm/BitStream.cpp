#include "teamcomm/BitStream.h"

#include <array>
#include <bit>
#include <cmath>

namespace splkit {

BitWriter::BitWriter(std::span<std::uint8_t> buffer) : buffer_(buffer), capacity_(buffer.size() * 8) {
  for (auto& b : buffer_)
    b = 0;
}

void BitWriter::write(std::uint32_t value, int bits) {
  if (failed_) return;
  if (bits < 0 || bits > 32 || (bits < 32 && (value >> bits) != 0) ||
      static_cast<std::size_t>(bits) > capacity_ - bits_) {
    failed_ = true;
    return;
  }
  // A byte's worth at a time: the free bits of the current byte take the value's top bits.
  int left = bits;
  while (left > 0) {
    const int room = 8 - static_cast<int>(bits_ % 8);
    const int take = left < room ? left : room;
    const std::uint32_t chunk = (value >> (left - take)) & ((1u << take) - 1u);
    buffer_[bits_ / 8] = static_cast<std::uint8_t>(buffer_[bits_ / 8] | (chunk << (room - take)));
    bits_ += static_cast<std::size_t>(take);
    left -= take;
  }
}

void BitWriter::align() {
  const std::size_t pad = (8 - bits_ % 8) % 8;
  if (pad > capacity_ - bits_) {
    failed_ = true;
    return;
  }
  bits_ += pad;
}

BitReader::BitReader(std::span<const std::uint8_t> data) : data_(data), capacity_(data.size() * 8) {}

std::uint32_t BitReader::read(int bits) {
  if (failed_) return 0;
  if (bits < 0 || bits > 32 || static_cast<std::size_t>(bits) > capacity_ - bits_) {
    failed_ = true;
    return 0;
  }
  std::uint32_t v = 0;
  int left = bits;
  while (left > 0) {
    const int room = 8 - static_cast<int>(bits_ % 8);
    const int take = left < room ? left : room;
    const std::uint32_t chunk =
        (static_cast<std::uint32_t>(data_[bits_ / 8]) >> (room - take)) & ((1u << take) - 1u);
    // take is at most 8, so the shift of a 32-bit value by it is defined even when bits is 32.
    v = (v << take) | chunk;
    bits_ += static_cast<std::size_t>(take);
    left -= take;
  }
  return v;
}

void BitReader::align() {
  const std::size_t pad = (8 - bits_ % 8) % 8;
  if (pad > capacity_ - bits_) {
    failed_ = true;
    return;
  }
  bits_ += pad;
}

std::uint32_t quantise(double value, double lo, double hi, int bits) {
  const double top = static_cast<double>((1ull << bits) - 1);
  if (!(value > lo)) return 0;  // also NaN: callers check finiteness before, this keeps it defined
  if (value >= hi) return static_cast<std::uint32_t>(top);
  return static_cast<std::uint32_t>(std::lround((value - lo) / (hi - lo) * top));
}

double dequantise(std::uint32_t code, double lo, double hi, int bits) {
  const double top = static_cast<double>((1ull << bits) - 1);
  return lo + (hi - lo) * (static_cast<double>(code) / top);
}

std::uint16_t floatToHalf(float value) {
  const std::uint32_t f = std::bit_cast<std::uint32_t>(value);
  const std::uint32_t sign = (f >> 16) & 0x8000u;
  const std::uint32_t absBits = f & 0x7FFFFFFFu;
  if (absBits == 0x7F800000u) return static_cast<std::uint16_t>(sign | 0x7C00u);  // infinity
  if (absBits > 0x7F800000u) {
    // NaN keeps the top of its payload, so that every half NaN survives halfToFloat and back (a
    // decoded packet re-encodes to its own bytes); a payload only in the low bits becomes the quiet bit.
    const std::uint32_t payload = (absBits >> 13) & 0x3FFu;
    return static_cast<std::uint16_t>(sign | 0x7C00u | (payload != 0 ? payload : 0x0200u));
  }
  if (absBits >= 0x477FF000u) return static_cast<std::uint16_t>(sign | 0x7C00u);  // rounds beyond 65504
  const int exponent = static_cast<int>(absBits >> 23) - 127;
  std::uint32_t mantissa = (absBits & 0x7FFFFFu) | 0x800000u;
  int shift;
  std::uint32_t halfExponent;
  if (exponent < -14) {  // subnormal half (or zero)
    shift = 13 + (-14 - exponent);
    if (shift > 24) return static_cast<std::uint16_t>(sign);
    halfExponent = 0;
  } else {
    shift = 13;
    halfExponent = static_cast<std::uint32_t>(exponent + 15);
    mantissa &= 0x7FFFFFu;
  }
  std::uint32_t kept = mantissa >> shift;
  const std::uint32_t rest = mantissa & ((1u << shift) - 1u);
  const std::uint32_t halfway = 1u << (shift - 1);
  if (rest > halfway || (rest == halfway && (kept & 1u))) ++kept;
  // A carry out of the mantissa moves into the exponent by itself.
  return static_cast<std::uint16_t>(sign | ((halfExponent << 10) + kept));
}

float halfToFloat(std::uint16_t h) {
  const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
  const std::uint32_t exponent = (h >> 10) & 0x1Fu;
  const std::uint32_t mantissa = h & 0x3FFu;
  if (exponent == 0x1F) return std::bit_cast<float>(sign | 0x7F800000u | (mantissa << 13));
  if (exponent == 0) {
    const float m = std::ldexp(static_cast<float>(mantissa), -24);
    return sign ? -m : m;
  }
  return std::bit_cast<float>(sign | ((exponent + 112) << 23) | (mantissa << 13));
}

namespace {

// The CRC of every byte value, so that a byte costs one lookup instead of eight shifts.
constexpr std::array<std::uint16_t, 256> makeCrcTable() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned b = 0; b < 256; ++b) {
    auto crc = static_cast<std::uint16_t>(b << 8);
    for (int i = 0; i < 8; ++i)
      crc = static_cast<std::uint16_t>((crc & 0x8000u) ? (crc << 1) ^ 0x1021u : crc << 1);
    table[b] = crc;
  }
  return table;
}
constexpr std::array<std::uint16_t, 256> kCrcTable = makeCrcTable();

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> data) {
  std::uint16_t crc = 0xFFFF;
  for (const std::uint8_t byte : data)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable[((crc >> 8) ^ byte) & 0xFFu]);
  return crc;
}

}  // namespace splkit

#pragma once

// Bit-level packing for the team message (at most 128 bytes a packet, FACTS.md 4). Fields are written
// most significant bit first into a fixed buffer. Both ends are total: a write past the buffer or a
// read past the data sets a sticky failure flag instead of touching memory out of range, so the
// decoder can read a whole message and check once.

#include <cstddef>
#include <cstdint>
#include <span>

namespace splkit {

class BitWriter {
 public:
  explicit BitWriter(std::span<std::uint8_t> buffer);
  // The low `bits` bits of value (bits 0..32). A value that does not fit is a caller error: it fails.
  void write(std::uint32_t value, int bits);
  void writeBool(bool b) { write(b ? 1u : 0u, 1); }
  // Pads with zero bits to the next byte.
  void align();
  std::size_t bitsWritten() const { return bits_; }
  std::size_t bytesWritten() const { return (bits_ + 7) / 8; }
  std::size_t bitsLeft() const { return capacity_ - bits_; }
  bool failed() const { return failed_; }

 private:
  std::span<std::uint8_t> buffer_;
  std::size_t capacity_;
  std::size_t bits_ = 0;
  bool failed_ = false;
};

class BitReader {
 public:
  explicit BitReader(std::span<const std::uint8_t> data);
  std::uint32_t read(int bits);  // 0 once failed
  bool readBool() { return read(1) != 0; }
  void align();
  std::size_t bitsRead() const { return bits_; }
  std::size_t bitsLeft() const { return failed_ ? 0 : capacity_ - bits_; }
  bool failed() const { return failed_; }
  // For range checks in the decoder: marks the stream as failed.
  void fail() { failed_ = true; }

 private:
  std::span<const std::uint8_t> data_;
  std::size_t capacity_;
  std::size_t bits_ = 0;
  bool failed_ = false;
};

// Fixed-point fields: value clamped to [lo, hi] and mapped to 0 .. 2^bits - 1 (round to nearest).
// The step is (hi - lo) / (2^bits - 1); the decoder gets the grid point back exactly, so encoding a
// decoded value reproduces the same bits.
std::uint32_t quantise(double value, double lo, double hi, int bits);
double dequantise(std::uint32_t code, double lo, double hi, int bits);

// IEEE 754 binary16 (round to nearest even): costs travel as half floats, three significant digits
// (relative error at most 2^-11) in 16 bits. NaN stays NaN (a missing cost) and keeps the top ten bits of
// its payload, so halfToFloat followed by floatToHalf gives back every one of the 65536 halves; infinities
// stay.
std::uint16_t floatToHalf(float value);
float halfToFloat(std::uint16_t half);

// CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF): catches every burst of 16 bits or fewer, which
// is the corruption a radio link produces.
std::uint16_t crc16(std::span<const std::uint8_t> data);

}  // namespace splkit

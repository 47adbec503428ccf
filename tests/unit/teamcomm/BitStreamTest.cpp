#include "teamcomm/BitStream.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

namespace splkit {

TEST(BitStream, WritesMostSignificantBitFirstAndReadsBack) {
  std::array<std::uint8_t, 4> buf{};
  BitWriter w(buf);
  w.write(0b101, 3);
  w.write(0x1F, 5);
  w.write(0xABC, 12);
  EXPECT_FALSE(w.failed());
  EXPECT_EQ(w.bitsWritten(), 20u);
  EXPECT_EQ(w.bytesWritten(), 3u);
  // 101 11111 | 1010 1011 | 1100 0000
  EXPECT_EQ(buf[0], 0b10111111);
  EXPECT_EQ(buf[1], 0xAB);
  EXPECT_EQ(buf[2], 0xC0);
  BitReader r(buf);
  EXPECT_EQ(r.read(3), 0b101u);
  EXPECT_EQ(r.read(5), 0x1Fu);
  EXPECT_EQ(r.read(12), 0xABCu);
  EXPECT_FALSE(r.failed());
}

TEST(BitStream, OverflowAndOverreadFailWithoutTouchingMemory) {
  std::array<std::uint8_t, 3> buf{0xEE, 0xEE, 0xEE};
  BitWriter w(std::span<std::uint8_t>(buf.data(), 2));
  w.write(0xFFFF, 16);
  EXPECT_FALSE(w.failed());
  w.write(1, 1);
  EXPECT_TRUE(w.failed());
  EXPECT_EQ(buf[2], 0xEE);  // beyond the span: untouched
  BitWriter tooWide(buf);
  tooWide.write(4, 2);  // 4 does not fit in 2 bits
  EXPECT_TRUE(tooWide.failed());

  BitReader r(std::span<const std::uint8_t>(buf.data(), 1));
  EXPECT_EQ(r.read(8), 0x00u);  // tooWide zeroed its buffer first
  EXPECT_EQ(r.read(1), 0u);
  EXPECT_TRUE(r.failed());
  EXPECT_EQ(r.read(4), 0u);  // sticky
}

TEST(BitStream, QuantisationRoundsToTheGridAndClamps) {
  EXPECT_EQ(quantise(-7.0, -6.0, 6.0, 12), 0u);
  EXPECT_EQ(quantise(9.0, -6.0, 6.0, 12), 4095u);
  EXPECT_EQ(quantise(std::nan(""), -6.0, 6.0, 12), 0u);
  const double step = 12.0 / 4095.0;
  for (double v : {-5.9, -1.234, 0.0, 0.0013, 3.3, 5.999}) {
    const double back = dequantise(quantise(v, -6.0, 6.0, 12), -6.0, 6.0, 12);
    EXPECT_LE(std::abs(back - v), step / 2 + 1e-12) << v;
    EXPECT_EQ(quantise(back, -6.0, 6.0, 12), quantise(v, -6.0, 6.0, 12)) << "grid points are fixed points";
  }
}

TEST(BitStream, HalfFloatsKeepThreeDigitsAndTheSpecialValues) {
  EXPECT_EQ(floatToHalf(1.0f), 0x3C00);
  EXPECT_EQ(floatToHalf(-2.0f), 0xC000);
  EXPECT_EQ(floatToHalf(65504.0f), 0x7BFF);
  EXPECT_EQ(floatToHalf(70000.0f), 0x7C00);  // beyond the range: infinity
  EXPECT_EQ(floatToHalf(0.0f), 0x0000);
  EXPECT_EQ(floatToHalf(std::ldexp(1.0f, -24)), 0x0001);  // the smallest subnormal
  EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(std::numeric_limits<float>::quiet_NaN()))));
  EXPECT_TRUE(std::isinf(halfToFloat(floatToHalf(std::numeric_limits<float>::infinity()))));
  // Round to nearest even at the tie: 1 + 2^-11 lies halfway between 1 and 1 + 2^-10.
  EXPECT_EQ(floatToHalf(1.0f + std::ldexp(1.0f, -11)), 0x3C00);
  EXPECT_EQ(floatToHalf(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3C02);
  for (float v : {0.001f, 0.37f, 1.5f, 3.0f, 7.25f, 123.456f, 5000.0f, 0.7f}) {
    const float back = halfToFloat(floatToHalf(v));
    EXPECT_LE(std::abs(back - v) / v, std::ldexp(1.0f, -11)) << v;
  }
  // Every half that is a number survives the round trip exactly.
  for (std::uint32_t h = 0; h < 0x10000; ++h) {
    const float f = halfToFloat(static_cast<std::uint16_t>(h));
    if (std::isnan(f)) continue;
    ASSERT_EQ(floatToHalf(f), h) << std::hex << h;
  }
}

TEST(BitStream, Crc16MatchesTheStandardCheckValue) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(text), 0x29B1);  // CRC-16/CCITT-FALSE of "123456789"
}

}  // namespace splkit

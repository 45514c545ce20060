// Bit timing of the simulated CAN bus: exact stuffed lengths against an independent Python
// oracle (scripts/can_bit_timing_oracle.py), CRC-15/CAN against its catalogue check value,
// the worst-case bound against Davis et al. (2007), and hand-derived frames.
#include <gtest/gtest.h>

#include <cstdint>

#include "host_sim/bus/can_bit_timing.hpp"

namespace adcs::sim {
namespace {

struct Vector {
  std::uint32_t id;
  std::uint8_t dlc;
  std::uint8_t data[8];
  std::size_t unstuffed, stuff, total;
  std::uint16_t crc;
};
const Vector kVectors[] = {
#include "frame_bits_vectors.inc"
};

TEST(CanBitTiming, Crc15MatchesCatalogueCheckValue) {
  // CRC-15/CAN (reveng catalogue: poly 0x4599, init 0, no reflection, xorout 0):
  // check value over ASCII "123456789" is 0x059E.
  const char* s = "123456789";
  std::uint8_t bits[72];
  for (int i = 0; i < 9; ++i) {
    for (int b = 0; b < 8; ++b) {
      bits[i * 8 + b] = static_cast<std::uint8_t>((s[i] >> (7 - b)) & 1);
    }
  }
  EXPECT_EQ(can_crc15(bits, 72), 0x059Eu);
}

TEST(CanBitTiming, ExactLengthsMatchOracle) {
  for (const Vector& v : kVectors) {
    hal::CanFrame f;
    f.id = v.id;
    f.dlc = v.dlc;
    for (int i = 0; i < 8; ++i) {
      f.data[i] = v.data[i];
    }
    const CanFrameBits b = can_frame_bits(f);
    EXPECT_EQ(b.unstuffed, v.unstuffed) << std::hex << v.id;
    EXPECT_EQ(b.unstuffed, 67u + 8u * v.dlc);
    EXPECT_EQ(b.stuff_bits, v.stuff) << std::hex << v.id;
    EXPECT_EQ(b.total, v.total) << std::hex << v.id;
    EXPECT_EQ(b.crc15, v.crc) << std::hex << v.id;
    EXPECT_LE(b.total, can_frame_bits_worst(v.dlc));
  }
}

TEST(CanBitTiming, WorstCaseIsDavisBound) {
  // Davis, Burns, Bril, Lukkien (2007), Real-Time Systems 35(3): extended frames take at
  // most 54 + 8n + floor((54 + 8n - 1) / 4) + 13 bits: 80 for n = 0, 160 for n = 8.
  EXPECT_EQ(can_frame_bits_worst(0), 80u);
  EXPECT_EQ(can_frame_bits_worst(8), 160u);
  EXPECT_EQ(can_frame_bits_worst(4), 67u + 32u + 21u);
}

TEST(CanBitTiming, StuffCountHandDerived) {
  // Five equal bits need one stuff bit; the stuff bit starts the next run, so ten zeros
  // need two and 0000011111 needs two (after the zeros, then after 1 + 1111).
  const std::uint8_t zeros[10] = {};
  EXPECT_EQ(can_stuff_count(zeros, 4), 0u);
  EXPECT_EQ(can_stuff_count(zeros, 5), 1u);
  EXPECT_EQ(can_stuff_count(zeros, 10), 2u);
  const std::uint8_t mixed[10] = {0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
  // 00000 [1] 11111 -> the stuff 1 plus four 1s make five: second stuff bit after bit 8.
  EXPECT_EQ(can_stuff_count(mixed, 10), 2u);
  const std::uint8_t alt[10] = {0, 1, 0, 1, 0, 1, 0, 1, 0, 1};
  EXPECT_EQ(can_stuff_count(alt, 10), 0u);
}

TEST(CanBitTiming, DlcAboveEightSendsEightBytes) {
  hal::CanFrame f;
  f.id = 0x123456;
  f.dlc = 12;
  const CanFrameBits b = can_frame_bits(f);
  EXPECT_EQ(b.unstuffed, 67u + 64u);
}

}  // namespace
}  // namespace adcs::sim

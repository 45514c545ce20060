#include "host_sim/bus/can_bit_timing.hpp"

namespace adcs::sim {
namespace {

constexpr std::size_t kMaxStuffable = kCanExtStuffableBase + 64u;

void put(std::uint8_t* bits, std::size_t& n, std::uint32_t value, int width) {
  for (int b = width - 1; b >= 0; --b) {
    bits[n++] = static_cast<std::uint8_t>((value >> b) & 1u);
  }
}

}  // namespace

std::uint16_t can_crc15(const std::uint8_t* bits, std::size_t n) {
  std::uint16_t crc = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned next = (bits[i] ^ (crc >> 14)) & 1u;
    crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFFu);
    if (next != 0u) {
      crc ^= 0x4599u;
    }
  }
  return crc;
}

std::size_t can_stuff_count(const std::uint8_t* bits, std::size_t n) {
  std::size_t stuffed = 0;
  std::size_t run = 0;
  std::uint8_t last = 2;
  for (std::size_t i = 0; i < n; ++i) {
    if (bits[i] == last) {
      ++run;
    } else {
      last = bits[i];
      run = 1;
    }
    if (run == 5u) {
      ++stuffed;  // the inserted opposite bit begins a new run of length 1
      last = static_cast<std::uint8_t>(last ^ 1u);
      run = 1;
    }
  }
  return stuffed;
}

CanFrameBits can_frame_bits(const hal::CanFrame& f) {
  std::uint8_t bits[kMaxStuffable];
  std::size_t n = 0;
  const std::size_t bytes = f.dlc > 8u ? 8u : f.dlc;
  put(bits, n, 0u, 1);                          // SOF (dominant)
  put(bits, n, (f.id >> 18) & 0x7FFu, 11);      // base identifier
  put(bits, n, 1u, 1);                          // SRR (recessive)
  put(bits, n, 1u, 1);                          // IDE (recessive: extended)
  put(bits, n, f.id & 0x3FFFFu, 18);            // identifier extension
  put(bits, n, 0u, 1);                          // RTR (dominant: data frame)
  put(bits, n, 0u, 2);                          // r1, r0
  put(bits, n, f.dlc & 0x0Fu, 4);               // DLC as sent
  for (std::size_t i = 0; i < bytes; ++i) {
    put(bits, n, f.data[i], 8);
  }
  CanFrameBits r;
  r.crc15 = can_crc15(bits, n);
  put(bits, n, r.crc15, 15);
  r.unstuffed = n + kCanTrailerBits;
  r.stuff_bits = can_stuff_count(bits, n);
  r.total = r.unstuffed + r.stuff_bits;
  return r;
}

}  // namespace adcs::sim

// Bit-level length of a CAN 2.0B extended data frame (ISO 11898-1:2015 §10.4), for the
// simulated bus's timing. Field order on the wire:
//   SOF 1 | base id 11 | SRR 1 (recessive) | IDE 1 (recessive) | ext id 18 | RTR 1 (dominant)
//   | r1 1 | r0 1 | DLC 4 | data 8*n | CRC 15            <- bit stuffing applies here
//   | CRC delimiter 1 | ACK slot 1 | ACK delimiter 1 | EOF 7 | intermission (IFS) 3
// Unstuffed: 54 + 8n stuffable bits + 13 = 67 + 8n bits including the 3-bit intermission.
// Stuffing (§10.5): after 5 consecutive equal bits the transmitter inserts one bit of the
// opposite value; the stuff bit starts the next run. CRC-15 (§10.4.2.6): generator
// x^15+x^14+x^10+x^8+x^7+x^4+x^3+1 (0x4599), initial value 0, over SOF..data unstuffed.
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/can.hpp"

namespace adcs::sim {

inline constexpr std::size_t kCanExtStuffableBase = 54;  //!< SOF..CRC bits without data
inline constexpr std::size_t kCanTrailerBits = 13;       //!< delimiters, ACK, EOF, IFS
inline constexpr std::size_t kCanIfsBits = 3;

struct CanFrameBits {
  std::size_t unstuffed = 0;    //!< [bit] 67 + 8*dlc
  std::size_t stuff_bits = 0;   //!< [bit] inserted stuff bits (SOF..CRC)
  std::size_t total = 0;        //!< [bit] unstuffed + stuff_bits, including intermission
  std::uint16_t crc15 = 0;      //!< frame CRC (low 15 bits)
};

/// CRC-15/CAN over the first n bits of bits[] (one bit per byte, 0 or 1, MSB first order).
std::uint16_t can_crc15(const std::uint8_t* bits, std::size_t n);

/// Exact bit count of frame f (dlc 0..8; dlc > 8 is clamped to 8 bytes as a classic CAN
/// controller transmits 8 data bytes for DLC 9..15).
CanFrameBits can_frame_bits(const hal::CanFrame& f);

/// Upper bound over all ids and payloads: 67 + 8n + floor((54 + 8n - 1) / 4).
constexpr std::size_t can_frame_bits_worst(std::size_t dlc) {
  const std::size_t n = dlc > 8u ? 8u : dlc;
  return kCanExtStuffableBase + 8u * n + kCanTrailerBits +
         (kCanExtStuffableBase + 8u * n - 1u) / 4u;
}

/// Stuff bits the transmitter inserts into a bit sequence (one bit per byte).
std::size_t can_stuff_count(const std::uint8_t* bits, std::size_t n);

}  // namespace adcs::sim

// The 16-byte datagram that carries one CAN frame on the udp:PORT loopback bus
// (docs/VCAN.md, "Wire format"):
//   [0..3]  u32 LE  identifier bits 0..28, bit 31 = extended-frame flag (always 1, as
//                   SocketCAN's CAN_EFF_FLAG), bits 29..30 reserved (0)
//   [4]     u8      dlc 0..8
//   [5]     u8      format version (1)
//   [6..7]  u16 LE  sender's frame sequence number (wraps; for monitors and loss checks)
//   [8..15] data[8], bytes at index >= dlc are 0
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"
#include "hal/can.hpp"

namespace adcs::hal {

constexpr std::size_t kUdpWireFrameSize = 16;
constexpr std::uint32_t kUdpWireEffFlag = 0x80000000u;
constexpr std::uint8_t kUdpWireVersion = 1;

/// InvalidArgument if id needs more than 29 bits or dlc > 8.
[[nodiscard]] Status encode_udp_wire(const CanFrame& frame, std::uint16_t seq,
                                     std::uint8_t (&out)[kUdpWireFrameSize]);

/// InvalidArgument for a wrong length, Unsupported for another version, a missing
/// extended flag or reserved bits set, OutOfRange for dlc > 8. `frame` untouched on failure.
[[nodiscard]] Status decode_udp_wire(const std::uint8_t* buf, std::size_t len, CanFrame& frame,
                                     std::uint16_t& seq);

}  // namespace adcs::hal

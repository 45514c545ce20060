#include "hal/host/can/udp_bus_wire.hpp"

#include <cstring>

namespace adcs::hal {
namespace {
constexpr std::uint32_t kIdMask = 0x1FFFFFFFu;
constexpr std::uint32_t kReservedBits = 0x60000000u;
}  // namespace

Status encode_udp_wire(const CanFrame& frame, std::uint16_t seq,
                       std::uint8_t (&out)[kUdpWireFrameSize]) {
  if (frame.id > kIdMask || frame.dlc > 8) return Status::InvalidArgument;
  const std::uint32_t word = frame.id | kUdpWireEffFlag;
  for (int i = 0; i < 4; ++i) out[i] = static_cast<std::uint8_t>(word >> (8 * i));
  out[4] = frame.dlc;
  out[5] = kUdpWireVersion;
  out[6] = static_cast<std::uint8_t>(seq & 0xFFu);
  out[7] = static_cast<std::uint8_t>(seq >> 8);
  std::memset(out + 8, 0, 8);
  std::memcpy(out + 8, frame.data, frame.dlc);
  return Status::Ok;
}

Status decode_udp_wire(const std::uint8_t* buf, std::size_t len, CanFrame& frame,
                       std::uint16_t& seq) {
  if (buf == nullptr || len != kUdpWireFrameSize) return Status::InvalidArgument;
  std::uint32_t word = 0;
  for (int i = 0; i < 4; ++i) word |= static_cast<std::uint32_t>(buf[i]) << (8 * i);
  if (buf[5] != kUdpWireVersion || (word & kUdpWireEffFlag) == 0u ||
      (word & kReservedBits) != 0u) {
    return Status::Unsupported;
  }
  if (buf[4] > 8) return Status::OutOfRange;
  frame = CanFrame{};
  frame.id = word & kIdMask;
  frame.dlc = buf[4];
  std::memcpy(frame.data, buf + 8, frame.dlc);
  seq = static_cast<std::uint16_t>(buf[6] | (buf[7] << 8));
  return Status::Ok;
}

}  // namespace adcs::hal

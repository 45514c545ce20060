// CFP v1 / CFP2 fragmentation (transmit side). Frame-by-frame layout in cfp.hpp.
#include <cstring>

#include "can_protocol/byte_order.hpp"
#include "can_protocol/cfp.hpp"
#include "can_protocol/csp_header.hpp"

namespace adcs::csp {
namespace {

std::uint8_t min_u8(std::size_t a, std::size_t b) {
  return static_cast<std::uint8_t>(a < b ? a : b);
}

}  // namespace

namespace cfp1 {

Status encode(const Packet& p, std::uint8_t next_hop, std::uint16_t ident_in,
              hal::CanFrame* out, std::size_t capacity, std::size_t& count) {
  count = 0;
  if (p.length > kMtu || out == nullptr || next_hop > kHostMask) {
    return Status::InvalidArgument;
  }
  const std::size_t frames = frame_count(p.length);
  if (frames > capacity) {
    return Status::NoResource;
  }
  const Result<std::uint32_t> hdr = pack_v1(p.id);
  if (!hdr.ok()) {
    return hdr.status();
  }
  const std::uint32_t src_addr = p.id.src;
  hal::CanFrame& first = out[0];
  first = hal::CanFrame{};
  first.id = make_id(src_addr, next_hop, 0u, static_cast<std::uint32_t>(frames - 1u), ident_in);
  store_be32(first.data, hdr.value());
  store_be16(first.data + 4, p.length);
  std::size_t sent = min_u8(p.length, 8u - kBeginOverhead);
  std::memcpy(first.data + kBeginOverhead, p.data, sent);
  first.dlc = static_cast<std::uint8_t>(kBeginOverhead + sent);
  for (std::size_t k = 1; k < frames; ++k) {  // bounded by kMaxFramesPerPacket
    hal::CanFrame& f = out[k];
    f = hal::CanFrame{};
    f.dlc = min_u8(p.length - sent, 8u);
    f.id = make_id(src_addr, next_hop, kTypeMore, static_cast<std::uint32_t>(frames - 1u - k),
                   ident_in);
    std::memcpy(f.data, p.data + sent, f.dlc);
    sent += f.dlc;
  }
  count = frames;
  return Status::Ok;
}

}  // namespace cfp1

namespace cfp2 {

Status encode(const Packet& p, std::uint16_t sender_addr, std::uint8_t sender_count,
              hal::CanFrame* out, std::size_t capacity, std::size_t& count) {
  count = 0;
  if (p.length > kMtu || out == nullptr) {
    return Status::InvalidArgument;
  }
  const std::size_t frames = frame_count(p.length);
  if (frames > capacity) {
    return Status::NoResource;
  }
  const Result<std::uint64_t> hdr = pack_v2(p.id);
  if (!hdr.ok()) {
    return hdr.status();
  }
  hal::CanFrame& first = out[0];
  first = hal::CanFrame{};
  first.id = make_id(p.id.prio, p.id.dst, sender_addr, sender_count, 0u, true, frames == 1u);
  store_be32(first.data, static_cast<std::uint32_t>(hdr.value()));  // src|dport|sport|flags
  std::size_t sent = min_u8(p.length, 8u - kBeginOverhead);
  std::memcpy(first.data + kBeginOverhead, p.data, sent);
  first.dlc = static_cast<std::uint8_t>(kBeginOverhead + sent);
  for (std::size_t k = 1; k < frames; ++k) {  // bounded by kMaxFramesPerPacket
    hal::CanFrame& f = out[k];
    f = hal::CanFrame{};
    f.dlc = min_u8(p.length - sent, 8u);
    f.id = make_id(p.id.prio, p.id.dst, sender_addr, sender_count,
                   static_cast<std::uint32_t>(k), false, k + 1u == frames);
    std::memcpy(f.data, p.data + sent, f.dlc);
    sent += f.dlc;
  }
  count = frames;
  return Status::Ok;
}

}  // namespace cfp2
}  // namespace adcs::csp

// CAN Fragmentation Protocol: CSP packets over 29-bit CAN frames, byte-compatible with
// libcsp src/interfaces/csp_if_can.c and include/csp/interfaces/csp_if_can.h.
//
// CFP v1 (CSP 1.x), CAN identifier (no priority bits: CSP 1.x priority travels only in the
// CSP header inside the first frame):
//   bit 28..24 src (5) | 23..19 dst (5, next hop) | 18 type (0 BEGIN, 1 MORE)
//   | 17..10 remain (8, frames still to come after this one) | 9..0 identifier (10)
//   BEGIN data: [0..3] CSP v1 header (BE32), [4..5] payload length (BE16), [6..7] payload.
//   MORE data : next 8 payload bytes (the last frame carries the remainder).
//
// CFP2 (CSP 2.x), CAN identifier:
//   bit 28..27 prio (2) | 26..13 dst (14) | 12..7 sender (6, transmitting interface's own
//   address) | 6..5 sender counter (2) | 4..2 fragment counter (3) | 1 BEGIN | 0 END
//   BEGIN data: [0..3] low 32 bits of the CSP v2 header, BE (src 14 | dport 6 | sport 6 |
//   flags 6), [4..7] first payload bytes. The high 16 header bits (prio, dst) ARE bits
//   28..13 of the CAN id. No length field: END marks the last fragment.
//   Fragments: counter 1,2,..,7,0,1,.. (mod 8), 8 payload bytes each, last one the rest.
//   libcsp 2.0 masked the sender with 0x1F (5 bits); later releases use 0x3F. We use 0x3F.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/csp_types.hpp"
#include "common/core/status.hpp"
#include "hal/can.hpp"

namespace adcs::csp {

/// Frames needed for the largest packet: 1 + ceil((256 - 2) / 8) = 33 (v1), 1 + 32 (v2).
inline constexpr std::size_t kMaxFramesPerPacket = 33;

namespace cfp1 {
inline constexpr std::uint32_t kSrcShift = 24, kDstShift = 19, kTypeShift = 18,
                               kRemainShift = 10, kIdentShift = 0;
inline constexpr std::uint32_t kHostMask = 0x1Fu, kRemainMask = 0xFFu, kIdentMask = 0x3FFu;
inline constexpr std::uint32_t kTypeMore = 1u;
/// Bits that tell packets apart on the bus (libcsp CFP_ID_CONN_MASK): src, dst, identifier.
inline constexpr std::uint32_t kConnMask =
    (kHostMask << kSrcShift) | (kHostMask << kDstShift) | (kIdentMask << kIdentShift);
inline constexpr std::size_t kBeginOverhead = 6;  //!< 4 header + 2 length bytes

constexpr std::uint32_t make_id(std::uint32_t src, std::uint32_t dst, std::uint32_t type,
                                std::uint32_t remain, std::uint32_t ident) {
  return ((src & kHostMask) << kSrcShift) | ((dst & kHostMask) << kDstShift) |
         ((type & 1u) << kTypeShift) | ((remain & kRemainMask) << kRemainShift) |
         (ident & kIdentMask);
}
constexpr std::uint32_t src(std::uint32_t id) { return (id >> kSrcShift) & kHostMask; }
constexpr std::uint32_t dst(std::uint32_t id) { return (id >> kDstShift) & kHostMask; }
constexpr std::uint32_t type(std::uint32_t id) { return (id >> kTypeShift) & 1u; }
constexpr std::uint32_t remain(std::uint32_t id) { return (id >> kRemainShift) & kRemainMask; }
constexpr std::uint32_t ident(std::uint32_t id) { return id & kIdentMask; }
/// Frames a packet of n payload bytes occupies (the BEGIN remain field is this minus 1).
constexpr std::size_t frame_count(std::size_t n) { return (n + kBeginOverhead - 1u) / 8u + 1u; }

/// Fragment p into out[0..count). next_hop goes into the CAN dst field (libcsp: the route's
/// via address, else the packet's dst); ident is the 10-bit packet identifier.
[[nodiscard]] Status encode(const Packet& p, std::uint8_t next_hop, std::uint16_t ident,
                            hal::CanFrame* out, std::size_t capacity, std::size_t& count);
}  // namespace cfp1

namespace cfp2 {
inline constexpr std::uint32_t kPrioShift = 27, kDstShift = 13, kSenderShift = 7,
                               kScShift = 5, kFcShift = 2, kBeginShift = 1, kEndShift = 0;
inline constexpr std::uint32_t kPrioMask = 0x3u, kDstMask = 0x3FFFu, kScMask = 0x3u,
                               kFcMask = 0x7u;
/// Sender field mask. libcsp v2.0 used 0x1F here (a bug: the field is 6 bits wide).
inline constexpr std::uint32_t kSenderMask = 0x3Fu;
inline constexpr std::uint32_t kSenderMaskV20 = 0x1Fu;
/// Bits that tell packets apart (libcsp CFP2_ID_CONN_MASK): prio, dst, sender, counter.
inline constexpr std::uint32_t kConnMask = (kDstMask << kDstShift) |
                                           (kSenderMask << kSenderShift) |
                                           (kPrioMask << kPrioShift) | (kScMask << kScShift);
inline constexpr std::size_t kBeginOverhead = 4;  //!< low 32 header bits in the data field

constexpr std::uint32_t make_id(std::uint32_t prio, std::uint32_t dst, std::uint32_t sender,
                                std::uint32_t sc, std::uint32_t fc, bool begin, bool end) {
  return ((prio & kPrioMask) << kPrioShift) | ((dst & kDstMask) << kDstShift) |
         ((sender & kSenderMask) << kSenderShift) | ((sc & kScMask) << kScShift) |
         ((fc & kFcMask) << kFcShift) | ((begin ? 1u : 0u) << kBeginShift) |
         ((end ? 1u : 0u) << kEndShift);
}
constexpr std::uint32_t prio(std::uint32_t id) { return (id >> kPrioShift) & kPrioMask; }
constexpr std::uint32_t dst(std::uint32_t id) { return (id >> kDstShift) & kDstMask; }
constexpr std::uint32_t sender(std::uint32_t id) { return (id >> kSenderShift) & kSenderMask; }
constexpr std::uint32_t sc(std::uint32_t id) { return (id >> kScShift) & kScMask; }
constexpr std::uint32_t fc(std::uint32_t id) { return (id >> kFcShift) & kFcMask; }
constexpr bool begin(std::uint32_t id) { return ((id >> kBeginShift) & 1u) != 0u; }
constexpr bool end(std::uint32_t id) { return (id & 1u) != 0u; }
constexpr std::size_t frame_count(std::size_t n) {
  return n <= 4u ? 1u : 1u + (n - 4u + 7u) / 8u;
}

/// Fragment p. sender is the transmitting interface's own address (only its low 6 bits go
/// on the wire); sender_count is the per-interface packet counter (low 2 bits used).
[[nodiscard]] Status encode(const Packet& p, std::uint16_t sender, std::uint8_t sender_count,
                            hal::CanFrame* out, std::size_t capacity, std::size_t& count);
}  // namespace cfp2

}  // namespace adcs::csp

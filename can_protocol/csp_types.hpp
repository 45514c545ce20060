// CSP (CubeSat Space Protocol) packet and header types, byte-compatible with libcsp.
// Layouts, port numbers, flags and magic words: libcsp include/csp/csp_types.h, src/csp_id.c
// (see docs/CSP.md for the bit layouts and where each fact comes from).
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::csp {

/// Largest CSP payload carried over CAN (libcsp's default buffer data size, 256 bytes).
/// CRC32/HMAC trailers count against it, as in libcsp (csp_crc32_append checks length + 4).
inline constexpr std::size_t kMtu = 256;

/// Wire version: CSP 1.x (32-bit header, CFP v1 on CAN) or CSP 2.x (48-bit header, CFP2).
enum class Version : std::uint8_t { V1 = 1, V2 = 2 };

/// Priorities (libcsp csp_prio_t).
enum class Prio : std::uint8_t { Critical = 0, High = 1, Norm = 2, Low = 3 };

/// Header flags (libcsp CSP_F*). v1 carries 8 flag bits, v2 only the low 6.
namespace flags {
inline constexpr std::uint8_t kRes1 = 0x80;
inline constexpr std::uint8_t kRes2 = 0x40;
inline constexpr std::uint8_t kRes3 = 0x20;
inline constexpr std::uint8_t kFrag = 0x10;
inline constexpr std::uint8_t kHmac = 0x08;
inline constexpr std::uint8_t kXtea = 0x04;  //!< CSP 1.x only; refused by this implementation
inline constexpr std::uint8_t kRdp = 0x02;
inline constexpr std::uint8_t kCrc32 = 0x01;
}  // namespace flags

/// Standard service ports (libcsp enum csp_service_port_t).
namespace port {
inline constexpr std::uint8_t kCmp = 0;
inline constexpr std::uint8_t kPing = 1;
inline constexpr std::uint8_t kPs = 2;
inline constexpr std::uint8_t kMemfree = 3;
inline constexpr std::uint8_t kReboot = 4;
inline constexpr std::uint8_t kBufFree = 5;
inline constexpr std::uint8_t kUptime = 6;
inline constexpr std::uint8_t kMax = 63;  //!< ports are 6 bits in v1 and v2
}  // namespace port

/// Magic words of the reboot service (libcsp CSP_REBOOT_MAGIC / CSP_REBOOT_SHUTDOWN_MAGIC),
/// sent big-endian as the first 4 payload bytes on port 4.
inline constexpr std::uint32_t kRebootMagic = 0x80078007u;
inline constexpr std::uint32_t kShutdownMagic = 0xD1E5529Au;

/// Largest node address per version (5-bit / 14-bit); the all-ones address is broadcast.
constexpr std::uint16_t max_address(Version v) { return v == Version::V1 ? 0x1Fu : 0x3FFFu; }
/// Flag bits that exist in the header of a version.
constexpr std::uint8_t flag_mask(Version v) { return v == Version::V1 ? 0xFFu : 0x3Fu; }
/// Header size in bytes when serialised (4 for v1, 6 for v2).
constexpr std::size_t header_size(Version v) { return v == Version::V1 ? 4u : 6u; }

/// Decoded CSP header (libcsp csp_id_t).
struct CspId {
  std::uint8_t prio = static_cast<std::uint8_t>(Prio::Norm);  //!< 0..3
  std::uint16_t src = 0;    //!< source address
  std::uint16_t dst = 0;    //!< destination address
  std::uint8_t dport = 0;   //!< destination port 0..63
  std::uint8_t sport = 0;   //!< source port 0..63
  std::uint8_t flags = 0;   //!< CSP_F* bits
};

/// CSP packet with a fixed payload buffer (no heap).
struct Packet {
  CspId id{};
  std::uint16_t length = 0;  //!< [bytes] valid bytes in data, 0..kMtu
  std::uint8_t data[kMtu]{};
};

}  // namespace adcs::csp

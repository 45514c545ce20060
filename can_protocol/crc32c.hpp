// CRC-32C (Castagnoli), the checksum of libcsp src/csp_crc32.c: reflected polynomial
// 0x82F63B78, initial value 0xFFFFFFFF, final XOR 0xFFFFFFFF (RFC 3720 B.4).
// libcsp appends the result BIG-endian (htobe32), unlike iSCSI which sends it little-endian.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/csp_types.hpp"
#include "common/core/status.hpp"

namespace adcs::csp {

class Crc32c {
 public:
  void update(const std::uint8_t* data, std::size_t n);
  std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32c(const std::uint8_t* data, std::size_t n);

/// Append the CRC of the payload (libcsp default: header not covered), big-endian.
/// NoResource if the packet has no room for 4 more bytes.
[[nodiscard]] Status crc32_append(Packet& p);
/// Check and strip the trailing CRC. Like libcsp csp_crc32_verify it accepts a CRC over
/// header+payload (CSP 2.1 style, header serialised in version v) or over the payload only.
/// Crc on mismatch, InvalidArgument if shorter than 4 bytes.
[[nodiscard]] Status crc32_verify(Packet& p, Version v);

}  // namespace adcs::csp

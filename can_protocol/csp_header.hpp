// CSP header serialisation, bit-identical to libcsp src/csp_id.c.
//
// v1, 32 bits, sent big-endian (4 bytes):
//   bit 31..30 prio | 29..25 src | 24..20 dst | 19..14 dport | 13..8 sport | 7..0 flags
// v2, 48 bits, sent big-endian (6 bytes):
//   bit 47..46 prio | 45..32 dst | 31..18 src | 17..12 dport | 11..6 sport | 5..0 flags
// Note the order of src and dst differs between the versions.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/csp_types.hpp"
#include "common/core/status.hpp"

namespace adcs::csp {

/// Fields fit the version's widths (prio <= 3, addresses, ports <= 63, flags).
[[nodiscard]] bool header_fits(const CspId& id, Version v);

/// 32-bit v1 word / 48-bit v2 word (in the low bits of the result) of a header.
/// Out-of-width fields: InvalidArgument (nothing is silently masked).
[[nodiscard]] Result<std::uint32_t> pack_v1(const CspId& id);
[[nodiscard]] Result<std::uint64_t> pack_v2(const CspId& id);
CspId unpack_v1(std::uint32_t word);
CspId unpack_v2(std::uint64_t word);

/// Write header_size(v) bytes (big-endian) to out.
[[nodiscard]] Status write_header(const CspId& id, Version v, std::uint8_t* out);
/// Parse header_size(v) bytes (big-endian).
CspId read_header(const std::uint8_t* in, Version v);

}  // namespace adcs::csp

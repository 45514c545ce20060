// CSP packet trailers by header flag, in libcsp's order (src/csp_io.c, src/csp_route.c):
// transmit: HMAC tag appended first, then CRC32 over payload+tag; receive: CRC32 checked
// first, then HMAC. Neither covers the header by default (libcsp: "backwards compatibility
// with csp1.x"). XTEA (v1 flag 0x04) and RDP (0x02) are not implemented: such packets are
// refused rather than passed on unauthenticated or unordered.
#pragma once
#include "can_protocol/counters.hpp"
#include "can_protocol/csp_types.hpp"
#include "can_protocol/hmac.hpp"
#include "common/core/status.hpp"

namespace adcs::csp {

struct SecurityConfig {
  const HmacKey* key = nullptr;      //!< nullptr: HMAC packets cannot be sent or accepted
  bool hmac_include_header = false;  //!< libcsp router default: false
};

/// Add the trailers the flags ask for. Unsupported for XTEA/RDP or HMAC without a key.
[[nodiscard]] Status apply_trailers(Packet& p, Version v, const SecurityConfig& sec);
/// Check and strip the trailers; failures are counted (crc_errors / hmac_errors).
[[nodiscard]] Status check_trailers(Packet& p, Version v, const SecurityConfig& sec,
                                    IfCounters& c);

}  // namespace adcs::csp

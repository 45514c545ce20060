// HMAC-SHA1 (RFC 2104) and libcsp's packet authentication (src/crypto/csp_hmac.c):
// - key: csp_hmac_set_key(passphrase) stores the first 16 bytes of SHA1(passphrase);
//   the HMAC is then keyed with those 16 bytes (before any set_key: 16 zero bytes).
// - tag: the first 4 bytes of HMAC-SHA1(key, payload), appended after the payload.
//   libcsp's router uses include_header = false ("backwards compatibility with csp1.x");
//   include_header = true covers the serialised header followed by the payload.
#pragma once
#include <cstddef>
#include <cstdint>

#include "can_protocol/csp_types.hpp"
#include "can_protocol/sha1.hpp"
#include "common/core/status.hpp"

namespace adcs::csp {

inline constexpr std::size_t kHmacTagSize = 4;
inline constexpr std::size_t kHmacKeySize = 16;

struct HmacKey {
  std::uint8_t bytes[kHmacKeySize]{};  //!< all zero = libcsp's key before csp_hmac_set_key
};

/// Full 20-byte HMAC-SHA1 of the concatenation a || b (b may be empty).
void hmac_sha1(const std::uint8_t* key, std::size_t key_len, const std::uint8_t* a,
               std::size_t a_len, const std::uint8_t* b, std::size_t b_len,
               std::uint8_t out[kSha1DigestSize]);

/// libcsp csp_hmac_set_key: SHA1 of the passphrase, truncated to 16 bytes.
HmacKey hmac_key_from_passphrase(const std::uint8_t* passphrase, std::size_t n);

/// Append the 4-byte tag. NoResource if no room. v selects the header serialisation.
[[nodiscard]] Status hmac_append(Packet& p, const HmacKey& key, bool include_header,
                                 Version v);
/// Check and strip the tag; Crc on mismatch (length untouched), InvalidArgument if short.
[[nodiscard]] Status hmac_verify(Packet& p, const HmacKey& key, bool include_header,
                                 Version v);

}  // namespace adcs::csp

// SHA-1 (FIPS 180-4), only as the hash inside libcsp's HMAC (src/crypto/csp_sha1.c).
// Not for anything needing collision resistance.
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::csp {

inline constexpr std::size_t kSha1BlockSize = 64;
inline constexpr std::size_t kSha1DigestSize = 20;

class Sha1 {
 public:
  Sha1() { reset(); }
  void reset();
  void update(const std::uint8_t* data, std::size_t n);
  /// Writes 20 bytes; the object must be reset() before reuse.
  void finish(std::uint8_t out[kSha1DigestSize]);

 private:
  void block(const std::uint8_t* b);

  std::uint32_t h_[5]{};
  std::uint8_t buf_[kSha1BlockSize]{};
  std::size_t fill_ = 0;
  std::uint64_t total_ = 0;  //!< [bytes] processed so far
};

void sha1(const std::uint8_t* data, std::size_t n, std::uint8_t out[kSha1DigestSize]);

}  // namespace adcs::csp

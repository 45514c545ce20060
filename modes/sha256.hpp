// SHA-256 (FIPS 180-4 §6.2) and HMAC-SHA-256 (RFC 2104 / FIPS 198-1). Streaming, no heap,
// bounded loops; verified against the FIPS 180-4 examples and RFC 4231 (tests/unit/modes).
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::modes {

inline constexpr std::size_t kSha256Digest = 32;  //!< [byte]
inline constexpr std::size_t kSha256Block = 64;   //!< [byte]

class Sha256 {
 public:
  Sha256() { reset(); }
  void reset();
  void update(const std::uint8_t* data, std::size_t len);
  void finish(std::uint8_t out[kSha256Digest]);

 private:
  void compress(const std::uint8_t block[kSha256Block]);
  std::uint32_t h_[8]{};
  std::uint8_t buf_[kSha256Block]{};
  std::size_t buf_len_ = 0;
  std::uint64_t total_ = 0;  //!< [byte]
};

/// HMAC-SHA-256 keyed once, then used for any number of messages (inner/outer states kept).
class HmacSha256 {
 public:
  void set_key(const std::uint8_t* key, std::size_t len);
  void begin();
  void update(const std::uint8_t* data, std::size_t len) { inner_.update(data, len); }
  void finish(std::uint8_t out[kSha256Digest]);
  void wipe();  //!< forget the key material

 private:
  std::uint8_t k0_[kSha256Block]{};  //!< key padded (or hashed) to the block size
  Sha256 inner_;
};

/// One-shot HMAC-SHA-256.
void hmac_sha256(const std::uint8_t* key, std::size_t key_len, const std::uint8_t* msg,
                 std::size_t msg_len, std::uint8_t out[kSha256Digest]);

/// Constant-time comparison (time independent of where the first difference is).
bool ct_equal(const std::uint8_t* a, const std::uint8_t* b, std::size_t n);

}  // namespace adcs::modes

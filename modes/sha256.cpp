// SHA-256, FIPS 180-4 §4.1.2 (functions), §4.2.2 (constants), §5.1.1 (padding), §6.2 (hash).
#include "modes/sha256.hpp"

#include <cstring>

namespace adcs::modes {

namespace {

constexpr std::uint32_t kK[64] = {
    0x428a2f98U, 0x71374491U, 0xb5c0fbcfU, 0xe9b5dba5U, 0x3956c25bU, 0x59f111f1U, 0x923f82a4U,
    0xab1c5ed5U, 0xd807aa98U, 0x12835b01U, 0x243185beU, 0x550c7dc3U, 0x72be5d74U, 0x80deb1feU,
    0x9bdc06a7U, 0xc19bf174U, 0xe49b69c1U, 0xefbe4786U, 0x0fc19dc6U, 0x240ca1ccU, 0x2de92c6fU,
    0x4a7484aaU, 0x5cb0a9dcU, 0x76f988daU, 0x983e5152U, 0xa831c66dU, 0xb00327c8U, 0xbf597fc7U,
    0xc6e00bf3U, 0xd5a79147U, 0x06ca6351U, 0x14292967U, 0x27b70a85U, 0x2e1b2138U, 0x4d2c6dfcU,
    0x53380d13U, 0x650a7354U, 0x766a0abbU, 0x81c2c92eU, 0x92722c85U, 0xa2bfe8a1U, 0xa81a664bU,
    0xc24b8b70U, 0xc76c51a3U, 0xd192e819U, 0xd6990624U, 0xf40e3585U, 0x106aa070U, 0x19a4c116U,
    0x1e376c08U, 0x2748774cU, 0x34b0bcb5U, 0x391c0cb3U, 0x4ed8aa4aU, 0x5b9cca4fU, 0x682e6ff3U,
    0x748f82eeU, 0x78a5636fU, 0x84c87814U, 0x8cc70208U, 0x90befffaU, 0xa4506cebU, 0xbef9a3f7U,
    0xc67178f2U};

constexpr std::uint32_t rotr(std::uint32_t x, unsigned n) { return (x >> n) | (x << (32U - n)); }

}  // namespace

void Sha256::reset() {
  // FIPS 180-4 §5.3.3
  const std::uint32_t h0[8] = {0x6a09e667U, 0xbb67ae85U, 0x3c6ef372U, 0xa54ff53aU,
                               0x510e527fU, 0x9b05688cU, 0x1f83d9abU, 0x5be0cd19U};
  std::memcpy(h_, h0, sizeof h_);
  buf_len_ = 0;
  total_ = 0;
}

void Sha256::compress(const std::uint8_t block[kSha256Block]) {
  std::uint32_t w[64];
  for (std::size_t t = 0; t < 16; ++t) {
    w[t] = (static_cast<std::uint32_t>(block[4 * t]) << 24) |
           (static_cast<std::uint32_t>(block[4 * t + 1]) << 16) |
           (static_cast<std::uint32_t>(block[4 * t + 2]) << 8) | block[4 * t + 3];
  }
  for (unsigned t = 16; t < 64; ++t) {
    const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
    const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = w[t - 16] + s0 + w[t - 7] + s1;
  }
  std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
  for (unsigned t = 0; t < 64; ++t) {
    const std::uint32_t t1 = h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + kK[t] + w[t];
    const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
    h = g;
    g = f;
    f = e;
    e = d + t1;
    d = c;
    c = b;
    b = a;
    a = t1 + t2;
  }
  h_[0] += a;
  h_[1] += b;
  h_[2] += c;
  h_[3] += d;
  h_[4] += e;
  h_[5] += f;
  h_[6] += g;
  h_[7] += h;
}

void Sha256::update(const std::uint8_t* data, std::size_t len) {
  total_ += len;
  std::size_t i = 0;
  while (i < len) {
    const std::size_t take = (kSha256Block - buf_len_) < (len - i) ? (kSha256Block - buf_len_) : (len - i);
    std::memcpy(buf_ + buf_len_, data + i, take);
    buf_len_ += take;
    i += take;
    if (buf_len_ == kSha256Block) {
      compress(buf_);
      buf_len_ = 0;
    }
  }
}

void Sha256::finish(std::uint8_t out[kSha256Digest]) {
  const std::uint64_t bits = total_ * 8U;
  const std::uint8_t one = 0x80;
  const std::uint8_t zero = 0;
  update(&one, 1);
  while (buf_len_ != 56) update(&zero, 1);  // at most 63 iterations
  std::uint8_t len_be[8];
  for (unsigned k = 0; k < 8; ++k) len_be[k] = static_cast<std::uint8_t>(bits >> (56U - 8U * k));
  update(len_be, 8);
  for (std::size_t k = 0; k < 8; ++k) {
    out[4 * k] = static_cast<std::uint8_t>(h_[k] >> 24);
    out[4 * k + 1] = static_cast<std::uint8_t>(h_[k] >> 16);
    out[4 * k + 2] = static_cast<std::uint8_t>(h_[k] >> 8);
    out[4 * k + 3] = static_cast<std::uint8_t>(h_[k]);
  }
  reset();
}

void HmacSha256::set_key(const std::uint8_t* key, std::size_t len) {
  std::memset(k0_, 0, sizeof k0_);
  if (len > kSha256Block) {  // RFC 2104: keys longer than B are hashed first
    Sha256 s;
    s.update(key, len);
    s.finish(k0_);
  } else if (len > 0) {
    std::memcpy(k0_, key, len);
  }
}

void HmacSha256::begin() {
  std::uint8_t ipad[kSha256Block];
  for (std::size_t i = 0; i < kSha256Block; ++i) ipad[i] = static_cast<std::uint8_t>(k0_[i] ^ 0x36U);
  inner_.reset();
  inner_.update(ipad, sizeof ipad);
}

void HmacSha256::finish(std::uint8_t out[kSha256Digest]) {
  std::uint8_t inner_digest[kSha256Digest];
  inner_.finish(inner_digest);
  std::uint8_t opad[kSha256Block];
  for (std::size_t i = 0; i < kSha256Block; ++i) opad[i] = static_cast<std::uint8_t>(k0_[i] ^ 0x5CU);
  Sha256 outer;
  outer.update(opad, sizeof opad);
  outer.update(inner_digest, sizeof inner_digest);
  outer.finish(out);
}

void HmacSha256::wipe() {
  std::memset(k0_, 0, sizeof k0_);
  inner_.reset();
}

void hmac_sha256(const std::uint8_t* key, std::size_t key_len, const std::uint8_t* msg,
                 std::size_t msg_len, std::uint8_t out[kSha256Digest]) {
  HmacSha256 h;
  h.set_key(key, key_len);
  h.begin();
  h.update(msg, msg_len);
  h.finish(out);
  h.wipe();
}

bool ct_equal(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) {
  std::uint8_t diff = 0;
  for (std::size_t i = 0; i < n; ++i) diff = static_cast<std::uint8_t>(diff | (a[i] ^ b[i]));
  return diff == 0;
}

}  // namespace adcs::modes

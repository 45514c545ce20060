#include "can_protocol/sha1.hpp"

#include <cstring>

#include "can_protocol/byte_order.hpp"

namespace adcs::csp {
namespace {

constexpr std::uint32_t rol(std::uint32_t x, unsigned s) { return (x << s) | (x >> (32u - s)); }

}  // namespace

void Sha1::reset() {
  // FIPS 180-4 section 5.3.1 initial hash value.
  h_[0] = 0x67452301u;
  h_[1] = 0xEFCDAB89u;
  h_[2] = 0x98BADCFEu;
  h_[3] = 0x10325476u;
  h_[4] = 0xC3D2E1F0u;
  fill_ = 0;
  total_ = 0;
}

// FIPS 180-4 section 6.1.2, with the 16-word rolling schedule.
void Sha1::block(const std::uint8_t* b) {
  std::uint32_t w[16];
  for (std::size_t t = 0; t < 16; ++t) {
    w[t] = load_be32(b + 4u * t);
  }
  std::uint32_t a = h_[0], bb = h_[1], c = h_[2], d = h_[3], e = h_[4];
  for (int t = 0; t < 80; ++t) {
    if (t >= 16) {
      w[t & 15] = rol(w[(t - 3) & 15] ^ w[(t - 8) & 15] ^ w[(t - 14) & 15] ^ w[t & 15], 1);
    }
    std::uint32_t f = 0, k = 0;
    if (t < 20) {
      f = (bb & c) | (~bb & d);
      k = 0x5A827999u;
    } else if (t < 40) {
      f = bb ^ c ^ d;
      k = 0x6ED9EBA1u;
    } else if (t < 60) {
      f = (bb & c) | (bb & d) | (c & d);
      k = 0x8F1BBCDCu;
    } else {
      f = bb ^ c ^ d;
      k = 0xCA62C1D6u;
    }
    const std::uint32_t tmp = rol(a, 5) + f + e + k + w[t & 15];
    e = d;
    d = c;
    c = rol(bb, 30);
    bb = a;
    a = tmp;
  }
  h_[0] += a;
  h_[1] += bb;
  h_[2] += c;
  h_[3] += d;
  h_[4] += e;
}

void Sha1::update(const std::uint8_t* data, std::size_t n) {
  total_ += n;
  for (std::size_t i = 0; i < n; ++i) {
    buf_[fill_++] = data[i];
    if (fill_ == kSha1BlockSize) {
      block(buf_);
      fill_ = 0;
    }
  }
}

void Sha1::finish(std::uint8_t out[kSha1DigestSize]) {
  const std::uint64_t bits = total_ * 8u;
  const std::uint8_t pad = 0x80;
  update(&pad, 1);
  const std::uint8_t zero = 0;
  while (fill_ != 56u) {  // at most 63 iterations
    update(&zero, 1);
  }
  std::uint8_t len[8];
  store_be32(len, static_cast<std::uint32_t>(bits >> 32));
  store_be32(len + 4, static_cast<std::uint32_t>(bits));
  update(len, 8);
  for (std::size_t i = 0; i < 5; ++i) {
    store_be32(out + 4u * i, h_[i]);
  }
}

void sha1(const std::uint8_t* data, std::size_t n, std::uint8_t out[kSha1DigestSize]) {
  Sha1 s;
  s.update(data, n);
  s.finish(out);
}

}  // namespace adcs::csp

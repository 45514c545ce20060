#include "can_protocol/hmac.hpp"

#include <cstring>

#include "can_protocol/csp_header.hpp"

namespace adcs::csp {

void hmac_sha1(const std::uint8_t* key, std::size_t key_len, const std::uint8_t* a,
               std::size_t a_len, const std::uint8_t* b, std::size_t b_len,
               std::uint8_t out[kSha1DigestSize]) {
  // RFC 2104: keys longer than the block are hashed first, shorter ones zero-padded.
  std::uint8_t k[kSha1BlockSize]{};
  if (key_len > kSha1BlockSize) {
    sha1(key, key_len, k);
  } else {
    std::memcpy(k, key, key_len);
  }
  std::uint8_t pad[kSha1BlockSize];
  for (std::size_t i = 0; i < kSha1BlockSize; ++i) {
    pad[i] = static_cast<std::uint8_t>(k[i] ^ 0x36u);
  }
  Sha1 h;
  h.update(pad, kSha1BlockSize);
  h.update(a, a_len);
  h.update(b, b_len);
  std::uint8_t inner[kSha1DigestSize];
  h.finish(inner);
  for (std::size_t i = 0; i < kSha1BlockSize; ++i) {
    pad[i] = static_cast<std::uint8_t>(k[i] ^ 0x5Cu);
  }
  h.reset();
  h.update(pad, kSha1BlockSize);
  h.update(inner, kSha1DigestSize);
  h.finish(out);
}

HmacKey hmac_key_from_passphrase(const std::uint8_t* passphrase, std::size_t n) {
  std::uint8_t d[kSha1DigestSize];
  sha1(passphrase, n, d);
  HmacKey k;
  std::memcpy(k.bytes, d, kHmacKeySize);
  return k;
}

namespace {

void tag_of(const Packet& p, std::size_t body, const HmacKey& key, bool include_header,
            Version v, std::uint8_t out[kSha1DigestSize], bool& ok_out) {
  std::uint8_t hdr[6]{};
  std::size_t hdr_len = 0;
  ok_out = true;
  if (include_header) {
    ok_out = ok(write_header(p.id, v, hdr));
    hdr_len = header_size(v);
  }
  hmac_sha1(key.bytes, kHmacKeySize, hdr, hdr_len, p.data, body, out);
}

}  // namespace

Status hmac_append(Packet& p, const HmacKey& key, bool include_header, Version v) {
  if (p.length + kHmacTagSize > kMtu) {
    return Status::NoResource;
  }
  std::uint8_t d[kSha1DigestSize];
  bool hdr_ok = false;
  tag_of(p, p.length, key, include_header, v, d, hdr_ok);
  if (!hdr_ok) {
    return Status::InvalidArgument;
  }
  std::memcpy(&p.data[p.length], d, kHmacTagSize);
  p.length = static_cast<std::uint16_t>(p.length + kHmacTagSize);
  return Status::Ok;
}

Status hmac_verify(Packet& p, const HmacKey& key, bool include_header, Version v) {
  if (p.length < kHmacTagSize || p.length > kMtu) {
    return Status::InvalidArgument;
  }
  const std::size_t body = p.length - kHmacTagSize;
  std::uint8_t d[kSha1DigestSize];
  bool hdr_ok = false;
  tag_of(p, body, key, include_header, v, d, hdr_ok);
  // Constant-time compare: no early exit on the first differing byte.
  std::uint8_t diff = hdr_ok ? 0u : 1u;
  for (std::size_t i = 0; i < kHmacTagSize; ++i) {
    diff = static_cast<std::uint8_t>(diff | (d[i] ^ p.data[body + i]));
  }
  if (diff != 0u) {
    return Status::Crc;
  }
  p.length = static_cast<std::uint16_t>(body);
  return Status::Ok;
}

}  // namespace adcs::csp

// SHA-1 against FIPS 180-4 examples, HMAC-SHA1 against RFC 2202 section 3, and libcsp's
// packet tag against libcsp's own test vectors (tests/hmac.c: "abc" under the zero key ->
// 9b4a918f without header, 3cc7498b with a zeroed 6-byte v2 header) plus a passphrase key
// checked with Python's hashlib/hmac (key = SHA1("adcs-ground-key")[:16]).
#include <gtest/gtest.h>

#include <cstring>

#include "can_protocol/hmac.hpp"
#include "can_protocol/sha1.hpp"

namespace adcs::csp {
namespace {

void expect_hex(const std::uint8_t* d, std::size_t n, const char* hex) {
  char buf[2 * kSha1DigestSize + 1]{};
  static const char* digits = "0123456789abcdef";
  for (std::size_t i = 0; i < n; ++i) {
    buf[2 * i] = digits[d[i] >> 4];
    buf[2 * i + 1] = digits[d[i] & 15];
  }
  EXPECT_STREQ(buf, hex);
}

const std::uint8_t* u8(const char* s) { return reinterpret_cast<const std::uint8_t*>(s); }

TEST(Sha1, Fips180Examples) {
  std::uint8_t d[kSha1DigestSize];
  sha1(u8("abc"), 3, d);
  expect_hex(d, 20, "a9993e364706816aba3e25717850c26c9cd0d89d");
  const char* two = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
  sha1(u8(two), std::strlen(two), d);
  expect_hex(d, 20, "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  Sha1 s;
  std::uint8_t a[1000];
  std::memset(a, 'a', sizeof a);
  for (int i = 0; i < 1000; ++i) s.update(a, sizeof a);
  s.finish(d);
  expect_hex(d, 20, "34aa973cd4c4daa4f61eeb2bdbad27316534016f");  // one million 'a'
}

struct Rfc2202Case {
  std::uint8_t key_byte;
  std::size_t key_len;
  const char* data;
  std::uint8_t data_byte;
  std::size_t data_len;
  const char* mac;
};

TEST(HmacSha1, Rfc2202) {
  const Rfc2202Case cases[] = {
      {0x0b, 20, "Hi There", 0, 0, "b617318655057264e28bc0b6fb378c8ef146be00"},
      {0xaa, 20, nullptr, 0xdd, 50, "125d7342b9ac11cd91a39af48aa17b4f63f175d3"},
      {0x0c, 20, "Test With Truncation", 0, 0, "4c1a03424b55e07fe7f27be1d58bb9324a9a5a04"},
      {0xaa, 80, "Test Using Larger Than Block-Size Key - Hash Key First", 0, 0,
       "aa4ae5e15272d00e95705637ce8a3b55ed402112"},
      {0xaa, 80, "Test Using Larger Than Block-Size Key and Larger Than One Block-Size Data", 0,
       0, "e8e99d0f45237d786d6bbaa7965c7808bbff1a91"},
  };
  for (const auto& c : cases) {
    std::uint8_t key[80];
    std::memset(key, c.key_byte, sizeof key);
    std::uint8_t data[80];
    std::size_t n = c.data_len;
    if (c.data != nullptr) {
      n = std::strlen(c.data);
      std::memcpy(data, c.data, n);
    } else {
      std::memset(data, c.data_byte, n);
    }
    std::uint8_t d[kSha1DigestSize];
    hmac_sha1(key, c.key_len, data, n, nullptr, 0, d);
    expect_hex(d, 20, c.mac);
  }
  std::uint8_t d[kSha1DigestSize];
  const char* jefe = "what do ya want for nothing?";
  hmac_sha1(u8("Jefe"), 4, u8(jefe), std::strlen(jefe), nullptr, 0, d);
  expect_hex(d, 20, "effcdf6ae5eb2fa2d27416d5f184df9c259a7c79");
  std::uint8_t key4[25];
  for (int i = 0; i < 25; ++i) key4[i] = static_cast<std::uint8_t>(i + 1);
  std::uint8_t cd[50];
  std::memset(cd, 0xcd, sizeof cd);
  hmac_sha1(key4, 25, cd, 20, cd + 20, 30, d);  // split input: same as one piece
  expect_hex(d, 20, "4c9007f4026250c6bc8414f9bf50c86c2d7235da");
}

TEST(CspHmac, LibcspVectorsZeroKey) {
  const HmacKey zero{};
  Packet p;
  std::memcpy(p.data, "abc", 3);
  p.length = 3;
  ASSERT_EQ(hmac_append(p, zero, false, Version::V2), Status::Ok);
  ASSERT_EQ(p.length, 7u);
  expect_hex(p.data + 3, 4, "9b4a918f");
  EXPECT_EQ(hmac_verify(p, zero, false, Version::V2), Status::Ok);
  EXPECT_EQ(p.length, 3u);

  Packet q;  // id all zero: the 6-byte v2 header is 00 00 00 00 00 00
  q.id = CspId{0, 0, 0, 0, 0, 0};
  std::memcpy(q.data, "abc", 3);
  q.length = 3;
  ASSERT_EQ(hmac_append(q, zero, true, Version::V2), Status::Ok);
  expect_hex(q.data + 3, 4, "3cc7498b");
  EXPECT_EQ(hmac_verify(q, zero, true, Version::V2), Status::Ok);
}

TEST(CspHmac, PassphraseKeyAndTamperDetection) {
  const char* pass = "adcs-ground-key";
  const HmacKey k = hmac_key_from_passphrase(u8(pass), std::strlen(pass));
  expect_hex(k.bytes, 16, "d9d8757aa44efd505c5aa32f9aae3122");
  Packet p;
  std::memcpy(p.data, "abc", 3);
  p.length = 3;
  ASSERT_EQ(hmac_append(p, k, false, Version::V1), Status::Ok);
  expect_hex(p.data + 3, 4, "b28cbf6f");
  Packet bad = p;
  bad.data[1] ^= 0x20;
  EXPECT_EQ(hmac_verify(bad, k, false, Version::V1), Status::Crc);
  EXPECT_EQ(bad.length, 7u);
  Packet wrong_key = p;
  EXPECT_EQ(hmac_verify(wrong_key, HmacKey{}, false, Version::V1), Status::Crc);
  EXPECT_EQ(hmac_verify(p, k, false, Version::V1), Status::Ok);
  Packet tiny;
  tiny.length = 3;
  EXPECT_EQ(hmac_verify(tiny, k, false, Version::V1), Status::InvalidArgument);
  Packet full;
  full.length = kMtu - 3;
  EXPECT_EQ(hmac_append(full, k, false, Version::V1), Status::NoResource);
}

}  // namespace
}  // namespace adcs::csp

// CRC-32C against RFC 3720 appendix B.4 and the standard check value, and libcsp's
// big-endian append (src/csp_crc32.c: htobe32 of the final CRC).
#include <gtest/gtest.h>

#include "can_protocol/crc32c.hpp"
#include "can_protocol/csp_header.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

TEST(Crc32c, CheckValue) {
  const std::uint8_t s[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc32c(s, sizeof s), 0xE3069283u);  // CRC-32C catalogue check value
}

TEST(Crc32c, Rfc3720Vectors) {
  std::uint8_t b[32];
  for (auto& x : b) x = 0x00;
  EXPECT_EQ(crc32c(b, 32), 0x8A9136AAu);  // RFC 3720 B.4: 32 bytes of zeroes
  for (auto& x : b) x = 0xFF;
  EXPECT_EQ(crc32c(b, 32), 0x62A8AB43u);  // 32 bytes of ones
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(crc32c(b, 32), 0x46DD794Eu);  // incrementing
  for (int i = 0; i < 32; ++i) b[i] = static_cast<std::uint8_t>(31 - i);
  EXPECT_EQ(crc32c(b, 32), 0x113FDB5Cu);  // decrementing
}

TEST(Crc32c, IncrementalEqualsOneShot) {
  const Packet p = test::make_packet(200, 3);
  Crc32c c;
  c.update(p.data, 77);
  c.update(p.data + 77, 123);
  EXPECT_EQ(c.value(), crc32c(p.data, 200));
}

TEST(Crc32c, AppendIsBigEndianOverPayload) {
  Packet p;
  const char* s = "123456789";
  for (int i = 0; i < 9; ++i) p.data[i] = static_cast<std::uint8_t>(s[i]);
  p.length = 9;
  ASSERT_EQ(crc32_append(p), Status::Ok);
  ASSERT_EQ(p.length, 13u);
  EXPECT_EQ(p.data[9], 0xE3);
  EXPECT_EQ(p.data[10], 0x06);
  EXPECT_EQ(p.data[11], 0x92);
  EXPECT_EQ(p.data[12], 0x83);
  EXPECT_EQ(crc32_verify(p, Version::V2), Status::Ok);
  EXPECT_EQ(p.length, 9u);
}

TEST(Crc32c, VerifyRejectsCorruptionAndAcceptsHeaderVariant) {
  Packet p = test::make_packet(40, 9);
  p.id = CspId{2, 3, 4, 10, 20, flags::kCrc32};
  ASSERT_EQ(crc32_append(p), Status::Ok);
  p.data[5] ^= 0x01;
  EXPECT_EQ(crc32_verify(p, Version::V1), Status::Crc);
  EXPECT_EQ(p.length, 44u);  // not stripped on failure

  // CSP 2.1 style: CRC over the 6-byte header followed by the payload.
  Packet q = test::make_packet(5, 1);
  q.id = CspId{1, 100, 200, 3, 4, flags::kCrc32};
  std::uint8_t buf[6 + 5];
  ASSERT_EQ(write_header(q.id, Version::V2, buf), Status::Ok);
  for (int i = 0; i < 5; ++i) buf[6 + i] = q.data[i];
  const std::uint32_t crc = crc32c(buf, sizeof buf);
  q.data[5] = static_cast<std::uint8_t>(crc >> 24);
  q.data[6] = static_cast<std::uint8_t>(crc >> 16);
  q.data[7] = static_cast<std::uint8_t>(crc >> 8);
  q.data[8] = static_cast<std::uint8_t>(crc);
  q.length = 9;
  EXPECT_EQ(crc32_verify(q, Version::V2), Status::Ok);
  EXPECT_EQ(q.length, 5u);
}

TEST(Crc32c, AppendRefusesWhenFull) {
  Packet p = test::make_packet(kMtu - 3);
  EXPECT_EQ(crc32_append(p), Status::NoResource);
  Packet q = test::make_packet(kMtu - 4);
  EXPECT_EQ(crc32_append(q), Status::Ok);
  EXPECT_EQ(q.length, kMtu);
  Packet r = test::make_packet(3);
  EXPECT_EQ(crc32_verify(r, Version::V1), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::csp

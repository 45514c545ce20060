// CSP header layouts against vectors derived by hand from libcsp src/csp_id.c
// (v1: prio<<30 | src<<25 | dst<<20 | dport<<14 | sport<<8 | flags, big-endian;
//  v2: prio<<46 | dst<<32 | src<<18 | dport<<12 | sport<<6 | flags, 48-bit big-endian).
#include <gtest/gtest.h>

#include "can_protocol/csp_header.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

TEST(CspHeader, V1LayoutIsLibcspBitForBit) {
  CspId id{2, 10, 5, 1, 40, flags::kCrc32};
  // 2<<30 | 10<<25 | 5<<20 | 1<<14 | 40<<8 | 1 = 0x94506801
  const Result<std::uint32_t> w = pack_v1(id);
  ASSERT_TRUE(w.ok());
  EXPECT_EQ(w.value(), 0x94506801u);
  std::uint8_t b[4]{};
  ASSERT_EQ(write_header(id, Version::V1, b), Status::Ok);
  const std::uint8_t expect[4] = {0x94, 0x50, 0x68, 0x01};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(b[i], expect[i]) << i;
  }
  EXPECT_TRUE(test::same_id(read_header(b, Version::V1), id));
}

TEST(CspHeader, V2LayoutIsLibcspBitForBit) {
  CspId id{2, 0x0ABC, 0x1234, 7, 33, 0x09};
  // 2<<46 | 0x1234<<32 | 0xABC<<18 | 7<<12 | 33<<6 | 9 -> 92 34 2a f0 78 49
  std::uint8_t b[6]{};
  ASSERT_EQ(write_header(id, Version::V2, b), Status::Ok);
  const std::uint8_t expect[6] = {0x92, 0x34, 0x2a, 0xf0, 0x78, 0x49};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(b[i], expect[i]) << i;
  }
  EXPECT_TRUE(test::same_id(read_header(b, Version::V2), id));
}

TEST(CspHeader, AllOnesFieldsLandInTheirOwnBits) {
  // Each field at its maximum, the others zero: catches overlapping shifts.
  CspId p{3, 0, 0, 0, 0, 0};
  EXPECT_EQ(pack_v1(p).value(), 0xC0000000u);
  EXPECT_EQ(pack_v2(p).value(), 0xC00000000000ull);
  CspId s{0, 31, 0, 0, 0, 0};
  EXPECT_EQ(pack_v1(s).value(), 0x3E000000u);
  CspId d{0, 0, 31, 0, 0, 0};
  EXPECT_EQ(pack_v1(d).value(), 0x01F00000u);
  CspId s2{0, 0x3FFF, 0, 0, 0, 0};
  EXPECT_EQ(pack_v2(s2).value(), 0x0000FFFC0000ull);
  CspId d2{0, 0, 0x3FFF, 0, 0, 0};
  EXPECT_EQ(pack_v2(d2).value(), 0x3FFF00000000ull);
  CspId f{0, 0, 0, 63, 63, 0};
  EXPECT_EQ(pack_v1(f).value(), 0x000FFF00u);
  EXPECT_EQ(pack_v2(f).value(), 0x00000003FFC0ull);
}

TEST(CspHeader, OutOfWidthFieldsAreRefusedNotMasked) {
  EXPECT_EQ(pack_v1(CspId{0, 32, 0, 0, 0, 0}).status(), Status::InvalidArgument);
  EXPECT_EQ(pack_v1(CspId{4, 0, 0, 0, 0, 0}).status(), Status::InvalidArgument);
  EXPECT_EQ(pack_v1(CspId{0, 0, 0, 64, 0, 0}).status(), Status::InvalidArgument);
  EXPECT_EQ(pack_v2(CspId{0, 0x4000, 0, 0, 0, 0}).status(), Status::InvalidArgument);
  EXPECT_EQ(pack_v2(CspId{0, 0, 0, 0, 0, flags::kRes1}).status(), Status::InvalidArgument);
  EXPECT_TRUE(pack_v1(CspId{0, 0, 0, 0, 0, flags::kRes1}).ok());
}

}  // namespace
}  // namespace adcs::csp

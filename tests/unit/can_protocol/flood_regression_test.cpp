// Regression for the flood acceptance test (tests/flood/): with the reassembly pool full of
// partial packets (a flood of first fragments), a ping used to be refused (pool_exhausted)
// until a slot timed out, i.e. for up to 1 s per slot while the flood lasts. Valid
// single-frame packets (CFP v1 remain 0 with length <= 2, CFP2 BEGIN+END) now bypass the
// pool; multi-frame packets still need a slot.
#include <gtest/gtest.h>

#include "can_protocol/cfp.hpp"
#include "can_protocol/reassembler.hpp"
#include "test_util.hpp"

#include <string>

namespace adcs::csp {
namespace {

hal::CanFrame first_fragment(Version v, std::uint32_t n) {
  hal::CanFrame f;
  f.dlc = 8;
  if (v == Version::V1) {
    // BEGIN of a 100-byte packet: remain = frame_count(100) - 1 = 13, length 0x0064.
    f.id = cfp1::make_id(n & 0x1Fu, 4, 0, 13, n);
    const std::uint8_t d[8] = {0x94, 0x50, 0x68, 0x01, 0x00, 0x64, 0xAA, 0xBB};
    for (int i = 0; i < 8; ++i) f.data[i] = d[i];
  } else {
    f.id = cfp2::make_id(2, 4, n & 0x3Fu, n >> 6, 0, true, false);
  }
  return f;
}

class FloodRegression : public ::testing::TestWithParam<Version> {};

TEST_P(FloodRegression, SingleFramePingGetsThroughAFullPool) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<4> r(v, c);
  Packet out;
  for (std::uint32_t i = 0; i < 6; ++i) {
    (void)r.push(first_fragment(v, i), 10u * i, out);
  }
  EXPECT_EQ(r.free_slots(), 0u);
  EXPECT_EQ(c.pool_exhausted, 2u);
  // Ping: 2 payload bytes (v1 fits 2 in the BEGIN, v2 fits 4).
  Packet ping = test::make_packet(2, 9);
  ping.id = CspId{2, 10, 4, 1, 20, 0};
  hal::CanFrame fr[kMaxFramesPerPacket];
  std::size_t n = 0;
  ASSERT_EQ(v == Version::V1 ? cfp1::encode(ping, 4, 0x3FF, fr, kMaxFramesPerPacket, n)
                             : cfp2::encode(ping, 10, 3, fr, kMaxFramesPerPacket, n),
            Status::Ok);
  ASSERT_EQ(n, 1u);
  ASSERT_EQ(r.push(fr[0], 100, out), Status::Ok);
  EXPECT_TRUE(test::same_payload(out, ping));
  EXPECT_TRUE(test::same_id(out.id, ping.id));
  EXPECT_EQ(c.pool_exhausted, 2u);  // unchanged: no slot was needed
  EXPECT_EQ(r.free_slots(), 0u);    // and none of the partial packets was evicted
  // A multi-frame packet still needs a slot.
  Packet big = test::make_packet(40);
  big.id = ping.id;
  ASSERT_EQ(v == Version::V1 ? cfp1::encode(big, 4, 0x3FE, fr, kMaxFramesPerPacket, n)
                             : cfp2::encode(big, 11, 0, fr, kMaxFramesPerPacket, n),
            Status::Ok);
  EXPECT_EQ(r.push(fr[0], 110, out), Status::NoResource);
  EXPECT_EQ(c.pool_exhausted, 3u);
}

TEST_P(FloodRegression, SingleFrameEndsAPartialPacketWithTheSameKey) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<4> r(v, c);
  Packet out;
  const hal::CanFrame begin = first_fragment(v, 1);
  ASSERT_EQ(r.push(begin, 0, out), Status::NotReady);
  hal::CanFrame single = begin;  // same key bits, now a complete 2-byte packet
  if (v == Version::V1) {
    single.id = cfp1::make_id(1, 4, 0, 0, 1);
    single.data[4] = 0;
    single.data[5] = 2;
  } else {
    single.id = cfp2::make_id(2, 4, 1, 0, 0, true, true);
    single.dlc = 6;
  }
  ASSERT_EQ(r.push(single, 5, out), Status::Ok);
  EXPECT_EQ(out.length, 2u);
  EXPECT_EQ(r.free_slots(), 4u);
  EXPECT_EQ(c.drops, 1u);
}

std::string version_name(const ::testing::TestParamInfo<Version>& p) {
  return p.param == Version::V1 ? "V1" : "V2";
}
INSTANTIATE_TEST_SUITE_P(Csp, FloodRegression, ::testing::Values(Version::V1, Version::V2),
                         version_name);

}  // namespace
}  // namespace adcs::csp

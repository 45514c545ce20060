// CFP v1 / CFP2 frames bit-identical to libcsp's layout (src/interfaces/csp_if_can.c,
// include/csp/interfaces/csp_if_can.h). Expected identifiers are worked out by hand from
// the documented field positions; each comment shows the arithmetic.
#include <gtest/gtest.h>

#include "can_protocol/cfp.hpp"
#include "can_protocol/csp_header.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

TEST(Cfp1Layout, TenBytePacketIsBeginPlusOneMore) {
  Packet p = test::make_packet(10);
  for (int i = 0; i < 10; ++i) p.data[i] = static_cast<std::uint8_t>(i);
  p.id = CspId{2, 10, 5, 1, 40, flags::kCrc32};
  hal::CanFrame f[kMaxFramesPerPacket];
  std::size_t n = 0;
  ASSERT_EQ(cfp1::encode(p, 5, 0x2A5, f, kMaxFramesPerPacket, n), Status::Ok);
  ASSERT_EQ(n, 2u);
  // BEGIN: src 10<<24 | dst 5<<19 | type 0 | remain (10+6-1)/8 = 1 <<10 | ident 0x2A5
  EXPECT_EQ(f[0].id, 0x0A2806A5u);
  ASSERT_EQ(f[0].dlc, 8u);
  // CSP v1 header 0x94506801 big-endian, length 10 big-endian, first two payload bytes.
  const std::uint8_t b0[8] = {0x94, 0x50, 0x68, 0x01, 0x00, 0x0A, 0x00, 0x01};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f[0].data[i], b0[i]) << i;
  // MORE: type 1 <<18, remain 0.
  EXPECT_EQ(f[1].id, 0x0A2C02A5u);
  ASSERT_EQ(f[1].dlc, 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f[1].data[i], i + 2) << i;
}

TEST(Cfp1Layout, ViaAddressGoesIntoCanDstOnly) {
  Packet p = test::make_packet(0);
  p.id = CspId{0, 1, 20, 1, 2, 0};
  hal::CanFrame f[1];
  std::size_t n = 0;
  ASSERT_EQ(cfp1::encode(p, 7, 0x3FF, f, 1, n), Status::Ok);
  ASSERT_EQ(n, 1u);
  EXPECT_EQ(cfp1::dst(f[0].id), 7u);
  EXPECT_EQ(cfp1::src(f[0].id), 1u);
  EXPECT_EQ(cfp1::remain(f[0].id), 0u);
  EXPECT_EQ(f[0].dlc, 6u);  // header + length, no payload
  EXPECT_EQ(read_header(f[0].data, Version::V1).dst, 20u);
}

TEST(Cfp1Layout, RemainCountsDownAndLastFrameCarriesRest) {
  const Packet p = test::make_packet(27);  // 2 + 8 + 8 + 8 + 1 -> 5 frames
  hal::CanFrame f[kMaxFramesPerPacket];
  std::size_t n = 0;
  ASSERT_EQ(cfp1::encode(p, 0, 1, f, kMaxFramesPerPacket, n), Status::Ok);
  ASSERT_EQ(n, 5u);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(cfp1::remain(f[k].id), 4u - k);
    EXPECT_EQ(cfp1::type(f[k].id), k == 0 ? 0u : 1u);
  }
  EXPECT_EQ(f[4].dlc, 1u);
  EXPECT_EQ(f[4].data[0], p.data[26]);
}

TEST(Cfp2Layout, TwelveBytePacketFillsTwoFrames) {
  Packet p;
  for (int i = 0; i < 12; ++i) p.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  p.length = 12;
  p.id = CspId{2, 0x0ABC, 0x1234, 7, 33, 0x09};
  hal::CanFrame f[kMaxFramesPerPacket];
  std::size_t n = 0;
  ASSERT_EQ(cfp2::encode(p, 0x2B, 3, f, kMaxFramesPerPacket, n), Status::Ok);
  ASSERT_EQ(n, 2u);
  // BEGIN: prio 2<<27 | dst 0x1234<<13 | sender 0x2B<<7 | sc 3<<5 | fc 0 | begin 1<<1
  EXPECT_EQ(f[0].id, 0x124695E2u);
  ASSERT_EQ(f[0].dlc, 8u);
  // src 0xABC<<18 | dport 7<<12 | sport 33<<6 | flags 9 = 0x2AF07849, then 4 payload bytes.
  const std::uint8_t b0[8] = {0x2a, 0xf0, 0x78, 0x49, 0xA0, 0xA1, 0xA2, 0xA3};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f[0].data[i], b0[i]) << i;
  // Fragment 1 is the last: fc 1<<2 | end 1.
  EXPECT_EQ(f[1].id, 0x124695E5u);
  ASSERT_EQ(f[1].dlc, 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(f[1].data[i], 0xA4 + i) << i;
  // The CAN id's bits 28..13 are the first two bytes of the 6-byte v2 header.
  std::uint8_t h[6]{};
  ASSERT_EQ(write_header(p.id, Version::V2, h), Status::Ok);
  EXPECT_EQ(f[0].id >> 13, (static_cast<std::uint32_t>(h[0]) << 8) | h[1]);
}

TEST(Cfp2Layout, SenderFieldIsSixBitsNotTheV20Mask) {
  // libcsp 2.0 masked sender with 0x1F: address 0x2B would have gone out as 0x0B
  // (id 0x124685E2). The fixed layout keeps bit 5 of the sender.
  Packet p = test::make_packet(0);
  p.id = CspId{2, 0x0ABC, 0x1234, 7, 33, 0x09};
  hal::CanFrame f[1];
  std::size_t n = 0;
  ASSERT_EQ(cfp2::encode(p, 0x2B, 3, f, 1, n), Status::Ok);
  EXPECT_EQ(cfp2::sender(f[0].id), 0x2Bu);
  EXPECT_NE(f[0].id, 0x124685E3u);
  EXPECT_EQ(f[0].id, 0x124695E3u);  // begin and end in one frame
  EXPECT_EQ(f[0].dlc, 4u);
}

TEST(Cfp2Layout, FragmentCounterWrapsModulo8) {
  const Packet p = test::make_packet(100);  // 4 + 12*8 -> 13 frames
  hal::CanFrame f[kMaxFramesPerPacket];
  std::size_t n = 0;
  ASSERT_EQ(cfp2::encode(p, 1, 0, f, kMaxFramesPerPacket, n), Status::Ok);
  ASSERT_EQ(n, 13u);
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(cfp2::fc(f[k].id), k & 7u) << k;
    EXPECT_EQ(cfp2::begin(f[k].id), k == 0);
    EXPECT_EQ(cfp2::end(f[k].id), k + 1 == n);
  }
}

TEST(CfpLayout, FrameCountsAndExactFit) {
  // v1: BEGIN holds 2 payload bytes, MORE 8: lengths 2, 10, 18, ... fill the last frame.
  EXPECT_EQ(cfp1::frame_count(0), 1u);
  EXPECT_EQ(cfp1::frame_count(2), 1u);
  EXPECT_EQ(cfp1::frame_count(3), 2u);
  EXPECT_EQ(cfp1::frame_count(10), 2u);
  EXPECT_EQ(cfp1::frame_count(11), 3u);
  EXPECT_EQ(cfp1::frame_count(kMtu), 33u);
  // v2: BEGIN holds 4: lengths 4, 12, 20, ... fill the last frame.
  EXPECT_EQ(cfp2::frame_count(4), 1u);
  EXPECT_EQ(cfp2::frame_count(5), 2u);
  EXPECT_EQ(cfp2::frame_count(12), 2u);
  EXPECT_EQ(cfp2::frame_count(13), 3u);
  EXPECT_EQ(cfp2::frame_count(kMtu), 33u);
}

TEST(CfpLayout, EncodeRefusesOversizeAndShortArrays) {
  Packet p = test::make_packet(20);
  hal::CanFrame f[kMaxFramesPerPacket];
  std::size_t n = 99;
  EXPECT_EQ(cfp1::encode(p, 0, 0, f, 2, n), Status::NoResource);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(cfp2::encode(p, 0, 0, f, 2, n), Status::NoResource);
  p.length = kMtu + 1;
  EXPECT_EQ(cfp1::encode(p, 0, 0, f, kMaxFramesPerPacket, n), Status::InvalidArgument);
  EXPECT_EQ(cfp2::encode(p, 0, 0, f, kMaxFramesPerPacket, n), Status::InvalidArgument);
  Packet q = test::make_packet(1);
  q.id.src = 40;  // does not fit 5 bits
  EXPECT_EQ(cfp1::encode(q, 0, 0, f, kMaxFramesPerPacket, n), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::csp

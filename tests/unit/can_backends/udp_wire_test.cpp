// The 16-byte udp bus datagram: byte layout against the table in docs/VCAN.md.
#include <gtest/gtest.h>

#include "hal/host/can/udp_bus_wire.hpp"

namespace adcs::hal {
namespace {

TEST(UdpWire, ByteLayoutMatchesDocumentedFormat) {
  CanFrame f{};
  f.id = 0x1ABCDE12;
  f.dlc = 3;
  f.data[0] = 0xDE;
  f.data[1] = 0xAD;
  f.data[2] = 0xBE;
  f.data[5] = 0x55;  // beyond dlc: not sent
  std::uint8_t w[kUdpWireFrameSize];
  ASSERT_EQ(encode_udp_wire(f, 0x0102, w), Status::Ok);
  const std::uint8_t expected[16] = {0x12, 0xDE, 0xBC, 0x9A,  // id | 0x80000000, LE
                                     0x03, 0x01,              // dlc, version
                                     0x02, 0x01,              // seq 0x0102 LE
                                     0xDE, 0xAD, 0xBE, 0, 0, 0, 0, 0};
  for (int i = 0; i < 16; ++i) EXPECT_EQ(w[i], expected[i]) << "byte " << i;
}

TEST(UdpWire, DecodeRoundTripAndRejections) {
  CanFrame f{};
  f.id = 0x1FFFFFFF;
  f.dlc = 8;
  for (int i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(i * 17);
  std::uint8_t w[kUdpWireFrameSize];
  ASSERT_EQ(encode_udp_wire(f, 65535, w), Status::Ok);
  CanFrame g{};
  std::uint16_t seq = 0;
  ASSERT_EQ(decode_udp_wire(w, sizeof w, g, seq), Status::Ok);
  EXPECT_EQ(g.id, f.id);
  EXPECT_EQ(g.dlc, 8);
  EXPECT_EQ(seq, 65535);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(g.data[i], f.data[i]);

  EXPECT_EQ(decode_udp_wire(w, 15, g, seq), Status::InvalidArgument);
  std::uint8_t bad[kUdpWireFrameSize];
  std::copy(w, w + 16, bad);
  bad[5] = 2;  // unknown version
  EXPECT_EQ(decode_udp_wire(bad, 16, g, seq), Status::Unsupported);
  std::copy(w, w + 16, bad);
  bad[3] = 0x1F;  // EFF flag missing
  EXPECT_EQ(decode_udp_wire(bad, 16, g, seq), Status::Unsupported);
  std::copy(w, w + 16, bad);
  bad[3] = 0xBF;  // reserved bit 29 set
  EXPECT_EQ(decode_udp_wire(bad, 16, g, seq), Status::Unsupported);
  std::copy(w, w + 16, bad);
  bad[4] = 9;
  EXPECT_EQ(decode_udp_wire(bad, 16, g, seq), Status::OutOfRange);

  f.id = 0x20000000;
  EXPECT_EQ(encode_udp_wire(f, 0, w), Status::InvalidArgument);
  f.id = 1;
  f.dlc = 9;
  EXPECT_EQ(encode_udp_wire(f, 0, w), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::hal

// Frames compared with an independent Python transcription of libcsp's CFP rules
// (scripts/can_protocol_cfp_vectors.py -> cfp_vectors.inc): 20 lengths per version, random
// header fields, hop/sender and identifier/counter values; encode must match bit for bit and
// the oracle's frames must reassemble to the oracle's packet.
#include <gtest/gtest.h>

#include "can_protocol/cfp.hpp"
#include "can_protocol/reassembler.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

struct OracleFrame {
  std::uint32_t id;
  std::uint8_t dlc;
  std::uint8_t data[8];
};

struct Vector {
  int version, prio, src, dst, dport, sport, flags;
  std::uint32_t hop, tag;
  std::uint16_t length;
  std::uint8_t payload[kMtu];
  std::size_t frames;
  OracleFrame f[kMaxFramesPerPacket];
};

const Vector kVectors[] = {
#include "cfp_vectors.inc"
};

Packet packet_of(const Vector& v) {
  Packet p;
  p.id = CspId{static_cast<std::uint8_t>(v.prio), static_cast<std::uint16_t>(v.src),
               static_cast<std::uint16_t>(v.dst), static_cast<std::uint8_t>(v.dport),
               static_cast<std::uint8_t>(v.sport), static_cast<std::uint8_t>(v.flags)};
  p.length = v.length;
  for (std::size_t i = 0; i < v.length; ++i) p.data[i] = v.payload[i];
  return p;
}

TEST(CfpOracle, EncodeMatchesOracleBitForBit) {
  ASSERT_EQ(sizeof(kVectors) / sizeof(kVectors[0]), 40u);
  for (const Vector& v : kVectors) {
    const Packet p = packet_of(v);
    hal::CanFrame f[kMaxFramesPerPacket];
    std::size_t n = 0;
    const Status s = v.version == 1
                         ? cfp1::encode(p, static_cast<std::uint8_t>(v.hop),
                                        static_cast<std::uint16_t>(v.tag), f,
                                        kMaxFramesPerPacket, n)
                         : cfp2::encode(p, static_cast<std::uint16_t>(v.hop),
                                        static_cast<std::uint8_t>(v.tag), f,
                                        kMaxFramesPerPacket, n);
    ASSERT_EQ(s, Status::Ok);
    ASSERT_EQ(n, v.frames) << "v" << v.version << " len " << v.length;
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_EQ(f[k].id, v.f[k].id) << "v" << v.version << " len " << v.length << " k " << k;
      ASSERT_EQ(f[k].dlc, v.f[k].dlc) << "v" << v.version << " len " << v.length;
      for (std::size_t i = 0; i < f[k].dlc; ++i) {
        EXPECT_EQ(f[k].data[i], v.f[k].data[i]) << "len " << v.length << " k " << k;
      }
    }
  }
}

TEST(CfpOracle, OracleFramesReassembleToOraclePacket) {
  IfCounters c;
  Reassembler<2> r1(Version::V1, c);
  Reassembler<2> r2(Version::V2, c);
  for (const Vector& v : kVectors) {
    const Packet expect = packet_of(v);
    Packet out;
    Status s = Status::NotReady;
    for (std::size_t k = 0; k < v.frames; ++k) {
      hal::CanFrame f;
      f.id = v.f[k].id;
      f.dlc = v.f[k].dlc;
      for (std::size_t i = 0; i < 8; ++i) f.data[i] = v.f[k].data[i];
      s = v.version == 1 ? r1.push(f, 0, out) : r2.push(f, 0, out);
    }
    ASSERT_EQ(s, Status::Ok) << "v" << v.version << " len " << v.length;
    EXPECT_TRUE(test::same_payload(out, expect));
    EXPECT_TRUE(test::same_id(out.id, expect.id));
  }
  EXPECT_EQ(c.rx_packets, 40u);
}

}  // namespace
}  // namespace adcs::csp

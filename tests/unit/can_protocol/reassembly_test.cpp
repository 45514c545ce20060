// Reassembly: round trips for every payload length in both versions, exact-fit boundaries,
// interleaving, reordering, pool exhaustion and recovery, malformed frames (the classic
// CFP overflow cases: DLC > 8, length > MTU, more data than announced).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "can_protocol/cfp.hpp"
#include "can_protocol/crc32c.hpp"
#include "can_protocol/reassembler.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

struct Frames {
  hal::CanFrame f[kMaxFramesPerPacket];
  std::size_t n = 0;
};

Frames encode(Version v, const Packet& p, std::uint16_t tag = 0) {
  Frames fr;
  const Status s = v == Version::V1
                       ? cfp1::encode(p, static_cast<std::uint8_t>(p.id.dst), tag, fr.f,
                                      kMaxFramesPerPacket, fr.n)
                       : cfp2::encode(p, p.id.src, static_cast<std::uint8_t>(tag), fr.f,
                                      kMaxFramesPerPacket, fr.n);
  EXPECT_EQ(s, Status::Ok);
  return fr;
}

CspId id_for(Version v, std::uint16_t src) {
  return v == Version::V1 ? CspId{1, src, 9, 12, 34, flags::kCrc32}
                          : CspId{3, src, 0x2001, 12, 34, 0x21};
}

class BothVersions : public ::testing::TestWithParam<Version> {};

TEST_P(BothVersions, EveryLengthZeroToMtuRoundTrips) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<4> r(v, c);
  for (std::uint16_t len = 0; len <= kMtu; ++len) {
    Packet p = test::make_packet(len, static_cast<std::uint8_t>(len));
    p.id = id_for(v, static_cast<std::uint16_t>(len % 31));
    const Frames fr = encode(v, p, len);
    Packet out;
    for (std::size_t k = 0; k < fr.n; ++k) {
      const Status s = r.push(fr.f[k], 1000u * len, out);
      ASSERT_EQ(s, k + 1 == fr.n ? Status::Ok : Status::NotReady) << "len " << len;
    }
    ASSERT_TRUE(test::same_payload(out, p)) << "len " << len;
    ASSERT_TRUE(test::same_id(out.id, p.id)) << "len " << len;
  }
  EXPECT_EQ(c.rx_packets, kMtu + 1u);
  EXPECT_EQ(c.drops + c.frame_errors + c.overflows, 0u);
  EXPECT_EQ(r.free_slots(), 4u);
}

TEST_P(BothVersions, ExactFitLengthsUseNoExtraFrame) {
  const Version v = GetParam();
  const std::size_t first = v == Version::V1 ? 2u : 4u;
  for (std::size_t extra = 0; extra < 4; ++extra) {
    const std::uint16_t len = static_cast<std::uint16_t>(first + 8u * extra);
    Packet p = test::make_packet(len);
    p.id = id_for(v, 1);
    const Frames fr = encode(v, p);
    EXPECT_EQ(fr.n, 1u + extra) << len;
    EXPECT_EQ(fr.f[fr.n - 1].dlc, 8u) << len;  // last frame exactly full
    const Frames fr1 = encode(v, test::make_packet(static_cast<std::uint16_t>(len + 1)));
    EXPECT_EQ(fr1.n, 2u + extra) << len;
    EXPECT_EQ(fr1.f[fr1.n - 1].dlc, 1u) << len;
  }
}

TEST_P(BothVersions, InterleavedSendersReassembleIndependently) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<4> r(v, c);
  Packet a = test::make_packet(60, 1);
  a.id = id_for(v, 3);
  Packet b = test::make_packet(45, 2);
  b.id = id_for(v, 4);
  const Frames fa = encode(v, a, 7);
  const Frames fb = encode(v, b, 7);
  Packet out;
  int got = 0;
  for (std::size_t k = 0; k < std::max(fa.n, fb.n); ++k) {
    if (k < fa.n && r.push(fa.f[k], 0, out) == Status::Ok) {
      EXPECT_TRUE(test::same_payload(out, a));
      ++got;
    }
    if (k < fb.n && r.push(fb.f[k], 0, out) == Status::Ok) {
      EXPECT_TRUE(test::same_payload(out, b));
      ++got;
    }
  }
  EXPECT_EQ(got, 2);
  EXPECT_EQ(c.frame_errors, 0u);
}

TEST_P(BothVersions, PoolExhaustionDropsCountsAndRecoversAfterTimeout) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<2> r(v, c, 1000u);
  Packet out;
  Frames fr[3];
  for (std::uint16_t i = 0; i < 3; ++i) {
    Packet p = test::make_packet(30, static_cast<std::uint8_t>(i));
    p.id = id_for(v, static_cast<std::uint16_t>(i + 1));
    fr[i] = encode(v, p, i);
  }
  EXPECT_EQ(r.push(fr[0].f[0], 0, out), Status::NotReady);
  EXPECT_EQ(r.push(fr[1].f[0], 10, out), Status::NotReady);
  EXPECT_EQ(r.push(fr[2].f[0], 20, out), Status::NoResource);
  EXPECT_EQ(c.pool_exhausted, 1u);
  EXPECT_EQ(r.push(fr[2].f[1], 30, out), Status::InvalidArgument);  // orphan
  EXPECT_EQ(r.free_slots(), 0u);
  // After the timeout both stale slots are reclaimed and the third sender gets through.
  for (std::size_t k = 0; k < fr[2].n; ++k) {
    const Status s = r.push(fr[2].f[k], 5000, out);
    EXPECT_EQ(s, k + 1 == fr[2].n ? Status::Ok : Status::NotReady);
  }
  EXPECT_EQ(c.timeouts, 2u);
  EXPECT_EQ(c.rx_packets, 1u);
  EXPECT_EQ(r.free_slots(), 2u);
}

TEST_P(BothVersions, DlcAboveEightIsRejectedAndKillsThePacket) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<2> r(v, c);
  Packet p = test::make_packet(40);
  p.id = id_for(v, 2);
  Frames fr = encode(v, p);
  Packet out;
  EXPECT_EQ(r.push(fr.f[0], 0, out), Status::NotReady);
  hal::CanFrame bad = fr.f[1];
  bad.dlc = 9;
  EXPECT_EQ(r.push(bad, 0, out), Status::OutOfRange);
  EXPECT_EQ(c.overflows, 1u);
  EXPECT_EQ(c.drops, 1u);
  for (std::size_t k = 1; k < fr.n; ++k) {
    EXPECT_NE(r.push(fr.f[k], 0, out), Status::Ok);
  }
  EXPECT_EQ(c.rx_packets, 0u);
}

TEST_P(BothVersions, ExtraFrameAfterCompletionIsAnOrphan) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<2> r(v, c);
  Packet p = test::make_packet(20);
  p.id = id_for(v, 2);
  Frames fr = encode(v, p);
  Packet out;
  for (std::size_t k = 0; k < fr.n; ++k) (void)r.push(fr.f[k], 0, out);
  EXPECT_EQ(c.rx_packets, 1u);
  EXPECT_EQ(r.push(fr.f[fr.n - 1], 0, out), Status::InvalidArgument);
  EXPECT_EQ(c.frame_errors, 1u);
}

TEST_P(BothVersions, ShortBeginIsRejected) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<2> r(v, c);
  Packet p = test::make_packet(20);
  p.id = id_for(v, 2);
  Frames fr = encode(v, p);
  fr.f[0].dlc = 3;
  Packet out;
  EXPECT_EQ(r.push(fr.f[0], 0, out), Status::InvalidArgument);
  EXPECT_EQ(c.frame_errors, 1u);
  EXPECT_EQ(r.free_slots(), 2u);
}

// Arbitrary frames (random ids in a narrow key space so that frames collide with partial
// packets, DLC 0..15, random data): the reassembler must stay within its pool (ASan/UBSan
// watch the memory), account for every frame, and only deliver packets within the MTU.
TEST_P(BothVersions, RandomFramesKeepThePoolConsistent) {
  const Version v = GetParam();
  IfCounters c;
  Reassembler<3> r(v, c, 2000u);
  std::mt19937 rng(7u);
  std::uint32_t delivered = 0;
  for (std::uint32_t i = 0; i < 100000u; ++i) {
    hal::CanFrame f;
    // Key bits from a handful of values, type/remain/counter bits random.
    const std::uint32_t key = v == Version::V1 ? cfp1::make_id(rng() % 2, 3, 0, 0, rng() % 3)
                                               : cfp2::make_id(1, 3, rng() % 3, 0, 0, false, false);
    const std::uint32_t noise = v == Version::V1 ? (rng() & ~cfp1::kConnMask & 0x1FFFFFFFu)
                                                 : (rng() & ~cfp2::kConnMask & 0x1FFFFFFFu);
    f.id = key | noise;
    f.dlc = static_cast<std::uint8_t>(rng() % 16);
    for (auto& b : f.data) b = static_cast<std::uint8_t>(rng());
    Packet out;
    if (r.push(f, i * 100u, out) == Status::Ok) {
      ASSERT_LE(out.length, kMtu);
      ++delivered;
    }
    ASSERT_LE(r.free_slots(), 3u);
  }
  EXPECT_EQ(c.rx_frames, 100000u);
  EXPECT_EQ(c.rx_packets, delivered);
  EXPECT_GT(c.frame_errors + c.overflows, 10000u);
}

INSTANTIATE_TEST_SUITE_P(Cfp, BothVersions, ::testing::Values(Version::V1, Version::V2));

TEST(Cfp1Reassembly, LengthAboveMtuIsRejected) {
  IfCounters c;
  Reassembler<2> r(Version::V1, c);
  Packet p = test::make_packet(10);
  p.id = id_for(Version::V1, 1);
  Frames fr = encode(Version::V1, p);
  fr.f[0].data[4] = 0x01;  // announce 0x010A = 266 bytes
  Packet out;
  EXPECT_EQ(r.push(fr.f[0], 0, out), Status::OutOfRange);
  EXPECT_EQ(c.overflows, 1u);
  EXPECT_EQ(r.free_slots(), 2u);
}

TEST(Cfp1Reassembly, MoreDataThanAnnouncedIsRejected) {
  IfCounters c;
  Reassembler<2> r(Version::V1, c);
  Packet p = test::make_packet(12);  // 2 + 8 + 2
  p.id = id_for(Version::V1, 1);
  Frames fr = encode(Version::V1, p);
  ASSERT_EQ(fr.n, 3u);
  Packet out;
  EXPECT_EQ(r.push(fr.f[0], 0, out), Status::NotReady);
  EXPECT_EQ(r.push(fr.f[1], 0, out), Status::NotReady);
  hal::CanFrame last = fr.f[2];
  last.dlc = 8;  // 6 bytes more than the length field allows
  EXPECT_EQ(r.push(last, 0, out), Status::OutOfRange);
  EXPECT_EQ(c.overflows, 1u);
  EXPECT_EQ(c.rx_packets, 0u);
}

TEST(Cfp1Reassembly, RemainInconsistentWithLengthIsRejected) {
  IfCounters c;
  Reassembler<2> r(Version::V1, c);
  Packet p = test::make_packet(12);
  p.id = id_for(Version::V1, 1);
  Frames fr = encode(Version::V1, p);
  fr.f[0].id = cfp1::make_id(1, 9, 0, 200, 0);  // claims 201 frames for 12 bytes
  Packet out;
  EXPECT_EQ(r.push(fr.f[0], 0, out), Status::InvalidArgument);
  EXPECT_EQ(c.frame_errors, 1u);
}

TEST(Cfp1Reassembly, MoreFramesInAnyOrderAfterBeginAreDelivered) {
  IfCounters c;
  Reassembler<2> r(Version::V1, c);
  Packet p = test::make_packet(200, 5);
  p.id = id_for(Version::V1, 6);
  Frames fr = encode(Version::V1, p, 99);
  std::mt19937 rng(1234);
  std::shuffle(fr.f + 1, fr.f + fr.n, rng);
  Packet out;
  Status last = Status::NotReady;
  for (std::size_t k = 0; k < fr.n; ++k) last = r.push(fr.f[k], 0, out);
  ASSERT_EQ(last, Status::Ok);
  EXPECT_TRUE(test::same_payload(out, p));
}

TEST(Cfp1Reassembly, IdenticalRepeatIsIgnoredDifferentRepeatDrops) {
  IfCounters c;
  Reassembler<2> r(Version::V1, c);
  Packet p = test::make_packet(30);
  p.id = id_for(Version::V1, 6);
  Frames fr = encode(Version::V1, p);
  Packet out;
  EXPECT_EQ(r.push(fr.f[0], 0, out), Status::NotReady);
  EXPECT_EQ(r.push(fr.f[1], 0, out), Status::NotReady);
  EXPECT_EQ(r.push(fr.f[1], 0, out), Status::NotReady);  // CAN double reception
  hal::CanFrame evil = fr.f[2];
  EXPECT_EQ(r.push(fr.f[2], 0, out), Status::NotReady);
  evil.data[0] ^= 0xFF;
  EXPECT_EQ(r.push(evil, 0, out), Status::InvalidArgument);
  EXPECT_EQ(c.drops, 1u);
}

TEST(Cfp2Reassembly, SwappedFragmentsAreDroppedAndCounted) {
  IfCounters c;
  Reassembler<2> r(Version::V2, c);
  Packet p = test::make_packet(36, 3);  // 5 frames
  p.id = id_for(Version::V2, 6);
  Frames fr = encode(Version::V2, p);
  std::swap(fr.f[2], fr.f[3]);
  Packet out;
  for (std::size_t k = 0; k < fr.n; ++k) EXPECT_NE(r.push(fr.f[k], 0, out), Status::Ok);
  EXPECT_EQ(c.rx_packets, 0u);
  EXPECT_EQ(c.drops, 1u);
  EXPECT_GE(c.frame_errors, 1u);
}

TEST(Cfp2Reassembly, OverflowPastMtuIsRejected) {
  IfCounters c;
  Reassembler<2> r(Version::V2, c);
  Packet out;
  const std::uint32_t key_bits = 0;
  hal::CanFrame f;
  f.dlc = 8;
  f.id = cfp2::make_id(2, 5, 1, key_bits, 0, true, false);
  EXPECT_EQ(r.push(f, 0, out), Status::NotReady);
  Status s = Status::NotReady;
  std::size_t k = 1;
  for (; k < 40 && s == Status::NotReady; ++k) {
    f.id = cfp2::make_id(2, 5, 1, key_bits, static_cast<std::uint32_t>(k), false, false);
    s = r.push(f, 0, out);
  }
  EXPECT_EQ(s, Status::OutOfRange);
  EXPECT_EQ(k - 1, 32u);  // 4 + 31*8 = 252 fits, the 32nd fragment would reach 260
  EXPECT_EQ(c.overflows, 1u);
}

// Known CFP2 limitation (docs/CSP.md): the 3-bit fragment counter cannot see the loss of
// exactly 8 consecutive fragments, and there is no length field, so the packet arrives 64
// bytes short. The CSP CRC32 trailer is what catches it; packets longer than 68 bytes that
// matter should carry CSP_FCRC32.
TEST(Cfp2Reassembly, EightLostFragmentsNeedCrc32ToBeCaught) {
  IfCounters c;
  Reassembler<2> r(Version::V2, c);
  Packet p = test::make_packet(96, 4);  // 4 + 12*8 -> 13 frames
  p.id = id_for(Version::V2, 6);
  p.id.flags = flags::kCrc32;
  ASSERT_EQ(crc32_append(p), Status::Ok);  // 100 bytes on the wire
  Frames fr = encode(Version::V2, p);
  ASSERT_EQ(fr.n, 13u);
  Packet out;
  Status last = Status::NotReady;
  for (std::size_t k = 0; k < fr.n; ++k) {
    if (k >= 2 && k < 10) continue;  // fragments 2..9 lost: counters 2..7,0,1
    last = r.push(fr.f[k], 0, out);
  }
  ASSERT_EQ(last, Status::Ok);  // CFP2 alone cannot tell
  EXPECT_EQ(out.length, 100u - 64u);
  EXPECT_EQ(crc32_verify(out, Version::V2), Status::Crc);  // the trailer does
}

// Randomised abuse of valid frame streams (drops, repeats, swaps, id/DLC bit flips; payload
// bytes untouched): whatever is delivered must be one of the packets that were sent.
TEST_P(BothVersions, MangledStreamsNeverDeliverACorruptPacket) {  // NOLINT
  const Version v = GetParam();
  IfCounters c;
  Reassembler<3> r(v, c, 50000u);
  std::mt19937 rng(20261213u);
  Packet sent[4];
  std::uint64_t now = 0;
  int delivered = 0;
  for (int round = 0; round < 3000; ++round) {
    hal::CanFrame stream[4 * kMaxFramesPerPacket];
    std::size_t n = 0;
    for (int s = 0; s < 4; ++s) {
      sent[s] = test::make_packet(static_cast<std::uint16_t>(rng() % (kMtu + 1)),
                                  static_cast<std::uint8_t>(rng()));
      sent[s].id = id_for(v, static_cast<std::uint16_t>(s + 1));
      const Frames fr = encode(v, sent[s], static_cast<std::uint16_t>(round));
      for (std::size_t k = 0; k < fr.n; ++k) stream[n++] = fr.f[k];
    }
    const std::size_t faults = rng() % 4;
    // CFP2 has no length field, so a flipped END bit or DLC would truncate or extend a
    // packet undetectably; on a real bus CAN's CRC-15 covers id and DLC. Only CFP v1 (length
    // + remain) is exposed to those flips; both see loss, repetition and reordering.
    const std::uint32_t kinds = v == Version::V1 ? 4u : 2u;
    for (std::size_t q = 0; q < faults; ++q) {
      const std::size_t i = rng() % n;
      switch (rng() % kinds) {
        case 0: stream[i] = stream[(i + 1) % n]; break;  // loss + repeat
        case 1: std::swap(stream[i], stream[(i + 1) % n]); break;
        case 2: stream[i].id ^= 1u << (rng() % 29); break;
        default: stream[i].dlc = static_cast<std::uint8_t>(rng() % 16); break;
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      Packet out;
      if (r.push(stream[k], now, out) == Status::Ok) {
        bool match = false;
        for (const Packet& s : sent) {
          match = match || (test::same_payload(out, s) && test::same_id(out.id, s.id));
        }
        ASSERT_TRUE(match) << "round " << round;
        ++delivered;
      }
    }
    now += 100000u;  // every leftover partial packet times out before the next round
  }
  EXPECT_GT(delivered, 8000);
}

}  // namespace
}  // namespace adcs::csp

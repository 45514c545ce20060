// SAMPLE capture: 1 s records for short captures, longer period when DURATION exceeds the
// capacity (Table H.1: 0000-6000 s), stops after DURATION.
#include <gtest/gtest.h>

#include "modes/sample_capture.hpp"

namespace adcs::modes {
namespace {

std::uint8_t p[kLogPayload]{};

template <std::size_t N>
std::size_t run(SampleCapture<N>& c, std::uint64_t t0_ms, std::uint64_t t1_ms) {
  std::size_t pushed = 0;
  for (std::uint64_t t = t0_ms; t <= t1_ms; t += 100) {  // 10 Hz caller
    if (c.due(t)) {
      p[0] = static_cast<std::uint8_t>(t / 1000u);
      c.push(p, t);
      ++pushed;
    }
  }
  return pushed;
}

TEST(SampleCapture, FiveSecondsAtOneHertz) {
  SampleCapture<16> c;
  c.start(5, 10000);
  EXPECT_EQ(c.period_ms(), 1000u);
  EXPECT_EQ(run(c, 10000, 30000), 5u);  // t = 10..14 s, then the capture ends
  EXPECT_FALSE(c.active());
  EXPECT_EQ(c.at(0).payload[0], 10u);
  EXPECT_EQ(c.at(4).payload[0], 14u);
  EXPECT_EQ(c.at(4).seq, 5u);
}

TEST(SampleCapture, LongCaptureIsDecimatedToFit) {
  SampleCapture<16> c;
  c.start(6000, 0);  // Table H.1 maximum
  EXPECT_EQ(c.period_ms(), 375000u);  // ceil(6000 / 16) s
  EXPECT_EQ(run(c, 0, 7000000), 16u);
  EXPECT_EQ(c.count(), 16u);
}

TEST(SampleCapture, ZeroStopsAndRestartEmpties) {
  SampleCapture<16> c;
  c.start(3, 0);
  EXPECT_EQ(run(c, 0, 500), 1u);
  c.start(0, 600);
  EXPECT_FALSE(c.active());
  EXPECT_EQ(c.count(), 0u);
  EXPECT_FALSE(c.due(700));
}

}  // namespace
}  // namespace adcs::modes

// The node's 22-byte record (host_sim/node/log_wire.hpp): every field round-trips, incl. a
// negative rate and the u16 counters' top values.
#include "host_sim/node/log_wire.hpp"

namespace adcs::node {
namespace {

// A known LogInputs pattern, ten samples at 10 Hz, through encode_block/decode_block.
TEST(LogWire, BlockOfTenSamplesRoundTrips) {
  LogBlock b;
  begin_block(b, 4000000123u, 1765670400u, 100u);  // 2025-12-14 00:00:00 UTC
  LogInputs in;
  for (int s = 0; s < 10; ++s) {
    for (int u = 0; u < 2; ++u) {
      for (int k = 0; k < 3; ++k) in.mag_counts[u][k] = static_cast<std::int16_t>(1000 * (u + 1) * (k - 1) + 7 * s);
    }
    in.mag_valid[0] = true;
    in.mag_valid[1] = s != 3;  // unit 1 missing in sample 3
    add_sample(b, in, static_cast<std::uint8_t>(s == 9 ? 6 : 2), true, true);
  }
  // Latest-sample fields: q = -(0.5, 0.5, -0.5, 0.5) (w < 0, stored as +q), omega, dipole.
  in.q_BN_q15[0] = -16384; in.q_BN_q15[1] = -16384; in.q_BN_q15[2] = 16384; in.q_BN_q15[3] = -16384;
  in.omega_BN_B_mdps[0] = -32000; in.omega_BN_B_mdps[1] = 1; in.omega_BN_B_mdps[2] = 720;
  in.dipole_e4Am2[0] = 2000; in.dipole_e4Am2[1] = -2000; in.dipole_e4Am2[2] = 0;
  in.faults = 0x05; in.est_valid = true;
  LogBlock full = b;
  full.n = 9;
  add_sample(full, in, 6, true, true);  // sample 9 again with the estimate
  add_sample(full, in, 6, true, true);  // block full: ignored
  std::uint8_t p[modes::kLogPayload];
  encode_block(full, p);
  EXPECT_EQ(p[0], 0xEEu);  // 4000000123 = 0xEE6B287B, big-endian
  EXPECT_EQ(p[3], 0x7Bu);
  const LogBlock g = decode_block(p);
  EXPECT_EQ(g.uptime_ms, 4000000123u);
  EXPECT_EQ(g.unix_s, 1765670400u);
  EXPECT_EQ(g.period_ms, 100u);
  EXPECT_EQ(g.n, 10u);
  EXPECT_EQ(g.mode, 6u);
  EXPECT_EQ(g.faults, 0x05u);
  EXPECT_TRUE(g.rate_valid && g.time_valid && g.est_valid);
  EXPECT_EQ(g.q_BN_q15[0], 16381);  // floor(sqrt(32767^2 - 3 * 16384^2)) = floor(16381.99991)
  EXPECT_EQ(g.q_BN_q15[1], 16384);
  EXPECT_EQ(g.q_BN_q15[2], -16384);
  EXPECT_EQ(g.q_BN_q15[3], 16384);
  EXPECT_EQ(g.omega_BN_B_mdps[0], -32000);
  EXPECT_EQ(g.omega_BN_B_mdps[1], 1);
  EXPECT_EQ(g.omega_BN_B_mdps[2], 720);
  EXPECT_EQ(g.dipole_e4Am2[0], 2000);
  EXPECT_EQ(g.dipole_e4Am2[1], -2000);
  for (int s = 0; s < 10; ++s) {
    for (int u = 0; u < 2; ++u) {
      for (int k = 0; k < 3; ++k) {
        const int want = u == 1 && s == 3 ? kMagInvalid : 1000 * (u + 1) * (k - 1) + 7 * s;
        EXPECT_EQ(g.mag_counts[s][u][k], want) << s << " " << u << " " << k;
      }
    }
  }
}

TEST(LogWire, CapacityHoldsOneOrbit) {
  // H.2.4, 4 KiB sectors, one sector lost to the re-opened head: 317 x 25 x 10 at ADCS1.
  EXPECT_EQ(log_capacity_records(1300000u, 4096u, kLogBlockMax), 79250u);  // >= 59 000 (5900 s x 10 Hz)
  EXPECT_EQ(log_capacity_records(1000000u, 4096u, 1u), 6100u);             // >= 5900 (5900 s x 1 Hz)
  EXPECT_EQ(kLogReplyHeader + kLogPerReply * kLogWireRecord, 166u);        // <= CSP MTU 256
}

}  // namespace
}  // namespace adcs::node

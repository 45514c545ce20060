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

TEST(LogWire, RecordRoundTrips) {
  LogFields f;
  f.uptime_ms = 4000000123u;
  f.unix_s = 1765670400u;  // 2025-12-14 00:00:00 UTC
  f.mode = 6;
  f.rate_valid = true;
  f.time_valid = true;
  f.omega_mdps = -720000;  // -720 deg/s
  f.control_cycles = 0x89ABCDEFu;
  f.commands_accepted = 65535;
  f.boot_count = 40000;
  std::uint8_t p[modes::kLogPayload];
  encode_log(f, p);
  EXPECT_EQ(p[0], 0xEEu);  // 4000000123 = 0xEE6B287B, big-endian
  EXPECT_EQ(p[3], 0x7Bu);
  const LogFields g = decode_log(p);
  EXPECT_EQ(g.uptime_ms, f.uptime_ms);
  EXPECT_EQ(g.unix_s, f.unix_s);
  EXPECT_EQ(g.mode, 6);
  EXPECT_TRUE(g.rate_valid);
  EXPECT_TRUE(g.time_valid);
  EXPECT_EQ(g.omega_mdps, -720000);
  EXPECT_EQ(g.control_cycles, 0x89ABCDEFu);
  EXPECT_EQ(g.commands_accepted, 65535);
  EXPECT_EQ(g.boot_count, 40000);
  EXPECT_EQ(kLogReplyHeader + kLogPerReply * kLogWireRecord, 245u);  // <= CSP MTU 256
}

}  // namespace
}  // namespace adcs::node

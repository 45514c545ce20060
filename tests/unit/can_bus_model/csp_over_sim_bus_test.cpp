// Issue E deliverable 8 on the simulated 1 Mbit/s bus (simulated time, deterministic):
//  * bulk goodput of 256-byte packets with random payload, CSP v1 (CFP v1) and v2 (CFP2):
//    target >= 370 kbit/s; ceiling 2048 bits / (33 frames x 67 bits + 260..262 bytes x 8)
//    = 477 (v2) / 473 (v1) kbit/s without stuff bits;
//  * ping round trip when the node polls CSP once per 100 ms control slot
//    (firmware/common/board_app.hpp kControlPeriodUs): RTT <= slot + the request's and the
//    reply's bus time + the ground's 10 us polling step.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>

#include "can_protocol/can_interface.hpp"
#include "can_protocol/cfp.hpp"
#include "can_protocol/router.hpp"
#include "can_protocol/services.hpp"
#include "host_sim/bus/sim_can_bus.hpp"
#include "tests/support/verify.hpp"

namespace adcs::csp {
namespace {

constexpr std::uint16_t kAdcs = 4;
constexpr std::uint16_t kGround = 10;
constexpr std::uint64_t kStep_ns = 5000;        //!< [ns] polling step of the fast nodes
constexpr std::uint64_t kSlot_us = 100000;      //!< [us] = fw::kControlPeriodUs

Packet random_packet(Version v, std::mt19937& rng) {
  Packet p;
  p.id.prio = 2;
  p.id.src = kGround;
  p.id.dst = kAdcs;
  p.id.dport = 10;
  p.id.sport = 20;
  p.length = kMtu;
  for (auto& b : p.data) {
    b = static_cast<std::uint8_t>(rng());
  }
  (void)v;
  return p;
}

double goodput_kbit_s(Version v, std::size_t packets, double* stuff_fraction) {
  sim::SimCanBus bus;
  sim::SimCanEndpoint& ea = bus.attach("ground");
  sim::SimCanEndpoint& eb = bus.attach("adcs");
  CanInterface tx(ea, CanInterfaceConfig{v, kGround, false, kDefaultReassemblyTimeout_us, {}});
  CanInterface rx(eb, CanInterfaceConfig{v, kAdcs, false, kDefaultReassemblyTimeout_us, {}});
  std::mt19937 rng(20261213u);
  std::size_t sent = 0, got = 0;
  std::uint64_t t_ns = 0, t_last_ns = 0;
  Packet expect[2];
  while (got < packets && t_ns < 10000000000ull) {
    if (sent < packets && ea.tx_pending() + kMaxFramesPerPacket <= bus.config().tx_depth) {
      Packet p = random_packet(v, rng);
      expect[sent % 2] = p;
      EXPECT_EQ(tx.transmit(p, kNoVia), Status::Ok);
      ++sent;
    }
    t_ns += kStep_ns;
    bus.advance_to(t_ns);
    Packet out;
    while (rx.poll(t_ns / 1000u, out) == Status::Ok) {
      EXPECT_EQ(out.length, kMtu);
      EXPECT_EQ(std::memcmp(out.data, expect[got % 2].data, kMtu), 0);
      ++got;
      t_last_ns = t_ns;
    }
  }
  EXPECT_EQ(got, packets);
  EXPECT_EQ(rx.counters().drops, 0u);
  *stuff_fraction = static_cast<double>(bus.stats().stuff_bits) /
                    static_cast<double>(bus.stats().bits);
  return static_cast<double>(packets * kMtu * 8u) / (static_cast<double>(t_last_ns) * 1e-9) /
         1000.0;
}

class Bench : public ::testing::TestWithParam<Version> {};

TEST_P(Bench, BulkGoodputOf256BytePacketsAtOneMbit) {
  const Version v = GetParam();
  double stuff = 0.0;
  const std::size_t n = test::scaled<std::size_t>(50, 500);
  const double kbit_s = goodput_kbit_s(v, n, &stuff);
  // Ceiling without stuff bits (see header): 477.3 (v2) / 473.7 (v1) kbit/s.
  const double ceiling = v == Version::V2 ? 2048.0 / 4.291 : 2048.0 / 4.323;
  std::printf("goodput v%d: %.1f kbit/s over %zu packets (ceiling %.1f, stuff bits %.2f %%)\n",
              static_cast<int>(v), kbit_s, n, ceiling, 100.0 * stuff);
  test::report(v == Version::V1 ? "E.bench.goodput_v1_kbit_s" : "E.bench.goodput_v2_kbit_s",
               kbit_s, "kbit/s", ">= 370", kbit_s >= 370.0);
  EXPECT_GE(kbit_s, 370.0);
  EXPECT_LE(kbit_s, ceiling);
}

class NullSystem final : public SystemControl {
 public:
  void request_reboot() override {}
  void request_shutdown() override {}
  std::uint32_t memfree_bytes() const override { return 0; }
  std::uint32_t buffers_free() const override { return 0; }
  std::size_t task_list(char*, std::size_t) const override { return 0; }
};

TEST_P(Bench, PingRoundTripIsBoundedBySlotPlusBusTime) {
  const Version v = GetParam();
  sim::SimCanBus bus;
  sim::SimCanEndpoint& eg = bus.attach("ground");
  sim::SimCanEndpoint& ea = bus.attach("adcs");
  NullSystem sys;
  Services services(IdentInfo{}, sys);
  CanInterface gif(eg, CanInterfaceConfig{v, kGround, false, kDefaultReassemblyTimeout_us, {}});
  CanInterface aif(ea, CanInterfaceConfig{v, kAdcs, false, kDefaultReassemblyTimeout_us, {}});
  Router ground(RouterConfig{v, kGround, {}, false, 10000000u}, gif.sink(), nullptr);
  Router adcs(RouterConfig{v, kAdcs, {}, true, 10000000u}, aif.sink(), &services);
  Socket reply_sock;
  ASSERT_EQ(ground.bind(20, reply_sock), Status::Ok);
  std::mt19937 rng(7u);
  std::uint64_t t_ns = 0, max_rtt_ns = 0, min_rtt_ns = UINT64_MAX, max_bound_ns = 0;
  const int pings = 20;
  for (int k = 0; k < pings; ++k) {
    // Issue the ping at a random phase of the node's slot grid.
    t_ns += 1000000u + (rng() % 20000u) * kStep_ns;  // slot is 20000 steps
    bus.advance_to(t_ns);
    const std::uint64_t t0 = t_ns;
    const std::uint64_t busy0 = bus.stats().busy_ns;
    Packet ping;
    ping.id = CspId{2, kGround, kAdcs, port::kPing, 20, 0};
    ping.length = 32;
    for (std::size_t i = 0; i < 32; ++i) {
      ping.data[i] = static_cast<std::uint8_t>(k + i);
    }
    ASSERT_EQ(ground.sendto(ping), Status::Ok);
    bool answered = false;
    while (!answered && t_ns < t0 + 2u * kSlot_us * 1000u) {
      t_ns += kStep_ns;
      bus.advance_to(t_ns);
      Packet p;
      if (t_ns % (kSlot_us * 1000u) == 0u) {  // the node's control slot
        while (aif.poll(t_ns / 1000u, p) == Status::Ok) {
          (void)adcs.input(p, t_ns / 1000u, aif.counters());
        }
      }
      while (gif.poll(t_ns / 1000u, p) == Status::Ok) {
        (void)ground.input(p, t_ns / 1000u, gif.counters());
      }
      Packet echo;
      if (reply_sock.recv(echo)) {
        EXPECT_EQ(echo.length, 32u);
        EXPECT_EQ(echo.data[31], static_cast<std::uint8_t>(k + 31));
        answered = true;
      }
    }
    ASSERT_TRUE(answered) << "ping " << k;
    const std::uint64_t rtt = t_ns - t0;
    const std::uint64_t bus_ns = bus.stats().busy_ns - busy0;  // request + reply frames
    const std::uint64_t bound = kSlot_us * 1000u + bus_ns + kStep_ns;
    EXPECT_LE(rtt, bound) << "ping " << k;
    max_rtt_ns = rtt > max_rtt_ns ? rtt : max_rtt_ns;
    min_rtt_ns = rtt < min_rtt_ns ? rtt : min_rtt_ns;
    max_bound_ns = bound > max_bound_ns ? bound : max_bound_ns;
  }
  std::printf("ping v%d (32 bytes, 5+5 frames): RTT min %.3f ms, max %.3f ms, bound %.3f ms\n",
              static_cast<int>(v), min_rtt_ns * 1e-6, max_rtt_ns * 1e-6, max_bound_ns * 1e-6);
  test::report(v == Version::V1 ? "E.bench.ping_rtt_v1_ms" : "E.bench.ping_rtt_v2_ms",
               static_cast<double>(max_rtt_ns) * 1e-6, "ms max",
               "<= 100 ms slot + bus time of request and reply", max_rtt_ns <= max_bound_ns);
}

std::string version_name(const ::testing::TestParamInfo<Version>& p) {
  return p.param == Version::V1 ? "V1" : "V2";
}
INSTANTIATE_TEST_SUITE_P(Csp, Bench, ::testing::Values(Version::V1, Version::V2), version_name);

}  // namespace
}  // namespace adcs::csp

// Simulated CAN bus: frame timing, arbitration by identifier, delivery rules, queues.
// Expected times are the oracle's bit counts (frame_bits_vectors.inc) at the bitrate.
#include <gtest/gtest.h>

#include "host_sim/bus/can_bit_timing.hpp"
#include "host_sim/bus/sim_can_bus.hpp"

namespace adcs::sim {
namespace {

hal::CanFrame frame(std::uint32_t id, std::uint8_t dlc, std::uint8_t fill = 0x55) {
  hal::CanFrame f;
  f.id = id;
  f.dlc = dlc;
  for (int i = 0; i < 8; ++i) {
    f.data[i] = fill;
  }
  return f;
}

TEST(SimCanBus, FrameArrivesAtEndOfEofAndBusFreesAfterIntermission) {
  SimCanBus bus;  // 1 Mbit/s: 1 bit = 1000 ns
  SimCanEndpoint& a = bus.attach("a");
  SimCanEndpoint& b = bus.attach("b");
  // Oracle vector 3: id 0x0A2806A5, 8 bytes 94 50 68 01 00 0A 00 01 -> 141 bits.
  hal::CanFrame f = frame(0x0A2806A5, 8);
  const std::uint8_t d[8] = {0x94, 0x50, 0x68, 0x01, 0x00, 0x0A, 0x00, 0x01};
  for (int i = 0; i < 8; ++i) {
    f.data[i] = d[i];
  }
  ASSERT_EQ(a.send(f), Status::Ok);
  bus.advance_to(137999);  // EOF ends at (141 - 3) us
  hal::CanFrame got;
  EXPECT_EQ(b.receive(got), Status::NotReady);
  bus.advance_to(138000);
  ASSERT_EQ(b.receive(got), Status::Ok);
  EXPECT_EQ(got.id, f.id);
  EXPECT_EQ(bus.idle_at_ns(), 141000u);
  EXPECT_EQ(a.receive(got), Status::NotReady);  // no receive-own-messages
  EXPECT_EQ(bus.stats().bits, 141u);
  EXPECT_EQ(bus.stats().stuff_bits, 10u);
}

TEST(SimCanBus, LowestIdentifierWinsArbitration) {
  SimCanBus bus;
  SimCanEndpoint& a = bus.attach("a");
  SimCanEndpoint& b = bus.attach("b");
  SimCanEndpoint& c = bus.attach("c");
  SimCanEndpoint& mon = bus.attach("monitor");
  ASSERT_EQ(a.send(frame(0x300, 1)), Status::Ok);
  ASSERT_EQ(b.send(frame(0x100, 1)), Status::Ok);
  ASSERT_EQ(c.send(frame(0x200, 1)), Status::Ok);
  bus.advance_to(10000000);
  hal::CanFrame got;
  std::uint32_t order[3] = {};
  for (auto& o : order) {
    ASSERT_EQ(mon.receive(got), Status::Ok);
    o = got.id;
  }
  EXPECT_EQ(order[0], 0x100u);
  EXPECT_EQ(order[1], 0x200u);
  EXPECT_EQ(order[2], 0x300u);
  EXPECT_EQ(bus.stats().arbitrations_lost, 2u + 1u);  // 3 contenders, then 2
}

TEST(SimCanBus, LaterLowIdWaitsForFrameInProgress) {
  SimCanBus bus;
  SimCanEndpoint& a = bus.attach("a");
  SimCanEndpoint& b = bus.attach("b");
  SimCanEndpoint& mon = bus.attach("monitor");
  const hal::CanFrame slow = frame(0x1FFFFFFF, 8, 0xFF);  // oracle vector 2: 149 bits
  ASSERT_EQ(a.send(slow), Status::Ok);
  bus.advance_to(5000);  // a's frame is on the wire
  ASSERT_EQ(b.send(frame(0x1, 0)), Status::Ok);
  bus.advance_to(1000000);
  hal::CanFrame got;
  ASSERT_EQ(mon.receive(got), Status::Ok);
  EXPECT_EQ(got.id, 0x1FFFFFFFu);
  ASSERT_EQ(mon.receive(got), Status::Ok);
  EXPECT_EQ(got.id, 0x1u);
  // b starts at 149 us; its frame (id 1, dlc 0) is exact-stuffed by can_frame_bits.
  const std::uint64_t b_bits = can_frame_bits(frame(0x1, 0)).total;
  EXPECT_EQ(bus.idle_at_ns(), (149u + b_bits) * 1000u);
}

TEST(SimCanBus, BitrateScalesTimeAndWorstCaseOption) {
  SimCanBusConfig cfg;
  cfg.bitrate_bps = 250000;
  cfg.worst_case_stuffing = true;
  SimCanBus bus(cfg);
  SimCanEndpoint& a = bus.attach("a");
  bus.attach("b");
  ASSERT_EQ(a.send(frame(0x42, 8)), Status::Ok);
  bus.advance_to(1000000);
  EXPECT_EQ(bus.idle_at_ns(), 160u * 4000u);  // 160 bits at 4 us
  EXPECT_EQ(bus.frame_time_ns(frame(0x42, 0)), 80u * 4000u);
}

TEST(SimCanBus, QueuesAreBoundedAndCounted) {
  SimCanBusConfig cfg;
  cfg.tx_depth = 3;
  cfg.rx_depth = 2;
  SimCanBus bus(cfg);
  SimCanEndpoint& a = bus.attach("a");
  SimCanEndpoint& b = bus.attach("b");
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(a.send(frame(0x10u + static_cast<std::uint32_t>(i), 2)), Status::Ok);
  }
  EXPECT_EQ(a.send(frame(0x20, 2)), Status::Busy);
  EXPECT_EQ(a.send(frame(0x20000000, 2)), Status::InvalidArgument);
  hal::CanFrame big = frame(0x20, 2);
  big.dlc = 9;
  EXPECT_EQ(a.send(big), Status::InvalidArgument);
  bus.advance_to(1000000);
  EXPECT_EQ(a.tx_frames(), 3u);
  EXPECT_EQ(b.rx_pending(), 2u);
  EXPECT_EQ(b.rx_overflows(), 1u);
}

TEST(SimCanBus, BusOffRefusesAndReports) {
  SimCanBus bus;
  SimCanEndpoint& a = bus.attach("a");
  a.set_bus_off(true);
  EXPECT_EQ(a.send(frame(1, 0)), Status::Io);
  EXPECT_EQ(a.error_counters().state, hal::CanBusState::BusOff);
  a.set_bus_off(false);
  EXPECT_EQ(a.send(frame(1, 0)), Status::Ok);
}

}  // namespace
}  // namespace adcs::sim

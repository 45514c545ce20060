// Bus-off / error-passive supervision and the CAN interface around it.
#include <gtest/gtest.h>

#include "can_protocol/bus_monitor.hpp"
#include "can_protocol/can_interface.hpp"
#include "fake_can.hpp"
#include "test_util.hpp"

namespace adcs::csp {
namespace {

hal::CanErrorCounters state(hal::CanBusState s, std::uint8_t tec = 0) {
  hal::CanErrorCounters e;
  e.state = s;
  e.tec = tec;
  return e;
}

TEST(BusMonitor, RecoveryAfterConfiguredDelayAndRetryWhileStillOff) {
  BusMonitor m(BusMonitorConfig{100000u, 3u, 10000000u});
  IfCounters c;
  EXPECT_FALSE(m.update(state(hal::CanBusState::ErrorActive), 0, c));
  EXPECT_FALSE(m.update(state(hal::CanBusState::BusOff, 255), 1000, c));
  EXPECT_EQ(m.health(), BusHealth::BusOff);
  EXPECT_EQ(c.busoff_events, 1u);
  EXPECT_FALSE(m.update(state(hal::CanBusState::BusOff), 100999, c));  // 99.999 ms
  EXPECT_TRUE(m.update(state(hal::CanBusState::BusOff), 101000, c));   // 100 ms
  EXPECT_EQ(m.health(), BusHealth::Recovering);
  EXPECT_FALSE(m.update(state(hal::CanBusState::BusOff), 150000, c));
  EXPECT_TRUE(m.update(state(hal::CanBusState::BusOff), 201000, c));  // retry
  EXPECT_EQ(c.recoveries, 2u);
  EXPECT_EQ(c.busoff_events, 1u);  // still the same bus-off episode
  EXPECT_FALSE(m.update(state(hal::CanBusState::ErrorActive), 202000, c));
  EXPECT_EQ(m.health(), BusHealth::Active);
  EXPECT_FALSE(m.escalated());
}

TEST(BusMonitor, RepeatedBusOffsEscalateAndQuietPeriodResetsTheRun) {
  BusMonitor m(BusMonitorConfig{1000u, 3u, 5000000u});
  IfCounters c;
  std::uint64_t t = 0;
  for (int i = 0; i < 2; ++i) {
    (void)m.update(state(hal::CanBusState::BusOff), t += 10, c);
    (void)m.update(state(hal::CanBusState::ErrorActive), t += 2000, c);
  }
  EXPECT_EQ(m.busoffs_in_a_row(), 2u);
  EXPECT_FALSE(m.escalated());
  // Quiet for the stable period: the run restarts.
  (void)m.update(state(hal::CanBusState::ErrorActive), t += 5000000, c);
  EXPECT_EQ(m.busoffs_in_a_row(), 0u);
  for (int i = 0; i < 3; ++i) {
    (void)m.update(state(hal::CanBusState::BusOff), t += 10, c);
    (void)m.update(state(hal::CanBusState::ErrorActive), t += 2000, c);
  }
  EXPECT_TRUE(m.escalated());
  EXPECT_EQ(c.busoff_events, 5u);
  // Escalation is latched until FDIR clears it.
  (void)m.update(state(hal::CanBusState::ErrorActive), t += 50000000, c);
  EXPECT_TRUE(m.escalated());
  m.clear_escalation();
  EXPECT_FALSE(m.escalated());
}

TEST(BusMonitor, ErrorPassiveTransitionsAreCounted) {
  BusMonitor m;
  IfCounters c;
  (void)m.update(state(hal::CanBusState::ErrorPassive, 130), 0, c);
  (void)m.update(state(hal::CanBusState::ErrorPassive, 140), 10, c);
  EXPECT_EQ(m.health(), BusHealth::Passive);
  (void)m.update(state(hal::CanBusState::ErrorActive), 20, c);
  (void)m.update(state(hal::CanBusState::ErrorPassive, 128), 30, c);
  EXPECT_EQ(c.error_passive_events, 2u);
}

TEST(CanInterface, TickRequestsRecoveryAndTransmitRefusesWhileBusOff) {
  test::FakeCan can;
  CanInterfaceConfig cfg;
  cfg.version = Version::V2;
  cfg.address = 4;
  cfg.bus.recovery_delay_us = 1000;
  CanInterface ifc(can, cfg);
  can.ec.state = hal::CanBusState::BusOff;
  ifc.tick(0);
  Packet p = test::make_packet(10);
  p.id = CspId{2, 4, 10, 1, 2, 0};
  EXPECT_EQ(ifc.transmit(p, kNoVia), Status::Io);
  EXPECT_EQ(can.tx_n, 0u);
  ifc.tick(1000);
  EXPECT_EQ(can.recovery_requests, 1);
  can.ec.state = hal::CanBusState::ErrorActive;
  ifc.tick(2000);
  EXPECT_EQ(ifc.transmit(p, kNoVia), Status::Ok);
  EXPECT_EQ(can.tx_n, 2u);
  EXPECT_EQ(ifc.counters().tx_packets, 1u);
  EXPECT_EQ(ifc.counters().tx_errors, 1u);
}

TEST(CanInterface, ControllerQueueFullPartWayIsReportedAndCounted) {
  test::FakeCan can;
  CanInterfaceConfig cfg;
  cfg.version = Version::V1;
  cfg.address = 4;
  CanInterface ifc(can, cfg);
  can.tx_limit = 3;
  Packet p = test::make_packet(50);  // 7 frames
  p.id = CspId{2, 4, 10, 1, 2, 0};
  EXPECT_EQ(ifc.transmit(p, kNoVia), Status::Busy);
  EXPECT_EQ(ifc.counters().tx_frames, 3u);
  EXPECT_EQ(ifc.counters().tx_errors, 1u);
  EXPECT_EQ(ifc.counters().tx_packets, 0u);
}

TEST(CanInterface, V1ViaAndIdentifierIncrement) {
  test::FakeCan can;
  CanInterfaceConfig cfg;
  cfg.version = Version::V1;
  cfg.address = 4;
  CanInterface ifc(can, cfg);
  Packet p = test::make_packet(0);
  p.id = CspId{2, 4, 20, 1, 2, 0};
  ASSERT_EQ(ifc.transmit(p, 9), Status::Ok);
  ASSERT_EQ(ifc.transmit(p, kNoVia), Status::Ok);
  EXPECT_EQ(cfp1::dst(can.tx[0].id), 9u);   // next hop
  EXPECT_EQ(cfp1::dst(can.tx[1].id), 20u);  // direct
  EXPECT_EQ(cfp1::ident(can.tx[1].id), cfp1::ident(can.tx[0].id) + 1u);
  EXPECT_EQ(ifc.transmit(p, 40), Status::InvalidArgument);  // not a 5-bit address
}

TEST(CanInterface, FiltersOnCfpDestinationUnlessPromiscuous) {
  for (bool promisc : {false, true}) {
    test::FakeCan can;
    CanInterfaceConfig cfg;
    cfg.version = Version::V2;
    cfg.address = 4;
    cfg.promiscuous = promisc;
    CanInterface ifc(can, cfg);
    Packet p = test::make_packet(3);
    p.id = CspId{2, 10, 5, 1, 2, 0};
    hal::CanFrame f[kMaxFramesPerPacket];
    std::size_t n = 0;
    ASSERT_EQ(cfp2::encode(p, 10, 0, f, kMaxFramesPerPacket, n), Status::Ok);
    can.inject(f[0]);
    Packet out;
    EXPECT_EQ(ifc.poll(0, out), promisc ? Status::Ok : Status::NotReady);
  }
}

}  // namespace
}  // namespace adcs::csp

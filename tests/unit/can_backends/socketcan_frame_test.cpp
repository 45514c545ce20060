// hal::CanFrame <-> struct can_frame and error-frame mapping, as pure functions (these run
// on the build machine, whose kernel has no CAN). Reference: linux/can.h, linux/can/error.h
// (the literal values below are the kernel UAPI's, checked against the header first).
#include <gtest/gtest.h>
#include <linux/can/error.h>

#include "hal/host/can/socketcan_frame.hpp"

namespace adcs::hal {
namespace {

TEST(SocketCanFrame, UapiConstantsAreTheDocumentedOnes) {
  EXPECT_EQ(CAN_EFF_FLAG, 0x80000000u);
  EXPECT_EQ(CAN_RTR_FLAG, 0x40000000u);
  EXPECT_EQ(CAN_ERR_FLAG, 0x20000000u);
  EXPECT_EQ(CAN_ERR_BUSOFF, 0x40u);
  EXPECT_EQ(CAN_ERR_CRTL, 0x04u);
  EXPECT_EQ(CAN_ERR_CRTL_TX_PASSIVE, 0x20);
  EXPECT_EQ(CAN_ERR_CNT, 0x200u);
  EXPECT_EQ(sizeof(can_frame), 16u);
}

TEST(SocketCanFrame, ToSocketCanSetsEffFlagAndZeroesUnusedData) {
  CanFrame f{};
  f.id = 0x1ABCDE12;
  f.dlc = 3;
  f.data[0] = 0x11;
  f.data[1] = 0x22;
  f.data[2] = 0x33;
  f.data[3] = 0x99;  // beyond dlc: must not leak onto the bus
  can_frame out{};
  ASSERT_EQ(to_socketcan(f, out), Status::Ok);
  EXPECT_EQ(out.can_id, 0x9ABCDE12u);
  EXPECT_EQ(out.len, 3);
  EXPECT_EQ(out.data[0], 0x11);
  EXPECT_EQ(out.data[2], 0x33);
  for (int i = 3; i < 8; ++i) EXPECT_EQ(out.data[i], 0) << i;
}

TEST(SocketCanFrame, ToSocketCanRejectsOutOfDomainFrames) {
  can_frame out{};
  CanFrame f{};
  f.id = 0x20000000;  // 30 bits
  EXPECT_EQ(to_socketcan(f, out), Status::InvalidArgument);
  f.id = 0x1FFFFFFF;
  f.dlc = 9;
  EXPECT_EQ(to_socketcan(f, out), Status::InvalidArgument);
  f.dlc = 8;
  EXPECT_EQ(to_socketcan(f, out), Status::Ok);
  EXPECT_EQ(out.can_id, 0x9FFFFFFFu);
}

TEST(SocketCanFrame, RoundTripPreservesIdDlcAndData) {
  const std::uint32_t ids[] = {0u, 1u, 0x123u, 0x7FFu, 0x800u, 0x10203040u, 0x1FFFFFFFu};
  for (std::uint8_t dlc = 0; dlc <= 8; ++dlc) {
    for (const std::uint32_t id : ids) {
      CanFrame f{};
      f.id = id;
      f.dlc = dlc;
      for (int i = 0; i < dlc; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i + dlc);
      can_frame raw{};
      ASSERT_EQ(to_socketcan(f, raw), Status::Ok);
      EXPECT_EQ(classify(raw), SocketCanKind::ExtendedData);
      CanFrame back{};
      ASSERT_EQ(from_socketcan(raw, back), Status::Ok);
      EXPECT_EQ(back.id, id);
      EXPECT_EQ(back.dlc, dlc);
      for (int i = 0; i < 8; ++i) EXPECT_EQ(back.data[i], f.data[i]) << "id " << id << " i " << i;
    }
  }
}

TEST(SocketCanFrame, NonExtendedDataFramesAreNotDelivered) {
  can_frame raw{};
  raw.len = 2;
  CanFrame out{};
  out.id = 77;
  raw.can_id = 0x123;  // standard 11-bit
  EXPECT_EQ(classify(raw), SocketCanKind::StandardData);
  EXPECT_EQ(from_socketcan(raw, out), Status::Unsupported);
  raw.can_id = 0x123 | CAN_EFF_FLAG | CAN_RTR_FLAG;
  EXPECT_EQ(classify(raw), SocketCanKind::Remote);
  EXPECT_EQ(from_socketcan(raw, out), Status::Unsupported);
  raw.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  EXPECT_EQ(classify(raw), SocketCanKind::Error);
  EXPECT_EQ(from_socketcan(raw, out), Status::Unsupported);
  raw.can_id = 0x123 | CAN_EFF_FLAG;
  raw.len = 9;
  EXPECT_EQ(classify(raw), SocketCanKind::Malformed);
  EXPECT_EQ(from_socketcan(raw, out), Status::OutOfRange);
  EXPECT_EQ(out.id, 77u);  // untouched on failure
}

can_frame error_frame(canid_t cls, std::uint8_t crtl = 0) {
  can_frame e{};
  e.can_id = CAN_ERR_FLAG | cls;
  e.len = CAN_ERR_DLC;
  e.data[1] = crtl;
  return e;
}

TEST(SocketCanErrorFrames, ControllerPassiveAndRecovery) {
  CanErrorCounters c{};
  apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING), c);
  EXPECT_EQ(c.state, CanBusState::ErrorActive);  // warning is not a hal state
  apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE), c);
  EXPECT_EQ(c.state, CanBusState::ErrorPassive);
  apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), c);
  EXPECT_EQ(c.state, CanBusState::ErrorActive);
  apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE), c);
  EXPECT_EQ(c.state, CanBusState::ErrorPassive);
}

TEST(SocketCanErrorFrames, BusOffDominatesAndRestartClearsIt) {
  CanErrorCounters c{};
  apply_error_frame(error_frame(CAN_ERR_BUSOFF | CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), c);
  EXPECT_EQ(c.state, CanBusState::BusOff);
  apply_error_frame(error_frame(CAN_ERR_PROT), c);  // protocol error alone: state unchanged
  EXPECT_EQ(c.state, CanBusState::BusOff);
  apply_error_frame(error_frame(CAN_ERR_RESTARTED), c);
  EXPECT_EQ(c.state, CanBusState::ErrorActive);
}

TEST(SocketCanErrorFrames, CountersFromCanErrCnt) {
  CanErrorCounters c{};
  can_frame e = error_frame(CAN_ERR_CNT | CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE);
  e.data[6] = 135;  // TEC > 127: error passive (ISO 11898-1)
  e.data[7] = 12;
  apply_error_frame(e, c);
  EXPECT_EQ(c.tec, 135);
  EXPECT_EQ(c.rec, 12);
  EXPECT_EQ(c.state, CanBusState::ErrorPassive);
  // Without CAN_ERR_CNT the counters stay as last reported.
  apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), c);
  EXPECT_EQ(c.tec, 135);
  EXPECT_EQ(c.state, CanBusState::ErrorActive);
}

TEST(SocketCanErrorFrames, DataFramesDoNotChangeState) {
  CanErrorCounters c{};
  c.state = CanBusState::ErrorPassive;
  can_frame d{};
  d.can_id = CAN_EFF_FLAG | CAN_ERR_BUSOFF;  // looks like bus-off bits, but no ERR flag
  apply_error_frame(d, c);
  EXPECT_EQ(c.state, CanBusState::ErrorPassive);
}

}  // namespace
}  // namespace adcs::hal

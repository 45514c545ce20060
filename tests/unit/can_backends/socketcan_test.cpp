// SocketCAN backend against the running kernel. On a kernel without CAN (the build
// machine) only the clean failure is tested; with CAN and a vcan0 interface (the QEMU VM
// of tests/vcan/) the real exchange, error-frame subscription and bus-off handling are.
#include <gtest/gtest.h>

#include <cstring>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "hal/host/can/socketcan_backend.hpp"
#include "tests/unit/can_backends/bus_test_util.hpp"

namespace adcs::hal {
namespace {

using test::counted_frame;
using test::counter_of;
using test::receive_wait;

bool kernel_has_can() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return false;
  ::close(fd);
  return true;
}

bool have_vcan0() { return kernel_has_can() && ::if_nametoindex("vcan0") != 0; }

TEST(SocketCanHost, OpenFailsCleanlyWithoutKernelCan) {
  if (kernel_has_can()) GTEST_SKIP() << "this kernel has CAN; see SocketCanVcan";
  std::string err;
  auto b = open_can_backend("socketcan:vcan0", err);
  EXPECT_EQ(b, nullptr);
  EXPECT_NE(err.find("EAFNOSUPPORT"), std::string::npos) << err;
  EXPECT_NE(err.find("no CAN support"), std::string::npos) << err;
}

TEST(SocketCanHost, OpenFailsForMissingInterface) {
  if (!kernel_has_can()) GTEST_SKIP() << "no kernel CAN: covered by OpenFailsCleanly...";
  std::string err;
  EXPECT_EQ(open_can_backend("socketcan:nosuchcan9", err), nullptr);
  EXPECT_NE(err.find("no interface 'nosuchcan9'"), std::string::npos) << err;
}

std::unique_ptr<CanBackend> open_vcan0() {
  std::string err;
  auto b = open_can_backend("socketcan:vcan0", err);
  EXPECT_NE(b, nullptr) << err;
  return b;
}

TEST(SocketCanVcan, TwoSocketsExchangeExtendedFramesInOrder) {
  if (!have_vcan0()) GTEST_SKIP() << "needs kernel CAN and vcan0 (tests/vcan/run_vm.sh)";
  auto a = open_vcan0();
  auto b = open_vcan0();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->describe(), "socketcan:vcan0");
  constexpr std::uint32_t kN = 100;
  for (std::uint32_t i = 0; i < kN; ++i) {
    CanFrame f = counted_frame(0x1ABC0000u + i * 0x1001u, i, 0);
    f.dlc = static_cast<std::uint8_t>(4 + i % 5);  // 4..8: the counter always fits
    ASSERT_EQ(a->send(f), Status::Ok) << i;
  }
  for (std::uint32_t i = 0; i < kN; ++i) {
    CanFrame f{};
    ASSERT_EQ(receive_wait(*b, f), Status::Ok) << i;
    EXPECT_EQ(f.id, 0x1ABC0000u + i * 0x1001u);
    EXPECT_EQ(f.dlc, 4 + i % 5);
    EXPECT_EQ(counter_of(f), i);
  }
  CanFrame f{};
  EXPECT_EQ(a->receive(f), Status::NotReady);  // no receive-own-messages
  EXPECT_EQ(b->stats().rx_frames, kN);
  EXPECT_EQ(a->stats().tx_frames, kN);
}

/// Writes one raw frame on vcan0 from a plain CAN_RAW socket (not a backend).
void inject(const can_frame& frame) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  ASSERT_GE(fd, 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(::if_nametoindex("vcan0"));
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::write(fd, &frame, sizeof frame), static_cast<ssize_t>(sizeof frame));
  ::close(fd);
}

TEST(SocketCanVcan, StandardFramesAreSkippedNotDelivered) {
  if (!have_vcan0()) GTEST_SKIP() << "needs kernel CAN and vcan0";
  auto b = open_vcan0();
  ASSERT_TRUE(b);
  can_frame sff{};
  sff.can_id = 0x123;
  sff.len = 1;
  inject(sff);
  can_frame eff{};
  eff.can_id = 0x123 | CAN_EFF_FLAG;
  eff.len = 1;
  eff.data[0] = 0x5A;
  inject(eff);
  CanFrame f{};
  ASSERT_EQ(receive_wait(*b, f), Status::Ok);
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_EQ(f.data[0], 0x5A);
  EXPECT_EQ(b->stats().rx_ignored, 1u);
}

TEST(SocketCanVcan, ErrorFramesReachSubscribersAndDriveBusState) {
  if (!have_vcan0()) GTEST_SKIP() << "needs kernel CAN and vcan0";
  auto b = open_vcan0();
  ASSERT_TRUE(b);
  can_frame passive{};
  passive.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_CNT;
  passive.len = CAN_ERR_DLC;
  passive.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  passive.data[6] = 130;
  passive.data[7] = 5;
  inject(passive);
  can_frame marker{};  // a data frame after it proves the error frame was consumed first
  marker.can_id = 0x42 | CAN_EFF_FLAG;
  marker.len = 0;
  inject(marker);
  CanFrame f{};
  ASSERT_EQ(receive_wait(*b, f), Status::Ok);
  EXPECT_EQ(f.id, 0x42u);
  EXPECT_EQ(b->stats().error_frames, 1u);
  EXPECT_EQ(b->error_counters().state, CanBusState::ErrorPassive);
  EXPECT_EQ(b->error_counters().tec, 130);
  EXPECT_EQ(b->error_counters().rec, 5);

  can_frame busoff{};
  busoff.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  busoff.len = CAN_ERR_DLC;
  inject(busoff);
  inject(marker);
  ASSERT_EQ(receive_wait(*b, f), Status::Ok);
  EXPECT_EQ(b->error_counters().state, CanBusState::BusOff);
  EXPECT_EQ(b->send(counted_frame(1, 1, 1)), Status::Io);  // hal contract: Io when bus-off
  b->request_recovery();
  EXPECT_EQ(b->error_counters().state, CanBusState::ErrorActive);
  EXPECT_EQ(b->send(counted_frame(1, 2, 1)), Status::Ok);
  EXPECT_EQ(b->stats().recovery_requests, 1u);
}

}  // namespace
}  // namespace adcs::hal

namespace adcs::hal {
namespace {

/// ip link set vcan0 up/down, via SIOCSIFFLAGS (root in the VM).
bool set_vcan0_up(bool up) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ifreq r{};
  std::strncpy(r.ifr_name, "vcan0", IFNAMSIZ - 1);
  bool done = fd >= 0 && ::ioctl(fd, SIOCGIFFLAGS, &r) == 0;
  if (done) {
    r.ifr_flags = static_cast<short>(up ? (r.ifr_flags | IFF_UP) : (r.ifr_flags & ~IFF_UP));
    done = ::ioctl(fd, SIOCSIFFLAGS, &r) == 0;
  }
  if (fd >= 0) ::close(fd);
  return done;
}

TEST(SocketCanVcan, InterfaceDownLatchesBusOffUntilRecovery) {
  if (!have_vcan0()) GTEST_SKIP() << "needs kernel CAN and vcan0";
  std::string err;
  auto a = open_can_backend("socketcan:vcan0", err);
  auto b = open_can_backend("socketcan:vcan0", err);
  ASSERT_TRUE(a && b) << err;
  ASSERT_TRUE(set_vcan0_up(false));
  EXPECT_EQ(a->send(counted_frame(0x77, 1, 0)), Status::Io);  // kernel: ENETDOWN
  EXPECT_EQ(a->error_counters().state, CanBusState::BusOff);
  CanFrame f{};
  EXPECT_EQ(b->receive(f), Status::Io);  // the socket's pending ENETDOWN, reported once
  EXPECT_EQ(b->error_counters().state, CanBusState::BusOff);
  ASSERT_TRUE(set_vcan0_up(true));
  EXPECT_EQ(a->send(counted_frame(0x77, 2, 0)), Status::Io);  // still latched
  a->request_recovery();
  EXPECT_EQ(a->send(counted_frame(0x77, 3, 0)), Status::Ok);
  ASSERT_EQ(receive_wait(*b, f), Status::Ok);
  EXPECT_EQ(counter_of(f), 3u);
  EXPECT_EQ(a->stats().tx_failed, 2u);
}

}  // namespace
}  // namespace adcs::hal

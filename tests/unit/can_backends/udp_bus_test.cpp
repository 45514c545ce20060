// udp:PORT loopback bus, several members in one process: fan-out to all others (never to
// the sender), per-sender order, bounded RX queue with exact drop count, members leaving.
#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "hal/host/can/udp_bus_backend.hpp"
#include "hal/host/can/udp_bus_wire.hpp"
#include "tests/unit/can_backends/bus_test_util.hpp"

namespace adcs::hal {
namespace {

using test::counted_frame;
using test::counter_of;
using test::free_bus_port;
using test::receive_wait;

std::unique_ptr<CanBackend> join(int port) {
  std::string err;
  auto b = open_can_backend("udp:" + std::to_string(port), err);
  EXPECT_NE(b, nullptr) << err;
  return b;
}

/// Drain everything queued now (no waiting).
std::vector<CanFrame> drain(CanBackend& b) {
  std::vector<CanFrame> out;
  CanFrame f{};
  while (b.receive(f) == Status::Ok) out.push_back(f);
  return out;
}

TEST(UdpBus, ThreeMembersEveryFrameReachesAllOthersInOrder) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  std::array<std::unique_ptr<CanBackend>, 3> m{join(port), join(port), join(port)};
  ASSERT_TRUE(m[0] && m[1] && m[2]);
  constexpr std::uint32_t kN = 200;
  for (std::uint32_t i = 0; i < kN; ++i) {
    for (std::uint8_t s = 0; s < 3; ++s) {
      ASSERT_EQ(m[s]->send(counted_frame(0x100u + s, i, s)), Status::Ok);
    }
  }
  for (std::uint8_t r = 0; r < 3; ++r) {
    const std::vector<CanFrame> got = drain(*m[r]);
    ASSERT_EQ(got.size(), 2 * kN) << "member " << int(r);
    std::array<std::uint32_t, 3> next{0, 0, 0};
    for (const CanFrame& f : got) {
      const std::uint8_t tag = f.data[4];
      ASSERT_LT(tag, 3);
      ASSERT_NE(tag, r) << "a member received its own frame";
      EXPECT_EQ(f.id, 0x100u + tag);
      EXPECT_EQ(f.dlc, 5);
      EXPECT_EQ(counter_of(f), next[tag]) << "order broken from sender " << int(tag);
      next[tag] = counter_of(f) + 1;
    }
    const CanBackendStats st = m[r]->stats();
    EXPECT_EQ(st.tx_frames, kN);
    EXPECT_EQ(st.rx_frames, 2 * kN);
    EXPECT_EQ(st.rx_dropped, 0u);
    EXPECT_EQ(m[r]->error_counters().state, CanBusState::ErrorActive);
  }
}

TEST(UdpBus, BurstOverflowIsBoundedAndCountedExactly) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  auto a = join(port);
  auto b = join(port);
  auto c = join(port);
  ASSERT_TRUE(a && b && c);
  constexpr std::uint32_t kBurst = 10000;
  for (std::uint32_t i = 0; i < kBurst; ++i) ASSERT_EQ(a->send(counted_frame(7, i, 0)), Status::Ok);
  for (CanBackend* r : {b.get(), c.get()}) {
    const std::vector<CanFrame> got = drain(*r);
    const CanBackendStats st = r->stats();
    // The queue is bounded (the socket buffer holds far fewer than 10k datagrams) and
    // every frame is either delivered or counted as dropped.
    EXPECT_GT(got.size(), 0u);
    EXPECT_LT(got.size(), kBurst);
    EXPECT_EQ(got.size() + st.rx_dropped, kBurst);
    EXPECT_EQ(st.rx_frames, got.size());
    // Survivors are the oldest frames, in order (drops happen at the tail of a full queue).
    for (std::size_t i = 0; i < got.size(); ++i) ASSERT_EQ(counter_of(got[i]), i);
  }
  // After draining, the bus carries traffic again.
  ASSERT_EQ(a->send(counted_frame(7, 424242, 0)), Status::Ok);
  CanFrame f{};
  ASSERT_EQ(receive_wait(*b, f), Status::Ok);
  EXPECT_EQ(counter_of(f), 424242u);
  EXPECT_EQ(a->stats().tx_frames, kBurst + 1);
}

TEST(UdpBus, MemberLeavingDoesNotBreakOthersAndItsSlotIsReused) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  auto a = join(port);
  auto b = join(port);
  auto c = join(port);
  ASSERT_TRUE(a && b && c);
  auto* b_udp = dynamic_cast<UdpBusBackend*>(b.get());
  ASSERT_NE(b_udp, nullptr);
  const int b_slot = b_udp->slot();
  b.reset();  // B leaves
  for (std::uint32_t i = 0; i < 10; ++i) ASSERT_EQ(a->send(counted_frame(9, i, 0)), Status::Ok);
  const std::vector<CanFrame> got = drain(*c);
  ASSERT_EQ(got.size(), 10u);
  for (std::uint32_t i = 0; i < 10; ++i) EXPECT_EQ(counter_of(got[i]), i);

  auto d = join(port);  // a newcomer takes the freed slot and hears the bus at once
  ASSERT_TRUE(d);
  EXPECT_EQ(dynamic_cast<UdpBusBackend*>(d.get())->slot(), b_slot);
  ASSERT_EQ(c->send(counted_frame(9, 99, 2)), Status::Ok);
  CanFrame f{};
  ASSERT_EQ(receive_wait(*d, f), Status::Ok);
  EXPECT_EQ(counter_of(f), 99u);
  ASSERT_EQ(receive_wait(*a, f), Status::Ok);
  EXPECT_EQ(counter_of(f), 99u);
  EXPECT_EQ(a->receive(f), Status::NotReady);
}

TEST(UdpBus, OnlyLiveMembersAreSentTo) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  auto a = join(port);  // slot 0
  ASSERT_TRUE(a);
  // A foreign socket on slot 1's port holds no slot lock: it must not get bus traffic,
  // and the next member skips the taken port.
  const int foreign = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<std::uint16_t>(port + 1));
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(foreign, reinterpret_cast<sockaddr*>(&at), sizeof at), 0);
  auto b = join(port);
  ASSERT_TRUE(b);
  EXPECT_EQ(dynamic_cast<UdpBusBackend*>(b.get())->slot(), 2);
  ASSERT_EQ(a->send(counted_frame(3, 7, 0)), Status::Ok);
  CanFrame f{};
  ASSERT_EQ(receive_wait(*b, f), Status::Ok);
  EXPECT_EQ(counter_of(f), 7u);
  std::uint8_t buf[32];
  EXPECT_EQ(::recv(foreign, buf, sizeof buf, MSG_DONTWAIT), -1);  // nothing was sent there
  ::close(foreign);
}

TEST(UdpBus, AllSlotsTakenIsAClearError) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  std::vector<std::unique_ptr<CanBackend>> members;
  for (int i = 0; i < UdpBusBackend::kSlots; ++i) {
    members.push_back(join(port));
    ASSERT_TRUE(members.back());
  }
  std::string err;
  EXPECT_EQ(open_can_backend("udp:" + std::to_string(port), err), nullptr);
  EXPECT_NE(err.find("are in use"), std::string::npos) << err;
}

TEST(UdpBus, RejectsInvalidFramesAndIgnoresForeignDatagrams) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  auto a = join(port);
  ASSERT_TRUE(a);
  CanFrame bad{};
  bad.id = 0x20000000;
  EXPECT_EQ(a->send(bad), Status::InvalidArgument);
  bad.id = 1;
  bad.dlc = 9;
  EXPECT_EQ(a->send(bad), Status::InvalidArgument);
  EXPECT_EQ(a->stats().tx_failed, 2u);

  // A well-formed datagram from a port outside the bus is not a bus frame.
  std::uint8_t w[kUdpWireFrameSize];
  ASSERT_EQ(encode_udp_wire(counted_frame(5, 1, 9), 0, w), Status::Ok);
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));  // a is in slot 0
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::sendto(fd, w, sizeof w, 0, reinterpret_cast<sockaddr*>(&to), sizeof to), 16);
  ::close(fd);
  pollfd p{a->fd(), POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 5000), 1);
  CanFrame f{};
  EXPECT_EQ(a->receive(f), Status::NotReady);
  EXPECT_EQ(a->stats().rx_ignored, 1u);
  EXPECT_EQ(a->stats().rx_frames, 0u);
  EXPECT_NE(a->describe().find("udp:" + std::to_string(port) + " slot 0"), std::string::npos)
      << a->describe();
}

}  // namespace
}  // namespace adcs::hal

// udp:PORT between processes: a forked child is a bus member like any other, and a member
// killed with SIGKILL leaves nothing stale behind (its slot is simply free again).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hal/host/can/udp_bus_backend.hpp"
#include "tests/unit/can_backends/bus_test_util.hpp"

namespace adcs::hal {
namespace {

using test::counted_frame;
using test::counter_of;
using test::free_bus_port;
using test::receive_wait;

constexpr std::uint32_t kHelloId = 0x1;
constexpr std::uint32_t kDataId = 0x2;
constexpr std::uint32_t kDoneId = 0x3;
constexpr std::uint32_t kFrames = 500;

/// Child: join, say hello, expect kFrames in order from the parent, echo a done frame
/// carrying the count. Exit code 0 only if everything arrived in order.
[[noreturn]] void child_main(int port) {
  std::string err;
  auto b = open_can_backend("udp:" + std::to_string(port), err);
  if (!b) ::_exit(10);
  if (b->send(counted_frame(kHelloId, 0, 1)) != Status::Ok) ::_exit(11);
  std::uint32_t next = 0;
  CanFrame f{};
  while (next < kFrames) {
    if (receive_wait(*b, f) != Status::Ok) ::_exit(12);
    if (f.id != kDataId || counter_of(f) != next) ::_exit(13);
    ++next;
  }
  if (b->send(counted_frame(kDoneId, next, 1)) != Status::Ok) ::_exit(14);
  ::_exit(0);
}

TEST(UdpBusProcesses, ForkedChildExchangesFramesInOrder) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  std::string err;
  auto parent = open_can_backend("udp:" + std::to_string(port), err);
  ASSERT_TRUE(parent) << err;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) child_main(port);
  CanFrame f{};
  ASSERT_EQ(receive_wait(*parent, f), Status::Ok);
  EXPECT_EQ(f.id, kHelloId);
  // Paced by the child's receive loop only through the socket buffer: 500 frames fit.
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    ASSERT_EQ(parent->send(counted_frame(kDataId, i, 0)), Status::Ok);
  }
  ASSERT_EQ(receive_wait(*parent, f, 20000), Status::Ok);
  EXPECT_EQ(f.id, kDoneId);
  EXPECT_EQ(counter_of(f), kFrames);
  int wstatus = 0;
  ASSERT_EQ(::waitpid(pid, &wstatus, 0), pid);
  ASSERT_TRUE(WIFEXITED(wstatus));
  EXPECT_EQ(WEXITSTATUS(wstatus), 0);
}

TEST(UdpBusProcesses, KilledMemberLeavesNoStaleState) {
  const int port = free_bus_port();
  ASSERT_GT(port, 0);
  std::string err;
  auto parent = open_can_backend("udp:" + std::to_string(port), err);
  ASSERT_TRUE(parent) << err;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto b = open_can_backend("udp:" + std::to_string(port), err);
    if (!b || b->send(counted_frame(kHelloId, 0, 1)) != Status::Ok) ::_exit(10);
    for (;;) ::pause();  // until SIGKILL: no destructor, no cleanup
  }
  CanFrame f{};
  ASSERT_EQ(receive_wait(*parent, f), Status::Ok);
  EXPECT_EQ(f.id, kHelloId);
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int wstatus = 0;
  ASSERT_EQ(::waitpid(pid, &wstatus, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(wstatus));

  // Sending towards the dead member's slot is harmless...
  ASSERT_EQ(parent->send(counted_frame(kDataId, 1, 0)), Status::Ok);
  // ...and a new member gets that slot (1) and works at once.
  auto fresh = open_can_backend("udp:" + std::to_string(port), err);
  ASSERT_TRUE(fresh) << err;
  EXPECT_EQ(dynamic_cast<UdpBusBackend*>(fresh.get())->slot(), 1);
  ASSERT_EQ(parent->send(counted_frame(kDataId, 2, 0)), Status::Ok);
  ASSERT_EQ(receive_wait(*fresh, f), Status::Ok);
  EXPECT_EQ(counter_of(f), 2u);
  EXPECT_EQ(fresh->receive(f), Status::NotReady);  // frame 1 went to the dead socket only
}

}  // namespace
}  // namespace adcs::hal

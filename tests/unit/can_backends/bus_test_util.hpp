// Helpers for the backend tests: a free udp bus range per test process, frame builders,
// and a poll()-guarded receive (the guard only bounds a failing test, it is not timing).
#pragma once
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

#include "hal/host/can/can_backend.hpp"

namespace adcs::hal::test {

/// A base port whose 16 slots are all free now, out of 64 ranges in 20000..21023 (below
/// Linux's ephemeral ports; at most 64 lock files /tmp/adcs-udpbus-*.lock). The pid picks
/// the first range tried, so concurrent ctest processes start on different ranges.
inline int free_bus_port() {
  for (int k = 0; k < 64; ++k) {
    const int base = 20000 + static_cast<int>(((::getpid() + k * 37) % 64) * 16);
    bool all_free = true;
    for (int s = 0; s < 16 && all_free; ++s) {
      const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(base + s));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      all_free = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      ::close(fd);
    }
    if (all_free) return base;
  }
  return -1;
}

/// Frame with a 32-bit counter in data[0..3] and the sender tag in data[4].
inline CanFrame counted_frame(std::uint32_t id, std::uint32_t counter, std::uint8_t tag) {
  CanFrame f{};
  f.id = id;
  f.dlc = 5;
  std::memcpy(f.data, &counter, 4);
  f.data[4] = tag;
  return f;
}

inline std::uint32_t counter_of(const CanFrame& f) {
  std::uint32_t c = 0;
  std::memcpy(&c, f.data, 4);
  return c;
}

/// receive(), waiting with poll() up to guard_ms for the fd to become readable.
inline Status receive_wait(CanBackend& b, CanFrame& f, int guard_ms = 5000) {
  Status st = b.receive(f);
  for (int i = 0; i < 16 && st == Status::NotReady; ++i) {
    pollfd p{b.fd(), POLLIN, 0};
    if (::poll(&p, 1, guard_ms) <= 0) return Status::Timeout;
    st = b.receive(f);
  }
  return st;
}

}  // namespace adcs::hal::test

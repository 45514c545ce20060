// Shared by the cross-process ground tests: a udp loopback bus of their own per test, and the
// node's ready line. ctest runs tests in parallel: bases 29200 + 16k (below 32768, clear of
// tests/flood's 21000..28999 and the backend tests' 20000..21023), claimed with an flock held
// until the test closes lock_fd (first free one wins).
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <unistd.h>

#include <string>

namespace adcs::test::ground {

/// A free bus port (lock held in lock_fd), or -1.
inline int claim_port(int& lock_fd) {
  for (int k = 0; k < 200; ++k) {
    const int port = 29200 + 16 * k;
    const std::string path = "/tmp/adcs-ground-test-" + std::to_string(port) + ".lock";
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      lock_fd = fd;
      return port;
    }
    if (fd >= 0) ::close(fd);
  }
  return -1;
}

/// Reads fd until the first newline (or EOF, or 20 s without data) and closes it.
inline std::string read_first_line(int fd) {
  std::string got;
  pollfd pfd{fd, POLLIN, 0};
  while (got.find('\n') == std::string::npos && ::poll(&pfd, 1, 20000) > 0) {
    char c[256];
    const ssize_t n = ::read(fd, c, sizeof c);
    if (n <= 0) break;
    got.append(c, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return got;
}

}  // namespace adcs::test::ground

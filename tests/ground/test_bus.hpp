// Shared by the cross-process ground tests: a udp loopback bus of their own per test, and the
// node's ready line. ctest runs tests in parallel: bases 29200 + 16k (below 32768, clear of
// tests/flood's 21000..28999 and the backend tests' 20000..21023), claimed with an flock held
// until the test closes lock_fd (first free one wins).
#pragma once
#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

/// Starts argv[0] with the arguments argv, its stdout into a pipe; returns the first line it
/// prints (read_first_line) and sets pid to the child (-1 when fork failed).
inline std::string spawn(const std::vector<std::string>& argv, pid_t& pid) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) {
    pid = -1;
    return "";
  }
  pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    return "";
  }
  return read_first_line(fds[0]);
}

/// Exit code and stdout of one tool run (stderr dropped); json() parses the first line.
struct GroundOut {
  int rc = -1;
  std::string out;
  nlohmann::json json() const { return nlohmann::json::parse(out.substr(0, out.find('\n')), nullptr, false); }
};

/// Runs `bin args` through popen and collects its stdout and exit code.
inline GroundOut run_tool(const std::string& bin, const std::string& args) {
  const std::string cmd = bin + " " + args + " 2>/dev/null";
  GroundOut r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace adcs::test::ground

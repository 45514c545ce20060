// Small POSIX socket helpers shared by the host CAN backends.
#pragma once
#include <sys/socket.h>
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace adcs::hal::detail {

/// The kernel's count of packets this socket dropped (receive queue full), read now with
/// getsockopt(SO_MEMINFO)[SK_MEMINFO_DROPS] (Linux >= 4.12); 0 if unavailable.
std::uint64_t socket_drops(int fd);

/// "what: strerror(errno) (ERRNAME)" for error messages.
std::string errno_message(const char* what, int err);

/// Owns a file descriptor, closes it on destruction.
class UniqueFd {
 public:
  explicit UniqueFd(int fd = -1) : fd_(fd) {}
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.release()) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept;
  ~UniqueFd();
  int get() const { return fd_; }
  int release() {
    const int f = fd_;
    fd_ = -1;
    return f;
  }

 private:
  int fd_;
};

}  // namespace adcs::hal::detail

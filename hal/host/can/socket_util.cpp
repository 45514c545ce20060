#include "hal/host/can/socket_util.hpp"

#include <linux/sock_diag.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace adcs::hal::detail {

std::uint64_t socket_drops(int fd) {
  std::uint32_t info[SK_MEMINFO_VARS]{};
  socklen_t len = sizeof info;
  if (::getsockopt(fd, SOL_SOCKET, SO_MEMINFO, info, &len) != 0 ||
      len < static_cast<socklen_t>((SK_MEMINFO_DROPS + 1) * sizeof info[0])) {
    return 0;
  }
  return info[SK_MEMINFO_DROPS];
}

std::string errno_message(const char* what, int err) {
  std::string s(what);
  s += ": ";
  s += std::strerror(err);
  const char* name = nullptr;
  switch (err) {
    case EAFNOSUPPORT: name = "EAFNOSUPPORT"; break;
    case ENODEV: name = "ENODEV"; break;
    case EADDRINUSE: name = "EADDRINUSE"; break;
    case EACCES: name = "EACCES"; break;
    case EPERM: name = "EPERM"; break;
    case ENETDOWN: name = "ENETDOWN"; break;
    default: break;
  }
  if (name != nullptr) {
    s += " (";
    s += name;
    s += ")";
  }
  return s;
}

UniqueFd& UniqueFd::operator=(UniqueFd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.release();
  }
  return *this;
}

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace adcs::hal::detail

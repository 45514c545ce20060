#include "hal/host/can/socketcan_backend.hpp"

#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "hal/host/can/socketcan_frame.hpp"

namespace adcs::hal {
namespace {

constexpr int kMaxReadsPerReceive = 64;  // bound on frames skipped per receive() call

}  // namespace

std::unique_ptr<SocketCanBackend> SocketCanBackend::open(const std::string& iface,
                                                         std::string& error) {
  if (iface.empty() || iface.size() >= IFNAMSIZ) {
    error = "socketcan: invalid interface name '" + iface + "'";
    return nullptr;
  }
  detail::UniqueFd sock(::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW));
  if (sock.get() < 0) {
    const int err = errno;
    error = detail::errno_message("socketcan: socket(PF_CAN, SOCK_RAW, CAN_RAW) failed", err);
    if (err == EAFNOSUPPORT) {
      error += "; this kernel has no CAN support (load can, can-raw, vcan modules, or use "
               "the udp:PORT loopback bus, or tests/vcan/run_vm.sh)";
    }
    return nullptr;
  }
  const unsigned index = ::if_nametoindex(iface.c_str());
  if (index == 0) {
    error = detail::errno_message(("socketcan: no interface '" + iface + "'").c_str(), errno);
    return nullptr;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  if (::setsockopt(sock.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) !=
          0) {
    error = detail::errno_message("socketcan: setsockopt failed", errno);
    return nullptr;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(sock.get(), reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    error = detail::errno_message(("socketcan: bind to '" + iface + "' failed").c_str(), errno);
    return nullptr;
  }
  return std::unique_ptr<SocketCanBackend>(new SocketCanBackend(std::move(sock), iface));
}

Status SocketCanBackend::send(const CanFrame& frame) {
  can_frame out{};
  Status st = to_socketcan(frame, out);
  if (ok(st) && counters_.state == CanBusState::BusOff) st = Status::Io;
  if (ok(st)) {
    const ssize_t n = ::write(sock_.get(), &out, sizeof out);
    if (n == static_cast<ssize_t>(sizeof out)) {
      ++stats_.tx_frames;
      return Status::Ok;
    }
    const int err = (n < 0) ? errno : EIO;
    if (err == ENETDOWN) counters_.state = CanBusState::BusOff;
    st = (err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS) ? Status::Busy : Status::Io;
  }
  ++stats_.tx_failed;
  return st;
}

Status SocketCanBackend::receive(CanFrame& frame) {
  for (int i = 0; i < kMaxReadsPerReceive; ++i) {
    can_frame in{};
    const ssize_t n = ::recv(sock_.get(), &in, sizeof in, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::NotReady;
      if (errno == ENETDOWN) counters_.state = CanBusState::BusOff;  // interface went down
      return Status::Io;
    }
    if (n != static_cast<ssize_t>(sizeof in)) {  // CAN FD frames are not enabled: unexpected
      ++stats_.rx_ignored;
      continue;
    }
    if (classify(in) == SocketCanKind::Error) {
      ++stats_.error_frames;
      apply_error_frame(in, counters_);
      continue;
    }
    if (ok(from_socketcan(in, frame))) {
      ++stats_.rx_frames;
      return Status::Ok;
    }
    ++stats_.rx_ignored;
  }
  return Status::NotReady;
}

void SocketCanBackend::request_recovery() {
  ++stats_.recovery_requests;
  if (counters_.state == CanBusState::BusOff) counters_.state = CanBusState::ErrorActive;
}

CanBackendStats SocketCanBackend::stats() const {
  CanBackendStats s = stats_;
  s.rx_dropped = detail::socket_drops(sock_.get());
  return s;
}

}  // namespace adcs::hal

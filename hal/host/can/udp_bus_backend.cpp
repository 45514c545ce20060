#include "hal/host/can/udp_bus_backend.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "hal/host/can/udp_bus_slots.hpp"
#include "hal/host/can/udp_bus_wire.hpp"

namespace adcs::hal {
namespace {

constexpr int kMaxReadsPerReceive = 64;  // bound on datagrams skipped per receive() call

sockaddr_in loopback_addr(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

std::unique_ptr<UdpBusBackend> UdpBusBackend::open(int base_port, std::string& error) {
  if (base_port < 1 || base_port > 65535 - (kSlots - 1)) {
    error = "udp: port " + std::to_string(base_port) + " outside 1..65520";
    return nullptr;
  }
  detail::UniqueFd lock = detail::open_udp_bus_lock(base_port, error);
  if (lock.get() < 0) return nullptr;
  for (int slot = 0; slot < kSlots; ++slot) {
    detail::UniqueFd sock(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
    if (sock.get() < 0) {
      error = detail::errno_message("udp: socket() failed", errno);
      return nullptr;
    }
    const int rcvbuf = kRcvBufBytes;
    if (::setsockopt(sock.get(), SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf) != 0) {
      error = detail::errno_message("udp: setsockopt failed", errno);
      return nullptr;
    }
    const sockaddr_in a = loopback_addr(base_port + slot);
    if (::bind(sock.get(), reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) {
      // Bound first, then marked live: a sender that sees the lock reaches the socket.
      if (!detail::lock_udp_bus_slot(lock.get(), slot)) {
        error = detail::errno_message(
            ("udp: cannot lock slot in " + detail::udp_bus_lock_path(base_port)).c_str(), errno);
        return nullptr;
      }
      return std::unique_ptr<UdpBusBackend>(
          new UdpBusBackend(std::move(sock), std::move(lock), base_port, slot));
    }
    if (errno != EADDRINUSE) {
      error = detail::errno_message(
          ("udp: bind 127.0.0.1:" + std::to_string(base_port + slot) + " failed").c_str(), errno);
      return nullptr;
    }
  }
  error = "udp: all " + std::to_string(kSlots) + " slots of bus udp:" +
          std::to_string(base_port) + " (127.0.0.1 ports " + std::to_string(base_port) + ".." +
          std::to_string(base_port + kSlots - 1) + ") are in use";
  return nullptr;
}

Status UdpBusBackend::send(const CanFrame& frame) {
  std::uint8_t wire[kUdpWireFrameSize];
  if (!ok(encode_udp_wire(frame, tx_seq_, wire))) {
    ++stats_.tx_failed;
    return Status::InvalidArgument;
  }
  bool failed = false;
  for (int s = 0; s < kSlots; ++s) {
    if (s == slot_ || !detail::udp_bus_slot_live(lock_.get(), s)) continue;
    const sockaddr_in a = loopback_addr(base_port_ + s);
    const ssize_t n = ::sendto(sock_.get(), wire, sizeof wire, MSG_DONTWAIT,
                               reinterpret_cast<const sockaddr*>(&a), sizeof a);
    // ECONNREFUSED can only be a late ICMP report (a member that just left): not local.
    if (n != static_cast<ssize_t>(sizeof wire) && !(n < 0 && errno == ECONNREFUSED)) {
      failed = true;
    }
  }
  ++tx_seq_;
  if (failed) {
    ++stats_.tx_failed;
    return Status::Io;
  }
  ++stats_.tx_frames;
  return Status::Ok;
}

bool UdpBusBackend::from_bus_member(const void* addr, unsigned addr_len) const {
  if (addr_len != sizeof(sockaddr_in)) return false;
  sockaddr_in a{};
  std::memcpy(&a, addr, sizeof a);
  const int port = ntohs(a.sin_port);
  return a.sin_family == AF_INET && a.sin_addr.s_addr == htonl(INADDR_LOOPBACK) &&
         port >= base_port_ && port < base_port_ + kSlots && port != base_port_ + slot_;
}

Status UdpBusBackend::receive(CanFrame& frame) {
  for (int i = 0; i < kMaxReadsPerReceive; ++i) {
    std::uint8_t buf[kUdpWireFrameSize + 1];  // one spare byte detects oversize datagrams
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    const ssize_t n = ::recvfrom(sock_.get(), buf, sizeof buf, MSG_DONTWAIT,
                                   reinterpret_cast<sockaddr*>(&from), &from_len);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::NotReady;
      if (errno == ECONNREFUSED) continue;  // stale ICMP report; nothing lost
      return Status::Io;
    }
    std::uint16_t seq = 0;
    if (from_bus_member(&from, from_len) &&
        ok(decode_udp_wire(buf, static_cast<std::size_t>(n), frame, seq))) {
      ++stats_.rx_frames;
      return Status::Ok;
    }
    ++stats_.rx_ignored;
  }
  return Status::NotReady;
}

std::string UdpBusBackend::describe() const {
  return "udp:" + std::to_string(base_port_) + " slot " + std::to_string(slot_) +
         " (127.0.0.1:" + std::to_string(base_port_ + slot_) + ")";
}

CanBackendStats UdpBusBackend::stats() const {
  CanBackendStats s = stats_;
  s.rx_dropped = detail::socket_drops(sock_.get());
  return s;
}

}  // namespace adcs::hal

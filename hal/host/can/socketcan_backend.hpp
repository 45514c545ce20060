// SocketCAN backend: a CAN_RAW socket bound to one interface (vcan0, can0, ...), extended
// ids, error frames subscribed (CAN_RAW_ERR_FILTER = CAN_ERR_MASK) and folded into the
// error counters, non-blocking I/O, kernel RX drops counted via SO_MEMINFO.
#pragma once
#include <memory>
#include <string>

#include "hal/host/can/can_backend.hpp"
#include "hal/host/can/socket_util.hpp"

namespace adcs::hal {

class SocketCanBackend final : public CanBackend {
 public:
  /// nullptr + reason in `error` if the kernel has no CAN (EAFNOSUPPORT), the interface
  /// does not exist, or a socket option/bind fails.
  static std::unique_ptr<SocketCanBackend> open(const std::string& iface, std::string& error);

  /// Busy when the kernel TX queue is full (EAGAIN/ENOBUFS); Io when bus-off (latched from
  /// an error frame, or ENETDOWN: interface down, which latches BusOff too);
  /// InvalidArgument for id > 29 bits/dlc > 8.
  Status send(const CanFrame& frame) override;
  /// Reads pending frames (bounded), folds error frames into the counters, skips standard
  /// and RTR frames; NotReady when no extended data frame is pending. Io (once, with BusOff
  /// latched) when the kernel reports the interface went down (ENETDOWN).
  Status receive(CanFrame& frame) override;
  CanErrorCounters error_counters() const override { return counters_; }
  /// Clears the latched BusOff so sends are tried again. The controller restart itself is
  /// the kernel's (ip link set canX type can restart-ms N); a still bus-off controller
  /// answers ENETDOWN and BusOff latches again.
  void request_recovery() override;

  int fd() const override { return sock_.get(); }
  std::string describe() const override { return "socketcan:" + iface_; }
  CanBackendStats stats() const override;

 private:
  SocketCanBackend(detail::UniqueFd sock, std::string iface)
      : sock_(std::move(sock)), iface_(std::move(iface)) {}

  detail::UniqueFd sock_;
  std::string iface_;
  CanErrorCounters counters_{};
  CanBackendStats stats_{};
};

}  // namespace adcs::hal

// udp:PORT loopback bus: CAN between processes on one machine without kernel CAN.
// A bus is the 16 UDP ports PORT..PORT+15 on 127.0.0.1 ("slots"). A member binds the first
// free slot (no SO_REUSEADDR, so bind() is the atomic slot claim), then marks it live with
// a lock on byte `slot` of /tmp/adcs-udpbus-PORT.lock (udp_bus_slots.hpp), and sends each
// frame as one 16-byte datagram (udp_bus_wire.hpp) to every other live slot. So every
// frame reaches every other member and not the sender, in order per sender; a member that
// exits or crashes frees its slot and its lock (the kernel releases both): nothing stale.
// The bounded RX queue is the socket's receive buffer; overflow is counted exactly by the
// kernel (SO_MEMINFO) and reported as stats().rx_dropped. Design notes: docs/VCAN.md.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "hal/host/can/can_backend.hpp"
#include "hal/host/can/socket_util.hpp"

namespace adcs::hal {

class UdpBusBackend final : public CanBackend {
 public:
  static constexpr int kSlots = 16;
  static constexpr int kRcvBufBytes = 256 * 1024;  //!< requested SO_RCVBUF (kernel doubles)

  /// nullptr + reason if base_port is outside [1, 65535 - 15], all 16 slots are taken or
  /// the lock file cannot be opened or locked.
  static std::unique_ptr<UdpBusBackend> open(int base_port, std::string& error);

  /// InvalidArgument for id > 29 bits or dlc > 8; Io if a datagram could not be sent for a
  /// local reason (counted in stats().tx_failed).
  Status send(const CanFrame& frame) override;
  /// NotReady when no frame is queued. Datagrams from outside the bus are skipped.
  Status receive(CanFrame& frame) override;
  /// A loopback bus has no electrical errors: always ErrorActive, counters 0.
  CanErrorCounters error_counters() const override { return CanErrorCounters{}; }
  void request_recovery() override { ++stats_.recovery_requests; }

  int fd() const override { return sock_.get(); }
  std::string describe() const override;
  CanBackendStats stats() const override;

  int base_port() const { return base_port_; }
  int slot() const { return slot_; }

 private:
  UdpBusBackend(detail::UniqueFd sock, detail::UniqueFd lock, int base_port, int slot)
      : sock_(std::move(sock)), lock_(std::move(lock)), base_port_(base_port), slot_(slot) {}
  bool from_bus_member(const void* addr, unsigned addr_len) const;

  detail::UniqueFd sock_;
  detail::UniqueFd lock_;
  int base_port_;
  int slot_;
  std::uint16_t tx_seq_ = 0;
  CanBackendStats stats_{};
};

}  // namespace adcs::hal

// Host CAN backends behind hal::CanController: SocketCAN (real or virtual kernel CAN
// interfaces) and a kernel-CAN-free loopback bus between processes on one machine (UDP on
// 127.0.0.1). Host-only code: std::string and std::unique_ptr are fine here, no exceptions.
// Wire format and semantics: docs/VCAN.md.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "hal/can.hpp"

namespace adcs::hal {

/// Counters every host backend keeps (monotonic since open).
struct CanBackendStats {
  std::uint64_t tx_frames = 0;      //!< frames accepted by send()
  std::uint64_t tx_failed = 0;      //!< send() calls that returned an error
  std::uint64_t rx_frames = 0;      //!< frames returned by receive()
  std::uint64_t rx_dropped = 0;     //!< frames the kernel dropped because our RX queue was full
  std::uint64_t rx_ignored = 0;     //!< datagrams/frames received but not deliverable (std id,
                                    //!< RTR, malformed, foreign sender)
  std::uint64_t error_frames = 0;   //!< SocketCAN error frames received (state updates)
  std::uint64_t recovery_requests = 0;
};

/// A host CAN backend: a hal::CanController plus what a host event loop needs.
/// Every frame sent by one member of a bus reaches every other member, not the sender
/// itself (SocketCAN's default: loopback on, receive-own-messages off).
class CanBackend : public CanController {
 public:
  CanBackend() = default;
  CanBackend(const CanBackend&) = delete;
  CanBackend& operator=(const CanBackend&) = delete;
  virtual ~CanBackend() = default;

  /// File descriptor that becomes readable (POLLIN) when receive() may have a frame.
  virtual int fd() const = 0;
  /// Human-readable description, e.g. "socketcan:vcan0" or "udp:47000 slot 2 (port 47002)".
  virtual std::string describe() const = 0;
  virtual CanBackendStats stats() const = 0;
};

/// Open a backend from a spec string:
///   "socketcan:IFACE"  kernel SocketCAN interface (vcan0, can0, ...)
///   "udp:PORT"         loopback bus on 127.0.0.1 ports PORT..PORT+15 (see docs/VCAN.md)
/// Returns nullptr and a one-line reason in `error` on failure (no exceptions).
std::unique_ptr<CanBackend> open_can_backend(const std::string& spec, std::string& error);

}  // namespace adcs::hal

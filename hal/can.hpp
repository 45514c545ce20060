// HAL: CAN controller, the single frame-level seam below can_protocol/ (CSP over CAN).
// Extended 29-bit identifiers; DLC 0..8. SocketCAN, the host loopback bus, host_sim's bus
// model and MCU controllers all implement this.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::hal {

struct CanFrame {
  std::uint32_t id = 0;    //!< 29-bit extended identifier
  std::uint8_t dlc = 0;    //!< 0..8
  std::uint8_t data[8]{};
};

enum class CanBusState : std::uint8_t { ErrorActive, ErrorPassive, BusOff };

struct CanErrorCounters {
  std::uint8_t tec = 0;  //!< transmit error counter
  std::uint8_t rec = 0;  //!< receive error counter
  CanBusState state = CanBusState::ErrorActive;
};

class CanController {
 public:
  /// Queue a frame for transmission; Busy if the TX queue is full, Io when bus-off.
  virtual Status send(const CanFrame& frame) = 0;
  /// Fetch one received frame if any; NotReady when the RX queue is empty.
  virtual Status receive(CanFrame& frame) = 0;
  virtual CanErrorCounters error_counters() const = 0;
  /// Request bus-off recovery (128 × 11 recessive bits on real controllers).
  virtual void request_recovery() = 0;

 protected:
  ~CanController() = default;
};

}  // namespace adcs::hal

// CAN bus-off / error-passive supervision, fed with the controller's error counters and
// the time (no clock reads). ISO 11898-1 fault confinement puts a node bus-off at TEC > 255;
// it may rejoin after 128 x 11 recessive bits, which the controller does on request.
// Policy here: wait recovery_delay_us after entering bus-off, request recovery (again every
// recovery_delay_us while still bus-off); a run of escalate_after bus-offs without a quiet
// period of stable_us latches `escalated` for FDIR (cleared only by clear_escalation()).
#pragma once
#include <cstdint>

#include "can_protocol/counters.hpp"
#include "hal/can.hpp"

namespace adcs::csp {

struct BusMonitorConfig {
  std::uint64_t recovery_delay_us = 100000;  //!< [us] bus-off -> recovery request
  std::uint32_t escalate_after = 3;          //!< bus-offs in a row before escalating
  std::uint64_t stable_us = 10000000;        //!< [us] healthy time that resets the run
};

enum class BusHealth : std::uint8_t { Active, Passive, BusOff, Recovering };

class BusMonitor {
 public:
  explicit BusMonitor(const BusMonitorConfig& cfg = BusMonitorConfig{}) : cfg_(cfg) {}

  /// Returns true when the caller must call CanController::request_recovery() now.
  [[nodiscard]] bool update(const hal::CanErrorCounters& ec, std::uint64_t now_us,
                            IfCounters& c);

  BusHealth health() const { return health_; }
  bool escalated() const { return escalated_; }
  std::uint32_t busoffs_in_a_row() const { return run_; }
  void clear_escalation() { escalated_ = false; }

 private:
  BusMonitorConfig cfg_;
  BusHealth health_ = BusHealth::Active;
  bool escalated_ = false;
  std::uint32_t run_ = 0;
  std::uint64_t since_us_ = 0;       //!< [us] entry into the current state
  std::uint64_t requested_us_ = 0;   //!< [us] last recovery request
};

}  // namespace adcs::csp

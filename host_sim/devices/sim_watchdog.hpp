// Independent watchdog model. The runner polls expired() after each firmware step; on true it
// resets the board's firmware and calls note_reset(true): caused_last_reset() then reports it
// and the watchdog stays stopped until the firmware starts it again (as after a reset).
#pragma once
#include <cstdint>

#include "hal/watchdog.hpp"
#include "host_sim/devices/sim_clock.hpp"

namespace adcs::sim {

class SimWatchdog final : public hal::Watchdog {
 public:
  explicit SimWatchdog(const SimClock* clock) : clock_(clock) {}

  void start(std::uint32_t timeout_ms) override {
    timeout_us_ = static_cast<TimeUs>(timeout_ms) * 1000U;
    running_ = true;
    last_kick_us_ = clock_->time_us();
  }
  void kick() override { last_kick_us_ = clock_->time_us(); }
  bool caused_last_reset() const override { return by_watchdog_; }

  bool running() const { return running_; }
  /// True once more than the timeout elapsed since the last kick.
  bool expired() const { return running_ && clock_->time_us() - last_kick_us_ > timeout_us_; }
  /// Board reset (by the watchdog or otherwise): stops the watchdog, latches the cause.
  void note_reset(bool by_watchdog) {
    by_watchdog_ = by_watchdog;
    running_ = false;
    if (by_watchdog) ++resets_;
  }
  std::uint32_t watchdog_resets() const { return resets_; }

 private:
  const SimClock* clock_;
  TimeUs timeout_us_ = 0;
  TimeUs last_kick_us_ = 0;
  bool running_ = false;
  bool by_watchdog_ = false;
  std::uint32_t resets_ = 0;
};

}  // namespace adcs::sim

// HAL: independent watchdog. Kicked by the scheduler only when every slot ran.
#pragma once
#include <cstdint>

namespace adcs::hal {

class Watchdog {
 public:
  virtual void start(std::uint32_t timeout_ms) = 0;
  virtual void kick() = 0;
  /// True if the last reset was caused by this watchdog.
  virtual bool caused_last_reset() const = 0;

 protected:
  ~Watchdog() = default;
};

}  // namespace adcs::hal

// HAL: PWM channel (H-bridge input). Duty in 1/10000 (0..10000 = 0..100 %).
#pragma once
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::hal {

class PwmChannel {
 public:
  static constexpr std::uint16_t kFullScale = 10000;
  virtual Status set_duty(std::uint16_t duty_per_10k) = 0;
  virtual std::uint16_t duty() const = 0;

 protected:
  ~PwmChannel() = default;
};

}  // namespace adcs::hal

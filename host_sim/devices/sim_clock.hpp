// hal::Clock whose time the simulator runner sets (SimBoard::clock()).
#pragma once
#include "hal/clock.hpp"

namespace adcs::sim {

class SimClock final : public hal::Clock {
 public:
  TimeUs now_us() override { return t_us_; }
  /// The runner advances board time; going backwards is ignored (the HAL clock is monotonic).
  void set_time_us(TimeUs t_us) {
    if (t_us > t_us_) t_us_ = t_us;
  }
  TimeUs time_us() const { return t_us_; }
  double time_s() const { return static_cast<double>(t_us_) * 1e-6; }

 private:
  TimeUs t_us_ = 0;
};

}  // namespace adcs::sim

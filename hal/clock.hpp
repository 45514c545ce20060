// HAL: monotonic clock. Flight logic never reads a clock itself: firmware/ passes time in.
#pragma once
#include "common/core/stamped.hpp"

namespace adcs::hal {

class Clock {
 public:
  /// [us] monotonic time since boot; never goes backwards.
  virtual TimeUs now_us() = 0;

 protected:
  ~Clock() = default;  // interfaces are never deleted through a base pointer (no heap)
};

}  // namespace adcs::hal

// Host clock: std::chrono::steady_clock since construction.
#pragma once
#include <chrono>

#include "hal/clock.hpp"

namespace adcs::hal {

class HostClock final : public Clock {
 public:
  HostClock() : start_(std::chrono::steady_clock::now()) {}
  TimeUs now_us() override;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace adcs::hal

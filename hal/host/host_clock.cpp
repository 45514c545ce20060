#include "hal/host/host_clock.hpp"

namespace adcs::hal {

TimeUs HostClock::now_us() {
  const auto dt = std::chrono::steady_clock::now() - start_;
  return static_cast<TimeUs>(std::chrono::duration_cast<std::chrono::microseconds>(dt).count());
}

}  // namespace adcs::hal

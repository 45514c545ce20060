// SysTick as the board's monotonic clock (24-bit down-counter on the processor clock, wrap
// interrupt extends it to 64 bits). Under QEMU -icount shift=0 one instruction advances
// virtual time by 1 ns, so tick counts are deterministic instruction counts / tick_ns.
#pragma once
#include <cstdint>

#include "hal/clock.hpp"

namespace adcs::hal {

void systick_start();
void systick_wrapped();            //!< called from SysTick_Handler
std::uint64_t systick_ticks();     //!< processor-clock ticks since systick_start()

class SysTickClock final : public Clock {
 public:
  explicit SysTickClock(std::uint32_t cpu_hz) : cpu_hz_(cpu_hz) {}
  TimeUs now_us() override;

 private:
  std::uint32_t cpu_hz_;
};

}  // namespace adcs::hal

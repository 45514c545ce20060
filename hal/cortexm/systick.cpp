#include "hal/cortexm/systick.hpp"

namespace adcs::hal {
namespace {

struct SysTickRegs {
  volatile std::uint32_t csr;  //!< 0xE000E010 control and status
  volatile std::uint32_t rvr;  //!< reload value
  volatile std::uint32_t cvr;  //!< current value
};
SysTickRegs* const kSysTick = reinterpret_cast<SysTickRegs*>(0xE000E010U);
constexpr std::uint32_t kReload = 0x00FFFFFFU;
constexpr std::uint32_t kEnable = 1U, kTickInt = 2U, kClkSource = 4U;

volatile std::uint32_t g_wraps = 0;

}  // namespace

void systick_start() {
  kSysTick->csr = 0U;
  kSysTick->rvr = kReload;
  kSysTick->cvr = 0U;
  g_wraps = 0U;
  kSysTick->csr = kEnable | kTickInt | kClkSource;
  // Writing CVR clears it to 0; the first tick reloads it without a wrap interrupt. Wait for
  // that reload so the first reading is not one full period off (bounded: a few ticks).
  for (int i = 0; i < 100000 && kSysTick->cvr == 0U; ++i) {
  }
}

void systick_wrapped() { g_wraps = g_wraps + 1U; }

std::uint64_t systick_ticks() {
  // Read wraps/counter consistently: retry if a wrap happened in between (bounded).
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::uint32_t w0 = g_wraps;
    const std::uint32_t cv = kSysTick->cvr;
    const std::uint32_t w1 = g_wraps;
    if (w0 == w1) {
      return (std::uint64_t{w0} << 24) + (kReload - cv);
    }
  }
  return std::uint64_t{g_wraps} << 24;
}

TimeUs SysTickClock::now_us() { return systick_ticks() * 1000000U / cpu_hz_; }

}  // namespace adcs::hal

// ADCS1 image entry (QEMU microbit, nRF51 Cortex-M0 at 16 MHz).
#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/common/board_main.hpp"
#include "hal/cortexm/semihost_console.hpp"

namespace {
constexpr std::uint32_t kCpuHz = 16000000;  //!< [Hz] nRF51 HFCLK

void adcs1_selftests(adcs::fw::SelfTest& t) {
  adcs::fw::selftest_fixed_point(t);
  adcs::fw::selftest_containers(t);
  adcs::fw::selftest_scheduler(t);
}
}  // namespace

extern "C" int board_entry() {
  adcs::hal::SemihostConsole console;
  return adcs::fw::board_main<adcs::fw::Adcs1App>("adcs1", kCpuHz, &adcs1_selftests, console);
}

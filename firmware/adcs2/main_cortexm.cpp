// ADCS2 image entry (QEMU mps2-an386, Cortex-M4F at 25 MHz).
#include "firmware/adcs2/adcs2_app.hpp"
#include "firmware/common/board_main.hpp"
#include "hal/cortexm/semihost_console.hpp"

namespace {
constexpr std::uint32_t kCpuHz = 25000000;  //!< [Hz] MPS2 SYSCLK

void adcs2_selftests(adcs::fw::SelfTest& t) {
  adcs::fw::selftest_fixed_point(t);
  adcs::fw::selftest_containers(t);
  adcs::fw::selftest_scheduler(t);
  adcs::fw::selftest_quaternion(t);
}
}  // namespace

extern "C" int board_entry() {
  adcs::hal::SemihostConsole console;
  return adcs::fw::board_main<adcs::fw::Adcs2App>("adcs2", kCpuHz, &adcs2_selftests, console);
}

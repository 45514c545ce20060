// Entry of the negative images: runs only the (replaced) selftest_fixed_point.
#include "firmware/common/selftest.hpp"
#include "hal/cortexm/semihost_console.hpp"

extern "C" int board_entry() {
  adcs::hal::SemihostConsole console;
  adcs::fw::SelfTest t(console);
  adcs::fw::selftest_fixed_point(t);
  return t.finish("negative") == 0 ? 0 : 1;
}

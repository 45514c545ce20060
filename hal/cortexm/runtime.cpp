// Minimal C/C++ runtime pieces for the boards: the fault halt of common/, the pure-virtual
// trap, and abort(). Anything that would need the heap or exceptions is absent on purpose:
// the image check (toolchains/check_image.sh) fails the link if it appears.
#include <cstdlib>

#include "common/core/board_halt.hpp"
#include "hal/console.hpp"
#include "hal/cortexm/semihost_console.hpp"
#include "hal/cortexm/semihosting.hpp"

namespace adcs {

void board_halt(const char* file, int line) {
  hal::SemihostConsole console;
  console.print("FATAL: ADCS_ASSERT failed at ");
  console.print(file);
  console.print(":");
  console.print_int(line);
  console.print("\n");
  hal::semihost::exit(5);
}

}  // namespace adcs

extern "C" void __cxa_pure_virtual() { adcs::board_halt("pure virtual call", 0); }
extern "C" void abort() { adcs::board_halt("abort()", 0); }

// ADCS2 image sgp4_check.elf: prints the SGP4 check lines (sgp4_cases.hpp) over semihosting;
// exit status = number of TLEs that failed to parse.
#include "hal/cortexm/semihost_console.hpp"
#include "tests/target/models/sgp4_cases.hpp"

extern "C" int board_entry() {
  adcs::hal::SemihostConsole console;
  return adcs::test::run_sgp4_cases(console);
}

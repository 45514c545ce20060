// Host twin of sgp4_check.elf: the same lines from the host build (stdout).
#include "hal/host/host_console.hpp"
#include "tests/target/models/sgp4_cases.hpp"

int main() {
  adcs::hal::HostConsole console;
  return adcs::test::run_sgp4_cases(console);
}

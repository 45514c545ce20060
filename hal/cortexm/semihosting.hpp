// ARM semihosting (bkpt 0xAB), used by the QEMU board support: console output, the
// command line (boot mode) and the exit status that qemu-system-arm returns to the runner.
// On a real board without a debugger these calls would fault: only the QEMU BSP uses them.
#pragma once
#include <cstddef>
#include <cstdint>

namespace adcs::hal::semihost {

void write0(const char* text);
/// Copies the command line given to QEMU with -append into buf (NUL-terminated).
bool command_line(char* buf, std::size_t len);
/// Ends the simulation; qemu-system-arm exits with this status.
[[noreturn]] void exit(int status);

}  // namespace adcs::hal::semihost

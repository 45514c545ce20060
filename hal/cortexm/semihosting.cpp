#include "hal/cortexm/semihosting.hpp"

namespace adcs::hal::semihost {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysGetCmdline = 0x15;
constexpr int kSysExit = 0x18;
constexpr int kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

int call(int op, const void* arg) {
  register int r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write0(const char* text) { (void)call(kSysWrite0, text); }

bool command_line(char* buf, std::size_t len) {
  struct {
    char* buf;
    std::size_t len;
  } block{buf, len};
  return call(kSysGetCmdline, &block) == 0;
}

void exit(int status) {
  // SYS_EXIT_EXTENDED carries the status on 32-bit ARM; SYS_EXIT is the fallback (0 or 1).
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  (void)call(kSysExitExtended, block);
  (void)call(kSysExit, reinterpret_cast<const void*>(status == 0 ? kAdpStoppedApplicationExit : 0x20023U));
  for (;;) {
  }
}

}  // namespace adcs::hal::semihost

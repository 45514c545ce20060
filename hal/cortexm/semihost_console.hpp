// Console on the QEMU boards: semihosting SYS_WRITE0.
#pragma once
#include "hal/console.hpp"
#include "hal/cortexm/semihosting.hpp"

namespace adcs::hal {

class SemihostConsole final : public Console {
 public:
  void write(const char* text) override { semihost::write0(text); }
};

}  // namespace adcs::hal

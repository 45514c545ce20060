#include "hal/host/host_console.hpp"

#include <cstdio>

namespace adcs::hal {

void HostConsole::write(const char* text) {
  std::fputs(text, stdout);
  std::fflush(stdout);
}

}  // namespace adcs::hal

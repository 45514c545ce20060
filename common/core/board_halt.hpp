// The last resort after a failed assertion: provided once per platform (hal/host or
// hal/cortexm), so common/ needs no platform #ifdef.
#pragma once

namespace adcs {
[[noreturn]] void board_halt(const char* file, int line);
}  // namespace adcs

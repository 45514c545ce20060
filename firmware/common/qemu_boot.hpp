// Boot mode of the QEMU board support package: the command line given to qemu-system-arm
// with -append selects what the image does. A flight board boots straight into "flight".
//   "selftest"    run the core-library checks, exit 0 if all pass
//   "run SECONDS" run the application for SECONDS of board time, print counters, exit 0
//   "" / other    flight: run forever
#pragma once
#include <cstdint>

namespace adcs::fw {

enum class BootMode : std::uint8_t { Flight, SelfTest, Run };

struct BootRequest {
  BootMode mode = BootMode::Flight;
  std::uint32_t seconds = 0;  //!< [s] for BootMode::Run
};

/// Parses a NUL-terminated command line (never reads past the terminator).
BootRequest parse_boot_request(const char* cmdline);

}  // namespace adcs::fw

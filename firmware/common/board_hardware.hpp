// The HAL objects a board application drives, handed in by whoever owns them: the board's
// main (QEMU: null devices), host_sim's SimBoard, or a unit test's fakes. Pointers where a
// fixed number of like interfaces is needed; nullptr means "not fitted" (a magnetometer) or
// "not wired" (a coil output, which is then simply not written).
#pragma once
#include <cstdint>

#include "drivers/hbridge/hbridge.hpp"
#include "drivers/magnetometer/hmc6343.hpp"
#include "hal/clock.hpp"
#include "hal/gpio.hpp"
#include "hal/i2c.hpp"
#include "hal/pwm.hpp"

namespace adcs::fw {

inline constexpr int kMagUnits = 2;  //!< two magnetometers per MCU (seed 001 §3.5.2)

struct BoardHardware {
  hal::Clock& clock;
  hal::GpioPin& arbitration;  //!< ADCS1: input (high = ADCS2 holds the coils); ADCS2: output
  hal::I2cMaster* mag_bus[kMagUnits] = {nullptr, nullptr};  //!< unit A, B (separate buses)
  std::uint8_t mag_addr7[kMagUnits] = {drivers::hmc6343::kAddr7, drivers::hmc6343::kAddr7};
  drivers::CoilOutputs coils{};  //!< pwm[3] x, y, z; enable[9] drivers 1..9
};

}  // namespace adcs::fw

// fw::BoardHardware wired to the fakes (tests/unit/drivers/fakes.hpp): both magnetometer buses,
// the three PWM channels and the nine driver enables, for the application tests on fakes.
#pragma once
#include "firmware/common/board_hardware.hpp"
#include "fakes.hpp"

namespace fakes {

inline adcs::fw::BoardHardware board_hardware(Clock& clock, Gpio& arb, Hmc6343Bus (&bus)[2], Pwm (&pwm)[3],
                                              Gpio (&en)[9]) {
  adcs::fw::BoardHardware h{clock, arb};
  h.mag_bus[0] = &bus[0];
  h.mag_bus[1] = &bus[1];
  for (int i = 0; i < 3; ++i) h.coils.pwm[i] = &pwm[i];
  for (int i = 0; i < 9; ++i) h.coils.enable[i] = &en[i];
  return h;
}

}  // namespace fakes

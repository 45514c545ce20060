// A static stand-in for the ADCS2 board ADC (host_sim/devices/sim_board.hpp channel map):
// gyros at their 1.35 V null voltage (plus an x offset a test can set), the six photodiodes lit
// by a fixed Sun (sun_B, default (0.6, 0.5, 0.62)), the temperature channels at 28 °C; and the
// estimation slot's 1 Hz cadence on it. They let the estimation task initialise and run in a unit
// test without the simulator.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "hal/adc.hpp"

namespace adcs::test {

class StaticBoardAdc final : public hal::Adc {
 public:
  Status read(std::uint8_t ch, std::uint16_t& counts) override {
    double v = 0.0;
    if (ch <= 2) v = 1.35;  // gyros: zero rate
    if (ch == 0) v += gyro_x_V;
    if (ch >= 3 && ch <= 8) {
      const int f = ch - 3;
      const double c = (f % 2 == 0 ? 1.0 : -1.0) * sun_B[f / 2];
      v = ((c > 0.0 ? c : 0.0) * 170e-6 + 1.7e-6) * 15e3;
    }
    if (ch >= 21 && ch <= 26) v = 0.78;  // 28 °C
    counts = static_cast<std::uint16_t>(v / 3.3 * 65535.0);
    return Status::Ok;
  }
  std::uint8_t resolution_bits() const override { return 16; }
  std::uint32_t reference_uV() const override { return 3300000u; }
  double gyro_x_V = 0.0;  //!< [V] added to the x gyro's null voltage
  double sun_B[3] = {0.6, 0.5, 0.62};  //!< Sun direction in B (face currents ∝ its components)
};

/// n seconds of the ADCS2 estimation slot: ten 10 Hz gyro samples, then one step with the field
/// sample mag stamped at the step's time. coils: each 10 Hz sample also hands mag's realised
/// dipole (m_avg_B_uAm2) to sample_dipole, as the control slot does. now advances by n s.
inline void run_estimation_seconds(fw::EstimationTask& t, int n, TimeUs& now, fw::DetumbleTelemetry mag,
                                   bool coils = false) {
  for (int s = 0; s < n; ++s) {
    for (int i = 0; i < 10; ++i) {
      t.sample_gyro(now + TimeUs(i) * 100000u);
      if (coils) t.sample_dipole(mag);
    }
    now += 1000000u;
    mag.b_t_us = now;
    t.step(now, mag);
  }
}

}  // namespace adcs::test

#include "drivers/gyro/analog_gyro.hpp"

#include <cmath>

namespace adcs::drivers {

float AnalogGyro::rate_from_voltage(int a, float v, float temp_C) const {
  float v0 = cfg_.zero_rate_V[a];
  float s = cfg_.sensitivity_V_per_rad_s[a];
  if (std::isfinite(temp_C)) {
    const float dT = temp_C - cfg_.t_ref_C;
    v0 += cfg_.null_drift_V_per_K[a] * dT;
    s *= 1.0f + cfg_.sensitivity_tc_per_K[a] * dT;
  }
  return (v - v0) / s;
}

Stamped<GyroSample> AnalogGyro::read(TimeUs t_us, float temp_C) {
  Stamped<GyroSample> out;
  out.t_us = t_us;
  out.valid = false;
  if (adc_ == nullptr) return out;
  const float vref = float(adc_->reference_uV()) * 1e-6f;
  const float full = float((1u << adc_->resolution_bits()) - 1u);
  float w_S[3] = {0.0f, 0.0f, 0.0f};
  bool ok_S[3] = {false, false, false};
  bool read_S[3] = {false, false, false};
  bool sat_S[3] = {false, false, false};
  std::uint16_t counts_S[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    std::uint16_t counts = 0;
    if (!ok(adc_->read(cfg_.channel[a], counts))) {
      ++faults_.read_errors;
      continue;
    }
    counts_S[a] = counts;
    const float v = float(counts) * vref / full;
    if (v <= cfg_.rail_margin_V || v >= vref - cfg_.rail_margin_V) {
      ++faults_.rail;
      continue;
    }
    read_S[a] = true;
    w_S[a] = rate_from_voltage(a, v, temp_C);
    if (!(std::fabs(w_S[a]) < cfg_.range_rad_s)) {
      ++faults_.range;
      sat_S[a] = true;
      continue;
    }
    ok_S[a] = true;
  }
  for (int i = 0; i < 3; ++i) {
    const int a = cfg_.axis[i] < 3 ? cfg_.axis[i] : 0;
    const auto bit = std::uint8_t(1u << i);
    out.value.omega_B[i] = float(cfg_.sign[i]) * w_S[a];
    out.value.counts[i] = counts_S[a];
    if (ok_S[a]) out.value.axis_valid = std::uint8_t(out.value.axis_valid | bit);
    if (read_S[a]) out.value.axis_read = std::uint8_t(out.value.axis_read | bit);
    if (sat_S[a]) out.value.axis_saturated = std::uint8_t(out.value.axis_saturated | bit);
  }
  out.value.temp_compensated = std::isfinite(temp_C);
  out.valid = out.value.axis_valid == 0x7u;
  if (out.valid) ++faults_.samples;
  return out;
}

}  // namespace adcs::drivers

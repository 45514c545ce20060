#include "drivers/sunsensor/sun_panels.hpp"

#include <cmath>

namespace adcs::drivers {

void SunPanels::enable(std::uint8_t mask) {
  enabled_ = std::uint8_t(mask & 0x3Fu);
  for (int f = 0; f < kSunFaces; ++f) {
    if (cfg_.enable[f] != nullptr) cfg_.enable[f]->write(((enabled_ >> f) & 1u) != 0u);
  }
}

bool SunPanels::volts(std::uint8_t ch, float& v) {
  std::uint16_t counts = 0;
  if (!ok(adc_->read(ch, counts))) {
    ++faults_.read_errors;
    return false;
  }
  const float vref = float(adc_->reference_uV()) * 1e-6f;
  v = float(counts) * vref / float((1u << adc_->resolution_bits()) - 1u);
  return true;
}

Stamped<SunPanelsSample> SunPanels::read(TimeUs t_us) {
  Stamped<SunPanelsSample> out;
  out.t_us = t_us;
  out.valid = false;
  if (adc_ == nullptr) return out;
  const float vref = float(adc_->reference_uV()) * 1e-6f;
  SunPanelsSample& s = out.value;
  for (int f = 0; f < kSunFaces; ++f) {
    s.t_C[f] = NAN;
    if (((enabled_ >> f) & 1u) == 0u) {
      ++faults_.disabled;
      continue;
    }
    float v = 0.0f;
    if (volts(cfg_.temp_channel[f], v)) s.t_C[f] = (v - cfg_.temp_offset_V) / cfg_.temp_V_per_C;
    if (!volts(cfg_.pd_channel[f], v)) continue;
    s.i_A[f] = v / cfg_.transimpedance_ohm;
    if (v >= vref - cfg_.sat_margin_V) {
      ++faults_.saturated;
      s.saturated_mask = std::uint8_t(s.saturated_mask | (1u << f));
      continue;
    }
    s.valid_mask = std::uint8_t(s.valid_mask | (1u << f));
  }
  out.valid = s.valid_mask == 0x3Fu;
  if (out.valid) ++faults_.samples;
  return out;
}

}  // namespace adcs::drivers

#include "host_sim/devices/sim_adc.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace adcs::sim {

void SimAdc::connect(std::uint8_t channel, Source source) {
  if (src_.size() <= channel) src_.resize(static_cast<std::size_t>(channel) + 1);
  src_[channel] = std::move(source);
}

double SimAdc::volts_to_counts(double v) const {
  const double full = std::ldexp(1.0, bits_) - 1.0;
  return v / v_ref_ * full;
}

Status SimAdc::read(std::uint8_t channel, std::uint16_t& counts) {
  if (channel >= src_.size() || !src_[channel]) return Status::InvalidArgument;
  const double full = std::ldexp(1.0, bits_) - 1.0;
  double c = volts_to_counts(src_[channel]());
  if (noise_ > 0.0) c += noise_ * rng_.gauss();
  counts = static_cast<std::uint16_t>(std::clamp(std::nearbyint(c), 0.0, full));
  return Status::Ok;
}

}  // namespace adcs::sim

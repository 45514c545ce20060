// Board ADC model: a hal::Adc whose channels are analog voltage sources (device models).
// counts = round(V / V_ref · (2^bits − 1) + N(0, σ_counts)), clamped to 0..2^bits − 1.
// 16 bits, 3.3 V reference (seed 001 §3.5.2). Unconnected channels return InvalidArgument.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "hal/adc.hpp"
#include "host_sim/devices/rng.hpp"

namespace adcs::sim {

class SimAdc final : public hal::Adc {
 public:
  using Source = std::function<double()>;  //!< [V] channel voltage at the present time
  SimAdc(std::uint8_t bits, double v_ref, double noise_counts, Rng rng)
      : bits_(bits), v_ref_(v_ref), noise_(noise_counts), rng_(rng) {}

  void connect(std::uint8_t channel, Source source);
  /// The source of a channel (empty if unconnected): fault injection saves and restores it.
  Source source(std::uint8_t channel) const { return channel < src_.size() ? src_[channel] : Source{}; }

  Status read(std::uint8_t channel, std::uint16_t& counts) override;
  std::uint8_t resolution_bits() const override { return bits_; }
  std::uint32_t reference_uV() const override { return static_cast<std::uint32_t>(v_ref_ * 1e6 + 0.5); }

  /// Counts for a voltage (noise-free), for tests and drivers' inverse mapping.
  double volts_to_counts(double v) const;

 private:
  std::uint8_t bits_;
  double v_ref_;
  double noise_;
  Rng rng_;
  std::vector<Source> src_;
};

}  // namespace adcs::sim

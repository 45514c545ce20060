// Conditioning of one current channel (photodiode or solar cell): dark-current subtraction
// (seed 001 §3.1.3), temperature correction (seed 000 §3.8) and normalisation by the
// calibrated maximum current (seed 001 §3.1.3, seed 000 §3.8 cosine law I/I_max = cos α).
//
// Temperature: seed 000 §3.8 writes I_T = I + dI/dT (T − T_ref) (additive, dI/dT of the
// short-circuit current at normal incidence). The short-circuit current is proportional to
// the photon flux, so its temperature coefficient scales with illumination:
// I_T = I (1 + (dI/dT / I_max)(T − T_ref)); both agree at α = 0. TempModel selects; the
// proportional form is the default (it is also what host_sim/devices models).
#pragma once
#include <cstdint>

namespace adcs::est::sun {

enum class TempModel : std::uint8_t { Proportional = 0, Additive };

struct ChannelCal {
  float i_max_A = 1.0f;    //!< [A] current at normal incidence, E_cal, T_ref
  float i_dark_A = 0.0f;   //!< [A] dark current (measured before flight)
  float di_dT_A_K = 0.0f;  //!< [A/K] short-circuit current temperature gradient
  float t_ref_C = 28.0f;   //!< [°C] reference temperature of i_max_A
  float i_sat_A = 1e9f;    //!< [A] saturation (ADC full scale) current
};

struct NormalisedCurrent {
  float c = 0.0f;          //!< [-] I/I_max at E_cal and T_ref: cos α for direct sunlight
  bool saturated = false;  //!< raw current at or above i_sat_A
};

/// Raw current i_A [A] at face temperature t_C [°C] -> normalised cosine.
NormalisedCurrent normalise_current(const ChannelCal& cal, float i_A, float t_C, TempModel model);

}  // namespace adcs::est::sun

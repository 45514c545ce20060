// Sun vector from one current sensor per face (six photodiodes, six solar cells/panels).
// Input: normalised cosines c[f] = I_f / I_max,f (current_cal.hpp), faces +x −x +y −y +z −z,
// albedo already subtracted if compensated (albedo_onboard.hpp).
//
//  * sun_three_largest: seed 001 §3.1.3 (AAUSAT3 photodiodes): the three faces with the
//    largest currents form the vector Σ c_f n_f. If the three largest contain an opposite
//    pair (possible with albedo on the night-side face), the seed's rule has no meaning;
//    we then keep the larger of each pair, i.e. the max-current rule below.
//  * sun_standard:   seed 000 §3.8 (E_inc/E_cal) ŝ = (c1 − c2, c3 − c4, c5 − c6).
//  * sun_max_current: seed 000 §3.8 per axis the larger of the pair, signed.
// Components with c ≤ lit_cos (α ≥ 85°, seed 000 §3.8) count as 0: the cosine law no
// longer holds and the current is lost in the noise.
// Unit-norm fix (seed 000 §5.3): with three lit faces the smallest component, the noisiest,
// is replaced by ±sqrt(1 − s_a² − s_b²), sign from the lit face. It needs E_inc/E_cal
// (e_ratio) right: a 3.4 % annual change of the solar flux is an error of the same order.
#pragma once
#include "estimation/sunsensor/current_cal.hpp"
#include "estimation/sunsensor/sun_types.hpp"

namespace adcs::est::sun {

struct SixFaceConfig {
  float lit_cos = 0.0871557f;  //!< [-] cos 85°: below, the face counts as dark (seed 000 §3.8)
  float eclipse_cos = 0.3f;     //!< [-] max c below this: eclipse (in sunlight max c ≥ 1/√3)
  float e_ratio = 1.0f;         //!< [-] E_inc / E_cal (solar flux now over calibration flux)
  int min_lit = 2;              //!< [-] fewer lit faces: TooFewLit
  bool unit_norm_fix = true;    //!< seed 000 §5.3 smallest-component replacement
  float sigma_rad = 0.0581f;    //!< [rad] declared 1σ: 3.33° (seed 001 §4.6.2)
  //! [-] 1σ of one lit normalised component for SunVectorMeas::var_B (photodiode noise 0.5 µA
  //! over I_max 170 µA = 0.003, plus ~1 % calibration/temperature residual).
  float component_sigma = 0.01f;
};

/// Conditions six raw currents; returns true if any channel is saturated.
bool normalise_faces(const ChannelCal (&cal)[kFaces], const float (&i_A)[kFaces],
                     const float (&t_C)[kFaces], TempModel model, float (&c)[kFaces]);

SunVectorMeas sun_three_largest(const SixFaceConfig& cfg, const float (&c)[kFaces]);
SunVectorMeas sun_standard(const SixFaceConfig& cfg, const float (&c)[kFaces]);
SunVectorMeas sun_max_current(const SixFaceConfig& cfg, const float (&c)[kFaces]);

/// Seed 000 §5.3 on an unnormalised (E_inc/E_cal)-scaled vector v (|v| ≈ 1) whose three
/// components all come from lit faces: smallest |component| from the unit-norm constraint.
math::Vec3f unit_norm_fix(const math::Vec3f& v);

}  // namespace adcs::est::sun

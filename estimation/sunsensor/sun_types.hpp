// Common types of the onboard sun-vector algorithms (float, ADCS2).
// Face order everywhere: 0..5 = +x −x +y −y +z −z (the device models' order, seed 000 §3.8
// current pairs (1,2) x, (3,4) y, (5,6) z).
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/math/types.hpp"

namespace adcs::est::sun {

constexpr int kFaces = 6;

/// Why an estimate is (in)valid.
enum class SunFlag : std::uint8_t {
  Ok = 0,
  Eclipse,     //!< no face sees more than SunConfig::eclipse_cos (no direct sunlight)
  TooFewLit,   //!< fewer lit sensors than the algorithm needs
  Saturated,   //!< a channel at or above its saturation current
  Degenerate,  //!< geometry without a solution (cones do not intersect, zero vector)
};

struct SunVectorMeas {
  math::Vec3f s_B = math::Vec3f::UnitX();  //!< [-] unit vector to the Sun, body axes
  float sigma_rad = 0.0f;                  //!< [rad] declared 1σ angular accuracy
  std::uint8_t n_lit = 0;                  //!< lit sensors used / available
  //! [-] variance of each body component of s_B (unit-vector units) from the geometry: a lit
  //! component gets the current noise, an axis without a lit face (α ≥ 85° cut) the cut
  //! interval, the albedo-compensated algorithms add the albedo-model uncertainty. Zero: not
  //! computed by this algorithm (use sigma_rad).
  math::Vec3f var_B = math::Vec3f::Zero();
  SunFlag flag = SunFlag::Degenerate;
};

using SunEstimate = Stamped<SunVectorMeas>;

/// Unit outward normal of face f (0..5 = +x −x +y −y +z −z).
inline math::Vec3f face_normal_B(int f) {
  math::Vec3f n = math::Vec3f::Zero();
  n[f / 2] = (f % 2 == 0) ? 1.0f : -1.0f;
  return n;
}

inline SunEstimate stamp(const SunVectorMeas& m, TimeUs t_us) {
  SunEstimate e;
  e.value = m;
  e.t_us = t_us;
  e.valid = m.flag == SunFlag::Ok;
  return e;
}

}  // namespace adcs::est::sun

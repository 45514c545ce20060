// TEME (N) <-> ECEF (E) through GMST, as SGP4 users do (Vallado et al. 2006, AIAA 2006-6753,
// §"TEME"; Vallado 4th ed. Eq. 3-90 without polar motion):
//   r_E = R3(θ_GMST) r_N,   v_E = R3(θ_GMST) v_N − ω⊕ × r_E.
// Polar motion (x_p, y_p ≲ 0.5", ≲ 15 m on the ground) and UT1 − UTC are neglected, so E is
// the pseudo Earth-fixed frame PEF of Vallado; for IGRF this is far below model error.
// θ_GMST comes from estimation/time/gmst.hpp with the same UTC instant that fed SGP4.
#pragma once
#include "common/math/types.hpp"
#include "estimation/frames/rotations.hpp"

namespace adcs::est {

/// Earth rotation rate [rad/s] (Vallado Eq. 3-40, the rate consistent with GMST-82 and TEME).
template <class T> inline constexpr T kOmegaEarth = T(7.292115146706979e-5);

/// dcm_EN for a GMST angle [rad]: v_E = dcm_EN * v_N.
template <class T>
math::Mat3<T> dcm_EN(T gmst_rad) { return rot3(gmst_rad); }

/// Position in E from position in N (any length unit).
template <class T>
math::Vec3<T> r_E_from_N(const math::Vec3<T>& r_N, T gmst_rad) { return dcm_EN(gmst_rad) * r_N; }

/// Velocity relative to the rotating Earth, in E [unit/s]: v_E = dcm_EN v_N − ω⊕ ẑ × r_E.
template <class T>
math::Vec3<T> v_E_from_N(const math::Vec3<T>& r_N, const math::Vec3<T>& v_N, T gmst_rad) {
  const math::Mat3<T> c = dcm_EN(gmst_rad);
  const math::Vec3<T> r_E = c * r_N;
  return c * v_N - math::Vec3<T>(T(0), T(0), kOmegaEarth<T>).cross(r_E);
}

/// Position in N from position in E.
template <class T>
math::Vec3<T> r_N_from_E(const math::Vec3<T>& r_E, T gmst_rad) {
  return dcm_EN(gmst_rad).transpose() * r_E;
}

}  // namespace adcs::est

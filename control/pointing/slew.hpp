// Slew reference (§6.6.2, issue H): R starts at rest at q_R0N at t0 and turns about an axis
// fixed in N, its rate ramped at a constant acceleration α up to ω_max, then constant.
// slew_start() takes the orbit normal ĥ = unit(r × v) at the start: the axis about which the
// line of sight of a zenith pass turns, prograde like the orbit frame
// (tests/unit/pointing/slew_reference_test.cpp checks it against the Aalborg reference).
// With τ = t − t0 and T = ω_max / α:
//   q_RN(t) = compose(from_axis_angle(a_R, θ), q_R0N),  a_R = C_R0N a_N (unchanged by the turn),
//   θ = ½ α τ² (τ < T), ω_max (τ − T/2) after, mod 2π;
//   omega_RN_R = min(α τ, ω_max) a_R,  omega_dot_RN_R = α a_R while τ < T, 0 after.
// docs/POINTING.md "Session 9: the slew reference".
#pragma once
#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

struct SlewStart {
  Quatf q_R0N{};                 //!< attitude of R at t0
  Vec3f axis_N = Vec3f::Zero();  //!< unit turn axis, N components
  float rate_rad_s = 0.0F;       //!< [rad/s] final turn rate ω_max (≥ 0)
  float accel_rad_s2 = 0.0F;     //!< [rad/s²] ramp α (> 0)
  TimeUs t0_us = 0;              //!< start time
  bool valid = false;
};

/// Start at q_BN (the body at entry: no initial error) about the orbit normal of nav.
/// Invalid if nav is invalid, r ∥ v, q_BN is not unit, rate_rad_s is negative or accel_rad_s2
/// not positive (or either not finite).
[[nodiscard]] SlewStart slew_start(const Quatf& q_BN, const NavInput& nav, float rate_rad_s, float accel_rad_s2);

/// The reference at t_us; invalid before t0 or for an invalid start.
[[nodiscard]] StampedReference slew_reference(const SlewStart& s, TimeUs t_us);

}  // namespace adcs::control::pointing

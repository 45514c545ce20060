#include "control/pointing/slew.hpp"

#include <cmath>

#include "control/pointing/inertial_hold.hpp"

namespace adcs::control::pointing {

SlewStart slew_start(const Quatf& q_BN, const NavInput& nav, float rate_rad_s, float accel_rad_s2) {
  SlewStart s;
  const Vec3f h = nav.r_N_km.cross(nav.v_N_km_s);
  const float hn = h.norm();
  const StampedReference start = inertial_hold_reference(q_BN, nav.t_us);  // unit check, normalised
  if (!nav.valid || !(hn > 1e-3F) || !start.valid || !(rate_rad_s >= 0.0F) || !std::isfinite(rate_rad_s) ||
      !(accel_rad_s2 > 0.0F) || !std::isfinite(accel_rad_s2)) {
    return s;
  }
  s.q_R0N = start.value.q_RN;
  s.axis_N = h / hn;
  s.rate_rad_s = rate_rad_s;
  s.accel_rad_s2 = accel_rad_s2;
  s.t0_us = nav.t_us;
  s.valid = true;
  return s;
}

StampedReference slew_reference(const SlewStart& s, TimeUs t_us) {
  constexpr float kTwoPi = 6.283185307F;
  StampedReference out;
  out.t_us = t_us;
  if (!s.valid || t_us < s.t0_us) return out;
  const float tau = static_cast<float>(t_us - s.t0_us) * 1e-6F;
  const float ramp_s = s.rate_rad_s / s.accel_rad_s2;  // T
  const bool ramping = tau < ramp_s;
  const float theta = ramping ? 0.5F * s.accel_rad_s2 * tau * tau : s.rate_rad_s * (tau - 0.5F * ramp_s);
  const Vec3f a_R = math::rotate(s.q_R0N, s.axis_N);
  out.value.q_RN = math::normalized(math::compose(math::from_axis_angle(a_R, std::fmod(theta, kTwoPi)), s.q_R0N));
  out.value.omega_RN_R = (ramping ? s.accel_rad_s2 * tau : s.rate_rad_s) * a_R;
  if (ramping) out.value.omega_dot_RN_R = s.accel_rad_s2 * a_R;
  out.valid = true;
  return out;
}

}  // namespace adcs::control::pointing

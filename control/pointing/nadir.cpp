#include "control/pointing/nadir.hpp"

#include "control/pointing/triad.hpp"

namespace adcs::control::pointing {

StampedReference nadir_reference(const NavInput& nav) {
  StampedReference out;
  out.t_us = nav.t_us;
  if (!nav.valid) {
    return out;
  }
  const Vec3f& r = nav.r_N_km;
  const Vec3f& v = nav.v_N_km_s;
  Triad e, e_dot;
  // p = −r (nadir), s = v with ṡ = two-body acceleration.
  if (!make_triad(-r, -v, v, two_body_accel(r), e, e_dot)) {
    return out;
  }
  const float r2 = r.squaredNorm();
  const float h = r.cross(v).norm();
  out.value.q_RN = math::from_dcm(dcm_from_triad(e));
  out.value.omega_RN_R = Vec3f(0.0F, -h / r2, 0.0F);
  out.value.omega_dot_RN_R = Vec3f(0.0F, 2.0F * h * r.dot(v) / (r2 * r2), 0.0F);
  out.valid = true;
  return out;
}

}  // namespace adcs::control::pointing

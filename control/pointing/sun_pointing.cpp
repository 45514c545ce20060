#include "control/pointing/sun_pointing.hpp"

#include <cmath>

namespace adcs::control::pointing {

namespace {

/// Orthonormal triad [p̂, ŝ⊥, p̂ × ŝ⊥] as columns; false if p ∥ s or either is ~0.
bool triad_columns(const Vec3f& p, const Vec3f& s, float min_sin, Mat3f& t) {
  const float pn = p.norm(), sn = s.norm();
  if (!(pn > 1e-6F) || !(sn > 1e-6F) || !std::isfinite(pn) || !std::isfinite(sn)) {
    return false;
  }
  const Vec3f e1 = p / pn;
  const Vec3f w = e1.cross(s / sn);
  const float wn = w.norm();
  if (!(wn > min_sin)) {
    return false;
  }
  const Vec3f e3 = w / wn;
  t.col(0) = e1;
  t.col(1) = e3.cross(e1);
  t.col(2) = e3;
  return true;
}

}  // namespace

Status SunPointingReference::configure(const Vec3f& a_B, const Vec3f& c_B) {
  Mat3f t;
  if (!triad_columns(a_B, c_B, 1e-3F, t)) {
    return Status::InvalidArgument;
  }
  t_B_ = t;
  configured_ = true;
  return Status::Ok;
}

StampedReference SunPointingReference::evaluate(const NavInput& nav) const {
  StampedReference out;
  out.t_us = nav.t_us;
  if (!configured_ || !nav.sun_valid) {
    return out;
  }
  Mat3f t_N;
  const bool have_h = nav.valid && triad_columns(nav.sun_N, nav.r_N_km.cross(nav.v_N_km_s),
                                                  kSunSecondaryMinSin, t_N);
  if (!have_h && !triad_columns(nav.sun_N, Vec3f::UnitZ(), kSunSecondaryMinSin, t_N) &&
      !triad_columns(nav.sun_N, Vec3f::UnitX(), kSunSecondaryMinSin, t_N)) {
    return out;
  }
  out.value.q_RN = math::from_dcm(Mat3f(t_B_ * t_N.transpose()));
  out.valid = true;
  return out;
}

}  // namespace adcs::control::pointing

// Frame from a primary axis and a secondary direction, and the frame's angular rate from the
// rates of its axes (used by the nadir and ground-station references).
//   z_R = primary unit vector, y_R = (z_R × s)/|z_R × s|, x_R = y_R × z_R
// (seed 001 §2.2.3 builds the orbit frame this way with z = −r̂, s = v).
// Rates: each axis e_i (N components) obeys ė_i = ω_RN × e_i, so in R components
//   ω_x = ė_y · e_z,  ω_y = ė_z · e_x,  ω_z = ė_x · e_y.
// Unit-vector rate: d(u/|u|)/dt = (u̇ − û (û·u̇)) / |u|.
#pragma once
#include <cmath>

#include "control/pointing/reference.hpp"

namespace adcs::control::pointing {

struct Triad {
  Vec3f x = Vec3f::Zero(), y = Vec3f::Zero(), z = Vec3f::Zero();  //!< R axes, N components
};

/// Unit vector of u and its rate from u̇. false if |u| is ~0 or non-finite.
inline bool unit_rate(const Vec3f& u, const Vec3f& u_dot, Vec3f& e, Vec3f& e_dot) {
  const float n = u.norm();
  if (!(n > 1e-6F) || !std::isfinite(n)) {
    return false;
  }
  e = u / n;
  e_dot = (u_dot - e * e.dot(u_dot)) / n;
  return true;
}

/// Triad and triad rate from the primary direction p (not necessarily unit) and the
/// secondary direction s with their rates. false if p ~ 0 or p ∥ s (|ẑ × ŝ| < 1e-4 |s|).
inline bool make_triad(const Vec3f& p, const Vec3f& p_dot, const Vec3f& s, const Vec3f& s_dot,
                       Triad& e, Triad& e_dot) {
  if (!unit_rate(p, p_dot, e.z, e_dot.z)) {
    return false;
  }
  const Vec3f u = e.z.cross(s);
  if (!(u.norm() > 1e-4F * s.norm())) {
    return false;
  }
  const Vec3f u_dot = e_dot.z.cross(s) + e.z.cross(s_dot);
  if (!unit_rate(u, u_dot, e.y, e_dot.y)) {
    return false;
  }
  e.x = e.y.cross(e.z);
  e_dot.x = e_dot.y.cross(e.z) + e.y.cross(e_dot.z);
  return true;
}

/// dcm_RN: the R axes as rows (v_R = dcm_RN v_N).
inline Mat3f dcm_from_triad(const Triad& e) {
  Mat3f m;
  m.row(0) = e.x.transpose();
  m.row(1) = e.y.transpose();
  m.row(2) = e.z.transpose();
  return m;
}

/// omega_RN_R from the axes and their rates (see the header comment).
inline Vec3f omega_from_triad(const Triad& e, const Triad& e_dot) {
  return Vec3f(e_dot.y.dot(e.z), e_dot.z.dot(e.x), e_dot.x.dot(e.y));
}

/// Two-body acceleration [km/s²] at r [km] (J2 and drag neglected: they change the
/// reference rate by < 1e-3 of the orbit rate).
inline Vec3f two_body_accel(const Vec3f& r_N_km) {
  const float rn = r_N_km.norm();
  return r_N_km * (-kMuEarthKm3 / (rn * rn * rn));
}

}  // namespace adcs::control::pointing

// Test helpers: two-body RK4 propagation in double and NavInput construction.
#pragma once
#include <cmath>

#include "control/pointing/reference.hpp"

namespace adcs::control::pointing::testing {

using math::Vec3d;

struct State { Vec3d r, v; };  // [km], [km/s]

inline Vec3d accel(const Vec3d& r) {
  const double rn = r.norm();
  return -398600.4418 / (rn * rn * rn) * r;
}

/// Two-body propagation by dt [s] with n RK4 steps.
inline State propagate(State s, double dt, int n = 20) {
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const Vec3d k1r = s.v, k1v = accel(s.r);
    const Vec3d k2r = s.v + 0.5 * h * k1v, k2v = accel(s.r + 0.5 * h * k1r);
    const Vec3d k3r = s.v + 0.5 * h * k2v, k3v = accel(s.r + 0.5 * h * k2r);
    const Vec3d k4r = s.v + h * k3v, k4v = accel(s.r + h * k3r);
    s.r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    s.v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return s;
}

inline NavInput nav_of(const State& s, double gmst = 0.0) {
  NavInput n;
  n.r_N_km = s.r.cast<float>();
  n.v_N_km_s = s.v.cast<float>();
  n.gmst_rad = static_cast<float>(gmst);
  n.valid = true;
  return n;
}

/// Rate [rad/s] in R(t) components from q_RN at t−h and t+h (central difference).
inline Vec3d fd_rate(const math::Quatf& q_minus, const math::Quatf& q_plus, double h) {
  const math::Quatd d = math::compose(q_plus.cast<double>(), math::inverse(q_minus.cast<double>()));
  return math::to_rotation_vector(d) / (2 * h);
}

}  // namespace adcs::control::pointing::testing

// Minimal closed-loop truth model for the B-dot tests (host only): rigid body with the seed's
// inertia (Table B.2), permanent magnet (Table 3.6), coils with on-time averaging, circular
// orbit (630 km, i = 98°, §4) in a centred, non-rotating dipole field (g10 = −29 400 nT).
// Not a substitute for host_sim; it only has to rank controllers and exercise the code.
#pragma once
#include <cmath>
#include <random>

#include "common/math/quaternion.hpp"
#include "control/bdot/bdot.hpp"

namespace adcs::control::bdot::testsim {

using math::Quatd;
using math::Vec3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 3.986004418e14;       // [m³/s²]
constexpr double kRe = 6371.2e3;             // [m] IGRF reference radius
constexpr double kA = 6371.0e3 + 630.0e3;    // [m]
inline double mean_motion() { return std::sqrt(kMu / (kA * kA * kA)); }
inline double orbit_period() { return 2 * kPi / mean_motion(); }

/// Field [T] in the inertial frame at time t along the circular orbit.
inline Vec3d field_N(double t) {
  const double u = mean_motion() * t, inc = 98.0 * kDeg;
  const Vec3d r_hat(std::cos(u), std::sin(u) * std::cos(inc), std::sin(u) * std::sin(inc));
  const Vec3d m_hat(0, 0, -1);  // Earth dipole points to geographic south
  const double b0 = 29400e-9 * std::pow(kRe / kA, 3);
  return b0 * (3.0 * m_hat.dot(r_hat) * r_hat - m_hat);
}

struct Body {
  Vec3d J{0.0017, 0.0022, 0.0022};  // [kg m²] Table B.2 (principal axes = SBRF here)
  Quatd q_BN{};
  Vec3d w_B{};  // [rad/s]
  Vec3d omega_dot(const Vec3d& w, const Vec3d& tau) const {
    const Vec3d Jw = J.cwiseProduct(w);
    return (tau - w.cross(Jw)).cwiseQuotient(J);
  }
  void step(const Vec3d& tau_B, double dt) {  // RK4 for ω with body torque held, exact q
    const Vec3d k1 = omega_dot(w_B, tau_B);
    const Vec3d k2 = omega_dot(w_B + 0.5 * dt * k1, tau_B);
    const Vec3d k3 = omega_dot(w_B + 0.5 * dt * k2, tau_B);
    const Vec3d k4 = omega_dot(w_B + dt * k3, tau_B);
    const Vec3d w_mid = w_B + 0.5 * dt * k1;
    q_BN = math::propagate(q_BN, w_mid, dt);
    w_B += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  double kinetic() const { return 0.5 * w_B.dot(J.cwiseProduct(w_B)); }
};

template <class S> inline double to_d(S v) { return static_cast<double>(v); }
template <> inline double to_d(fixed::Q<16> v) { return v.to_double(); }
template <> inline double to_d(fixed::Q<24> v) { return v.to_double(); }
template <class S> inline S from_d(double v) { return static_cast<S>(v); }
template <> inline fixed::Q<16> from_d(double v) { return fixed::Q<16>::from_double(v); }

struct RunResult {
  double detumble_time_s = -1;  // last time any |ω_i| >= 0.3 deg/s (−1: never below)
  double final_rate_deg_s = 0;
  double energy_coils_J = 0;    // ∫ Σ m_i² (proxy for coil power)
  bool done_flag_at_end = false;
  double done_flag_first_s = -1;
};

/// Closed loop for t_end seconds at T_s = 0.1 s. Coils realise 0.88 of the commanded dipole
/// (on-time average); the magnet is m_pm_B; sensor noise sigma [uT].
template <class S>
RunResult run(const BdotConfig<S>& cfg, Vec3d w0_deg, double t_end, double noise_uT = 0.05,
              Vec3d m_pm_B = Vec3d(0, 0, -0.003), unsigned seed = 1) {
  Bdot<S> ctl;
  RunResult res;
  if (ctl.configure(cfg) != Status::Ok) {
    return res;
  }
  Body body;
  body.w_B = w0_deg * kDeg;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double dt = 0.1;
  const int steps = static_cast<int>(t_end / dt);
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const Vec3d b_B = math::rotate(body.q_BN, field_N(t));
    MagSample<S> s;
    for (int i = 0; i < 3; ++i) {
      s.b_B_uT[i] = from_d<typename Num<S>::Field>(b_B[i] * 1e6 + noise_uT * n01(rng));
    }
    s.valid = true;
    const BdotOutput<S> out = ctl.step(s, static_cast<TimeUs>(k) * 100000U);
    Vec3d m(to_d(out.m_B.value.x), to_d(out.m_B.value.y), to_d(out.m_B.value.z));
    res.energy_coils_J += m.squaredNorm() * dt;
    const Vec3d tau = (0.88 * m + m_pm_B).cross(b_B);
    body.step(tau, dt);
    if (body.w_B.cwiseAbs().maxCoeff() >= 0.3 * kDeg) {
      res.detumble_time_s = t + dt;
    }
    if (out.detumbled.value && res.done_flag_first_s < 0) {
      res.done_flag_first_s = t;
    }
    res.done_flag_at_end = out.detumbled.value;
  }
  res.final_rate_deg_s = body.w_B.norm() / kDeg;
  return res;
}

}  // namespace adcs::control::bdot::testsim

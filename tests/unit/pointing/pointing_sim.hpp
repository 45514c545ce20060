// Minimal closed-loop truth model for the pointing tests (host only), after
// tests/unit/bdot/sim_helpers.hpp: rigid body (Table B.2 inertia), gravity-gradient torque,
// permanent magnet (0, 0, −0.003) A m² (Table 3.6), coils realising duty = 0.88 of the command
// (on-time average), circular 630 km / 98° orbit in a centred non-rotating dipole field
// (g10 = −29 400 nT), cylindrical Earth shadow. TRUE attitude and rate go to the controller
// (no estimator); the field is measured with 0.05 uT noise. Control at 1 Hz, dynamics 0.1 s.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "control/pointing/controller.hpp"
#include "control/pointing/lqr.hpp"
#include "control/pointing/nadir.hpp"

namespace adcs::control::pointing::testsim {

using math::Quatd;
using math::Vec3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMu = 3.986004418e14;     // [m³/s²]
constexpr double kRe = 6371.2e3;           // [m] dipole reference radius
constexpr double kA = 6371.0e3 + 630.0e3;  // [m]
constexpr double kCoilNA = 250 * 0.075 * 0.075;  // [m²] turns × area (Table 3.8)
constexpr double kCoilR = 79.21;                 // [Ω] air coil at 85 °C (docs/BDOT.md)
constexpr double kDriversW = 3 * 5e-3 * 0.88;    // [W] three drivers at 5 mW × 88 % on-time
inline double mean_motion() { return std::sqrt(kMu / (kA * kA * kA)); }
inline double orbit_period() { return 2 * kPi / mean_motion(); }

inline void orbit(double t, Vec3d& r, Vec3d& v) {
  const double u = mean_motion() * t, inc = 98.0 * kDeg;
  r = kA * Vec3d(std::cos(u), std::sin(u) * std::cos(inc), std::sin(u) * std::sin(inc));
  v = kA * mean_motion() * Vec3d(-std::sin(u), std::cos(u) * std::cos(inc), std::cos(u) * std::sin(inc));
}

/// Orbit frame of nadir.hpp in double: rows x_O, y_O, z_O in N components (dcm_ON).
inline math::Mat3d dcm_ON(double t) {
  Vec3d r, v;
  orbit(t, r, v);
  const Vec3d z = -r.normalized(), y = -(r.cross(v)).normalized(), x = y.cross(z);
  math::Mat3d c;
  c.row(0) = x.transpose();
  c.row(1) = y.transpose();
  c.row(2) = z.transpose();
  return c;
}

inline Vec3d field_N(const Vec3d& r) {  // [T]
  const Vec3d r_hat = r.normalized(), m_hat(0, 0, -1);
  const double b0 = 29400e-9 * std::pow(kRe / r.norm(), 3);
  return b0 * (3.0 * m_hat.dot(r_hat) * r_hat - m_hat);
}

struct Body {
  Vec3d J{0.0022, 0.0022, 0.0017};  // Table B.2 in B (minor axis z_B)
  Quatd q_BN{};
  Vec3d w_B{};
  Vec3d omega_dot(const Vec3d& w, const Vec3d& tau) const {
    return (tau - w.cross(J.cwiseProduct(w))).cwiseQuotient(J);
  }
  void step(const Vec3d& tau_B, double dt) {
    const Vec3d k1 = omega_dot(w_B, tau_B);
    const Vec3d k2 = omega_dot(w_B + 0.5 * dt * k1, tau_B);
    const Vec3d k3 = omega_dot(w_B + 0.5 * dt * k2, tau_B);
    const Vec3d k4 = omega_dot(w_B + dt * k3, tau_B);
    q_BN = math::propagate(q_BN, Vec3d(w_B + 0.5 * dt * k1), dt);
    w_B += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
};

struct Result {
  double acquisition_s = -1;  // first time the error stays < 10° for 60 s
  double p95_sunlit_deg = 0, p95_eclipse_deg = 0, max_deg = 0;
  double two_sigma_sunlit_deg = 0, two_sigma_eclipse_deg = 0;
  double coil_mW = 0, total_mW = 0;  // averaged after acquisition
  double saturated_fraction = 0;
  int samples = 0;
};

// Draws in a fixed order (argument evaluation order differs between gcc and clang).
template <class D>
inline Vec3d draw3(std::mt19937& rng, D& d) {
  const double a = d(rng), b = d(rng), c = d(rng);
  return Vec3d(a, b, c);
}
template <class D>
inline Quatd draw4(std::mt19937& rng, D& d) {
  const double w = d(rng), x = d(rng), y = d(rng), z = d(rng);
  return Quatd(w, x, y, z);
}

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p / 100.0 * (v.size() - 1) + 0.5));
  return v[i];
}

/// From a detumbled state (random attitude, |ω_i| ≤ 0.3 deg/s), nadir pointing until
/// acquisition (at most acq_orbits orbits), then `orbits` orbits of statistics.
inline Result run_nadir(const PointingConfig& cfg, unsigned seed, double orbits = 3.0,
                        double acq_orbits = 4.0, Vec3d m_pm_B = Vec3d(0, 0, -0.003),
                        double start_offset_deg = -1.0, const LqrConfig* lqr = nullptr,
                        double lqr_pred_tilt_deg = 0.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u11(-1.0, 1.0);
  Body body;
  body.q_BN = math::normalized(draw4(rng, n01));
  body.w_B = draw3(rng, u11) * 0.3 * kDeg;
  if (start_offset_deg >= 0) {  // near the reference: orbit frame turned about (1,1,1), orbit rate
    Vec3d r0, v0;
    orbit(0, r0, v0);
    NavInput n0;
    n0.r_N_km = (r0 * 1e-3).cast<float>();
    n0.v_N_km_s = (v0 * 1e-3).cast<float>();
    n0.valid = true;
    const Quatd q_RN = nadir_reference(n0).value.q_RN.cast<double>();
    body.q_BN = math::compose(math::from_axis_angle(Vec3d(1, 1, 1).normalized(), start_offset_deg * kDeg), q_RN);
    body.w_B = math::rotate(body.q_BN, math::rotate(math::inverse(q_RN), Vec3d(0, -mean_motion(), 0)));
  }
  const Vec3d sun_N = Vec3d(0.2, -0.9, 0.4).normalized();
  const double T = orbit_period(), dt = 0.1;
  Result res;
  std::vector<double> sunlit, eclipse;
  double ok_since = -1, energy_J = 0, stat_time = 0, sat_steps = 0;
  Vec3d m_coil = Vec3d::Zero();
  LqrGainTable table;  // lqr != nullptr: receding-horizon sweep every half table
  // Predicted field in the orbit frame: the truth, or (model-error test) turned by
  // lqr_pred_tilt_deg about (1, 1, 1) in N.
  const Quatd q_tilt = math::from_axis_angle(Vec3d(1, 1, 1).normalized(), lqr_pred_tilt_deg * kDeg);
  const auto field_O = [&](double tk) {
    Vec3d rk, vk;
    orbit(tk, rk, vk);
    return Vec3f((dcm_ON(tk) * math::rotate(q_tilt, field_N(rk))).cast<float>());
  };
  const int steps = static_cast<int>((acq_orbits + orbits) * T / dt);
  double t_end = -1;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    Vec3d r, v;
    orbit(t, r, v);
    const Vec3d b_B = math::rotate(body.q_BN, field_N(r));
    NavInput nav;
    nav.r_N_km = (r * 1e-3).cast<float>();
    nav.v_N_km_s = (v * 1e-3).cast<float>();
    nav.valid = true;
    const StampedReference ref = nadir_reference(nav);
    const double err = math::angle_between(body.q_BN, ref.value.q_RN.cast<double>()) / kDeg;
    if (k % 10 == 0) {  // 1 Hz control
      PointingInput in;
      in.q_BN = body.q_BN.cast<float>();
      in.omega_BN_B = body.w_B.cast<float>();
      in.b_B_uT = (b_B * 1e6 + 0.05 * draw3(rng, n01)).cast<float>();
      in.valid = true;
      in.r_N_km = nav.r_N_km;
      in.r_valid = true;
      in.t_us = static_cast<TimeUs>(t * 1e6 + 0.5);
      PointingOutput out;
      if (lqr != nullptr) {
        if (lqr_gain_at(table, in.t_us + static_cast<TimeUs>(lqr->step_s * kLqrGainSlots * 0.5e6F)) == nullptr) {
          const double t0 = t;
          const auto fn = [&](int kk) { return field_O(t0 + kk * double(lqr->step_s)); };
          if (lqr_sweep(*lqr, cfg.inertia_B, in.t_us, fn, table) != Status::Ok) table.valid = false;
        }
        out = lqr_pointing_step(cfg, *lqr, table, in, ref);
      } else {
        out = pointing_step(cfg, in, ref);
      }
      m_coil = out.m_B.valid ? Vec3d(out.m_B.value.cast<double>()) : Vec3d(Vec3d::Zero());
      if (res.acquisition_s >= 0 && t < t_end) {
        res.max_deg = std::max(res.max_deg, err);
        const bool dark = r.dot(sun_N) < 0 && (r - r.dot(sun_N) * sun_N).norm() < 6371e3;
        (dark ? eclipse : sunlit).push_back(err);
        sat_steps += out.saturated_axes != 0 ? 1 : 0;
      }
      if (res.acquisition_s < 0) {
        if (err < 10.0) {
          ok_since = ok_since < 0 ? t : ok_since;
          if (t - ok_since >= 60.0) {
            res.acquisition_s = ok_since;
            t_end = t + orbits * T;
          }
        } else {
          ok_since = -1;
        }
      }
    }
    if (res.acquisition_s >= 0 && t < t_end) {
      double p = 0;
      for (int i = 0; i < 3; ++i) p += m_coil[i] * m_coil[i] / (kCoilNA * kCoilNA) * kCoilR;
      energy_J += cfg.duty * p * dt;
      stat_time += dt;
    }
    if (t_end > 0 && t >= t_end) break;
    const Vec3d rb = math::rotate(body.q_BN, r).normalized();
    const Vec3d tau_gg = 3 * mean_motion() * mean_motion() * rb.cross(body.J.cwiseProduct(rb));
    const Vec3d tau = (static_cast<double>(cfg.duty) * m_coil + m_pm_B).cross(b_B) + tau_gg;
    body.step(tau, dt);
  }
  res.samples = static_cast<int>(sunlit.size() + eclipse.size());
  res.p95_sunlit_deg = percentile(sunlit, 95.0);
  res.p95_eclipse_deg = percentile(eclipse, 95.0);
  res.two_sigma_sunlit_deg = percentile(sunlit, 95.45);
  res.two_sigma_eclipse_deg = percentile(eclipse, 95.45);
  res.coil_mW = stat_time > 0 ? energy_J / stat_time * 1e3 : 0;
  res.total_mW = res.coil_mW + kDriversW * 1e3;
  res.saturated_fraction = res.samples > 0 ? sat_steps / res.samples : 0;
  return res;
}

}  // namespace adcs::control::pointing::testsim

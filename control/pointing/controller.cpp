#include "control/pointing/controller.hpp"

#include <cmath>

namespace adcs::control::pointing {

PointingConfig PointingConfig::designed() {
  PointingConfig c;
  // Gains of docs/POINTING.md "Gains": inside the averaging bound measured on the true state
  // (k_p ≥ 5e-9 diverges from 5° there) and best of the sweep with the estimator in the loop;
  // ω_n = √(k_p/J) ≈ 0.9 n, ζ = k_d / (2√(k_p J)) ≈ 3.
  c.kp = 2.0e-9F;
  c.kd = 1.3e-5F;
  c.ki_B = Vec3f(0.0F, 2.0e-12F, 0.0F);  // pitch only: the drag/solar-pressure mean (≈ 0.7 nN m)
  c.integral_max_Nm = 5.0e-9F;
  c.integral_window_rad = 0.35F;          // 20°: no wind-up during acquisition
  c.inertia_B = Vec3f(0.0022F, 0.0022F, 0.0017F);  // Table B.2 in B (principal x_C ≈ z_B, q_CB ≈ 90° about y)
  c.m_pm_B = Vec3f(0.0F, 0.0F, -0.003F);
  c.m_max_B = Vec3f(0.0222F, 0.0222F, 0.0222F);
  c.duty = 0.88F;
  // With z_B the minor axis along nadir the gravity gradient restores pitch and roll
  // (J_x, J_y > J_z): kept, not cancelled.
  c.compensate_gg = false;
  c.b_min_uT = 1.0F;
  return c;
}

PointingConfig PointingConfig::tracking() {
  PointingConfig c = designed();
  constexpr float kWn = 0.04F, kZeta = 0.8F, kJ = 0.0022F;  // [rad/s], [-], [kg m²] (J_x = J_y)
  c.kp = kJ * kWn * kWn;
  c.kd = 2.0F * kZeta * kJ * kWn;
  c.ki_B = Vec3f::Zero();
  c.integral_max_Nm = 0.0F;
  c.rate_limit_rad_s = 0.0052F;  // 0.3°/s relative: with the pass's 0.72°/s below ω_hys2 = 1°/s
  return c;
}

Status validate(const PointingConfig& c) {
  const bool ok = c.kp >= 0.0F && c.kd >= 0.0F && c.duty > 0.0F && c.duty <= 1.0F &&
                  c.b_min_uT > 0.0F && (c.inertia_B.array() > 0.0F).all() &&
                  (c.m_max_B.array() >= 0.0F).all() && c.m_pm_B.allFinite() && (c.ki_B.array() >= 0.0F).all() &&
                  c.integral_max_Nm >= 0.0F && c.integral_window_rad >= 0.0F && c.rate_limit_rad_s >= 0.0F;
  return ok ? Status::Ok : Status::InvalidArgument;
}

namespace {

/// Scales m by one factor so that |m_i| ≤ lim_i; returns the bit mask of limiting axes.
std::uint8_t scale_to_limits(Vec3f& m, const Vec3f& lim) {
  float k = 1.0F;
  for (int i = 0; i < 3; ++i) {
    const float a = std::abs(m[i]);
    if (a > lim[i]) {
      const float ki = a > 0.0F ? lim[i] / a : 0.0F;
      k = ki < k ? ki : k;
    }
  }
  std::uint8_t sat = 0;
  if (k < 1.0F) {
    m *= k;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(m[i]) >= lim[i] * 0.999F) {
        sat = static_cast<std::uint8_t>(sat | (1U << i));
      }
    }
  }
  return sat;
}

/// τ_i += −k_i δθ Δt while |error| < window (Δt = time since the last step, 0 at the first
/// and when above 10 s), each axis clamped to ±integral_max_Nm.
void advance_integral(const PointingConfig& cfg, const Vec3f& dth, float error_rad, TimeUs t_us,
                      PointingIntegral& st) {
  const float dt = st.started && t_us > st.last_t_us ? float(double(t_us - st.last_t_us) * 1e-6) : 0.0F;
  st.last_t_us = t_us;
  st.started = true;
  if (!(dt > 0.0F && dt <= 10.0F) || !(error_rad < cfg.integral_window_rad)) return;
  st.tau_i_B -= dt * cfg.ki_B.cwiseProduct(dth);
  const float lim = cfg.integral_max_Nm;
  st.tau_i_B = st.tau_i_B.cwiseMax(Vec3f::Constant(-lim)).cwiseMin(Vec3f::Constant(lim));
}

}  // namespace

void set_coil_dipole(const PointingConfig& cfg, const PointingInput& in, const Vec3f& m_des, PointingOutput& out) {
  Vec3f m = (m_des - cfg.m_pm_B - (in.m_res_B.allFinite() ? in.m_res_B : Vec3f(Vec3f::Zero()))) / cfg.duty;
  out.saturated_axes = scale_to_limits(m, cfg.m_max_B);
  out.m_B.value = m;
  out.m_B.valid = true;
}

PointingOutput pointing_step(const PointingConfig& cfg, const PointingInput& in,
                             const StampedReference& ref, PointingIntegral* integ) {
  PointingOutput out;
  out.m_B.t_us = in.t_us;
  out.m_B.value = Vec3f::Zero();
  const float b2 = in.b_B_uT.squaredNorm();
  if (!in.valid || !ref.valid || !std::isfinite(b2) || !(b2 >= cfg.b_min_uT * cfg.b_min_uT) ||
      !in.omega_BN_B.allFinite()) {
    return out;
  }
  const Quatf q_BR = math::attitude_error(in.q_BN, ref.value.q_RN);
  const Mat3f c_BR = math::to_dcm(q_BR);
  const Vec3f w_R_B = c_BR * ref.value.omega_RN_R;
  const Vec3f w_BR = in.omega_BN_B - w_R_B;
  const Vec3f dth = math::small_angle_error(q_BR);
  out.error_rad = 2.0F * std::atan2(q_BR.vec().norm(), q_BR.w);
  const Vec3f& J = cfg.inertia_B;
  const Vec3f& w = in.omega_BN_B;
  const Vec3f ff = w.cross(J.cwiseProduct(w)) +
                   J.cwiseProduct(c_BR * ref.value.omega_dot_RN_R - w_BR.cross(w_R_B));
  // −k_p δθ − k_d ω_BR = −k_d (ω_BR − ω_cmd), ω_cmd = −(k_p/k_d) δθ; with a rate limit ω_cmd is
  // clamped in norm, so large errors are closed at a bounded relative rate.
  Vec3f w_cmd = -cfg.kp * dth;
  if (cfg.rate_limit_rad_s > 0.0F && cfg.kd > 0.0F) {
    w_cmd /= cfg.kd;
    const float n = w_cmd.norm();
    if (n > cfg.rate_limit_rad_s) w_cmd *= cfg.rate_limit_rad_s / n;
    w_cmd *= cfg.kd;
  }
  out.tau_des_B = w_cmd - cfg.kd * w_BR + ff;
  if (integ != nullptr && (cfg.ki_B.array() > 0.0F).any()) {
    advance_integral(cfg, dth, out.error_rad, in.t_us, *integ);
    out.tau_des_B += integ->tau_i_B;
  }
  if (cfg.compensate_gg && in.r_valid) {
    const float rn = in.r_N_km.norm();
    if (rn > 1000.0F && std::isfinite(rn)) {
      const Vec3f rb = math::rotate(in.q_BN, Vec3f(in.r_N_km / rn));
      out.tau_des_B -= (3.0F * kMuEarthKm3 / (rn * rn * rn)) * rb.cross(J.cwiseProduct(rb));
    }
  }
  // m = b × τ / |b|² with b in T: (b_uT × τ) / |b_uT|² · 1e6.
  set_coil_dipole(cfg, in, in.b_B_uT.cross(out.tau_des_B) * (1.0e6F / b2), out);
  return out;
}

}  // namespace adcs::control::pointing

#include "control/pointing/controller.hpp"

#include <cmath>

namespace adcs::control::pointing {

PointingConfig PointingConfig::designed() {
  PointingConfig c;
  c.kp = 1.5e-9F;
  c.kd = 5.0e-6F;
  c.inertia_B = Vec3f(0.0017F, 0.0022F, 0.0022F);
  c.m_pm_B = Vec3f(0.0F, 0.0F, -0.003F);
  c.m_max_B = Vec3f(0.0222F, 0.0222F, 0.0222F);
  c.duty = 0.88F;
  c.b_min_uT = 1.0F;
  return c;
}

Status validate(const PointingConfig& c) {
  const bool ok = c.kp >= 0.0F && c.kd >= 0.0F && c.duty > 0.0F && c.duty <= 1.0F &&
                  c.b_min_uT > 0.0F && (c.inertia_B.array() > 0.0F).all() &&
                  (c.m_max_B.array() >= 0.0F).all() && c.m_pm_B.allFinite();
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

}  // namespace

PointingOutput pointing_step(const PointingConfig& cfg, const PointingInput& in,
                             const StampedReference& ref) {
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
  out.tau_des_B = -cfg.kp * dth - cfg.kd * w_BR + ff;
  if (cfg.compensate_gg && in.r_valid) {
    const float rn = in.r_N_km.norm();
    if (rn > 1000.0F && std::isfinite(rn)) {
      const Vec3f rb = math::rotate(in.q_BN, Vec3f(in.r_N_km / rn));
      out.tau_des_B -= (3.0F * kMuEarthKm3 / (rn * rn * rn)) * rb.cross(J.cwiseProduct(rb));
    }
  }
  // m = b × τ / |b|² with b in T: (b_uT × τ) / |b_uT|² · 1e6.
  const Vec3f m_des = in.b_B_uT.cross(out.tau_des_B) * (1.0e6F / b2);
  Vec3f m = (m_des - cfg.m_pm_B) / cfg.duty;
  out.saturated_axes = scale_to_limits(m, cfg.m_max_B);
  out.m_B.value = m;
  out.m_B.valid = true;
  return out;
}

}  // namespace adcs::control::pointing

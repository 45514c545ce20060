#include "control/pointing/lqr.hpp"

#include <cmath>

namespace adcs::control::pointing {

LqrConfig LqrConfig::designed() {
  LqrConfig c;
  // docs/POINTING.md "Session 7": weights chosen by Monte Carlo 50 of pointing_nadir.toml with
  // the estimator in the loop (session 5's truth-state choice was q_omega 1e4, r_m 1e5).
  c.q_theta = 1.0F;
  c.q_omega = 3.0e5F;
  c.r_m = 3.0e4F;
  c.handover_rad = 0.70F;  // 40°: estimator-in-the-loop pointing_nadir (docs/POINTING.md "Session 6")
  c.step_s = 10.0F;
  c.horizon_steps = 300;
  c.n_rad_s = 1.0854e-3F;  // 630 km circular: √(μ / a³)
  return c;
}

const Mat36<float>* lqr_gain_at(const LqrGainTable& table, TimeUs t_us) {
  if (!table.valid || t_us < table.t0_us || !(table.step_s > 0.0F)) return nullptr;
  const double k = double(t_us - table.t0_us) * 1e-6 / double(table.step_s);
  if (!(k < double(table.count))) return nullptr;
  return &table.K[static_cast<int>(k)];
}

PointingOutput lqr_pointing_step(const PointingConfig& cfg, const LqrConfig& lc, const LqrGainTable& table,
                                 const PointingInput& in, const StampedReference& ref, PointingIntegral* integ) {
  PointingOutput out;
  out.m_B.t_us = in.t_us;
  out.m_B.value = Vec3f::Zero();
  const float b2 = in.b_B_uT.squaredNorm();
  const Mat36<float>* K = lqr_gain_at(table, in.t_us);
  if (K == nullptr || !in.valid || !ref.valid || !std::isfinite(b2) || !(b2 >= cfg.b_min_uT * cfg.b_min_uT) ||
      !in.omega_BN_B.allFinite()) {
    return out;
  }
  const Quatf q_BR = math::attitude_error(in.q_BN, ref.value.q_RN);
  Vec6<float> x;
  x.head<3>() = math::small_angle_error(q_BR);
  x.tail<3>() = in.omega_BN_B - math::to_dcm(q_BR) * ref.value.omega_RN_R;
  out.error_rad = 2.0F * std::atan2(q_BR.vec().norm(), q_BR.w);
  if (out.error_rad > lc.handover_rad) return pointing_step(cfg, in, ref, integ);
  Vec3f m_des = -(*K) * x;
  const Vec3f b_hat = in.b_B_uT / std::sqrt(b2);
  m_des -= b_hat * b_hat.dot(m_des);  // the part along the measured field gives no torque
  out.tau_des_B = m_des.cross(in.b_B_uT) * 1.0e-6F;
  set_coil_dipole(cfg, in, m_des, out);  // magnet and residual estimate cancelled, as pointing_step
  return out;
}

}  // namespace adcs::control::pointing

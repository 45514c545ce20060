#include "control/pointing/lqr.hpp"

#include <cmath>

namespace adcs::control::pointing {

LqrConfig LqrConfig::designed() {
  LqrConfig c;
  // docs/POINTING.md "Session 7": weights chosen by Monte Carlo 50 of pointing_nadir.toml with
  // the estimator in the loop (session 5's truth-state choice was q_omega 1e4, r_m 1e5).
  c.q_theta = 5.0F;  // session 8, with the waypoint capture (was 1)
  c.q_omega = 3.0e5F;
  c.q_omega_roll_yaw_factor = 3.0F;  // session 13: 148 of 150 runs meet (seeds 11, 99, 7), 143 with 1
  c.r_m = 3.0e4F;
  c.handover_rad = 0.70F;  // 40°: estimator-in-the-loop pointing_nadir (docs/POINTING.md "Session 6")
  c.waypoint_step_rad = 0.349F;        // 20° per table (docs/POINTING.md "Session 8")
  c.linear_rate_max_rad_s = 0.00436F;  // 0.25°/s: above, the PD damps the rate (session 8)
  c.step_s = 10.0F;
  c.horizon_steps = 300;
  c.n_rad_s = 1.0854e-3F;  // 630 km circular: √(μ / a³)
  return c;
}

Quatf lqr_waypoint(const Quatf& q_BO, float step_rad) {
  const Vec3f rv = math::to_rotation_vector(q_BO);  // O → B, angle in [0, π]
  const float angle = rv.norm();
  if (!(step_rad > 0.0F) || !(angle > step_rad)) return Quatf{};
  return math::from_rotation_vector<float>(rv * ((angle - step_rad) / angle));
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
  // W = q_WO ∘ R, fixed in R (the orbit frame for nadir): ω_WN_W = dcm_WO ω_RN_R.
  const Quatf q_BW = math::attitude_error(in.q_BN, math::compose(table.q_WO, ref.value.q_RN));
  const Vec3f omega_WN_W = math::rotate(table.q_WO, ref.value.omega_RN_R);
  Vec6<float> x;
  x.head<3>() = math::small_angle_error(q_BW);
  x.tail<3>() = in.omega_BN_B - math::to_dcm(q_BW) * omega_WN_W;
  const bool fast = lc.linear_rate_max_rad_s > 0.0F && x.tail<3>().norm() > lc.linear_rate_max_rad_s;
  if (fast || 2.0F * std::atan2(q_BW.vec().norm(), q_BW.w) > lc.handover_rad) {
    return pointing_step(cfg, in, ref, integ);  // outside the linear model
  }
  out.error_rad = math::angle_between(in.q_BN, ref.value.q_RN);
  out.linear = true;
  Vec3f m_des = -(*K) * x;
  const Vec3f b_hat = in.b_B_uT / std::sqrt(b2);
  m_des -= b_hat * b_hat.dot(m_des);  // the part along the measured field gives no torque
  out.tau_des_B = m_des.cross(in.b_B_uT) * 1.0e-6F;
  set_coil_dipole(cfg, in, m_des, out);  // magnet and residual estimate cancelled, as pointing_step
  return out;
}

}  // namespace adcs::control::pointing

#include "host_sim/devices/gyro_model.hpp"

#include <algorithm>
#include <cmath>

namespace adcs::sim {

GyroModel::GyroModel(const GyroParams& p, Rng rng)
    : p_(p), m_SB_((math::Mat3d::Identity() + p.gain_G) * p.dcm_SB), rng_(rng) {
  for (int i = 0; i < 3; ++i) beta_[static_cast<std::size_t>(i)] = p.bias_rad_s[i];
}

double GyroModel::sample_rate(int axis, double t_s) {
  const auto a = static_cast<std::size_t>(axis);
  double dt = sampled_[a] ? t_s - t_last_[a] : p_.nominal_dt_s;
  if (dt <= 0.0) dt = p_.nominal_dt_s;
  sampled_[a] = true;
  t_last_[a] = t_s;
  if (p_.rrw_rad_s_sqrt_s > 0.0) beta_[a] += p_.rrw_rad_s_sqrt_s * std::sqrt(dt) * rng_.gauss();
  double var = p_.white_sigma_rad_s * p_.white_sigma_rad_s;
  if (p_.arw_rad_sqrt_s > 0.0) var += p_.arw_rad_sqrt_s * p_.arw_rad_sqrt_s / dt;
  const double w = m_SB_.row(axis).dot(omega_B_) + beta_[a] + std::sqrt(var) * rng_.gauss();
  return std::clamp(w, -p_.range_rad_s, p_.range_rad_s);
}

double GyroModel::sample_voltage(int axis, double t_s) {
  return p_.zero_rate_V + p_.sensitivity_V_per_deg_s * math::rad2deg(sample_rate(axis, t_s));
}

}  // namespace adcs::sim

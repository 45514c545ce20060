// Analog rate gyro (IDG-1215 x/y + ISZ-1215 z, seed 001 Table 3.5) with the error model of
// seed 000 §3.10: ω̃ = (I + G) dcm_SB ω + β + η_v, β̇ = η_u, saturation at the range.
//   η_v: white noise, per-sample σ = sqrt(σ_w² + ARW²/Δt) (σ_w: seed 001 §4.6.3, 0.2 °/s)
//   η_u: bias random walk, β += RRW √Δt N(0,1) between samples of an axis
// Output voltage: V = V_zro + S · ω̃ [°/s] (S = 15 mV/°/s), read through the board ADC.
#pragma once
#include <array>

#include "common/math/types.hpp"
#include "host_sim/devices/rng.hpp"

namespace adcs::sim {

struct GyroParams {
  math::Mat3d dcm_SB = math::Mat3d::Identity();  //!< [-] sensor axes relative to body
  math::Mat3d gain_G = math::Mat3d::Zero();      //!< [-] scale factor / misalignment (I + G)
  math::Vec3d bias_rad_s = math::Vec3d::Zero();  //!< [rad/s] initial bias β0
  double white_sigma_rad_s = math::deg2rad(0.2); //!< [rad/s] per-sample white noise (seed 001 §4.6.3)
  double arw_rad_sqrt_s = 0.0;                   //!< [rad/√s] angle random walk (adds σ = ARW/√Δt)
  double rrw_rad_s_sqrt_s = 0.0;                 //!< [rad/s/√s] rate random walk (bias drift)
  double range_rad_s = math::deg2rad(67.0);      //!< [rad/s] ±67 °/s full scale (Table 3.5)
  double sensitivity_V_per_deg_s = 0.015;        //!< [V/(°/s)] 15 mV/°/s (Table 3.5)
  double zero_rate_V = 1.35;                     //!< [V] zero-rate output (docs/DEVICES.md)
  double nominal_dt_s = 0.1;                     //!< [s] Δt assumed for the first sample
};

class GyroModel {
 public:
  GyroModel(const GyroParams& p, Rng rng);
  /// Truth rate (body axes) from the runner.
  void set_truth(const math::Vec3d& omega_BN_B) { omega_B_ = omega_BN_B; }
  /// [rad/s] measured rate of one axis (0..2) at time t_s; advances that axis' bias walk.
  double sample_rate(int axis, double t_s);
  /// [V] analog output of one axis at time t_s.
  double sample_voltage(int axis, double t_s);
  double bias(int axis) const { return beta_[static_cast<std::size_t>(axis)]; }
  const GyroParams& params() const { return p_; }

 private:
  GyroParams p_;
  math::Mat3d m_SB_;
  Rng rng_;
  math::Vec3d omega_B_ = math::Vec3d::Zero();
  std::array<double, 3> beta_{};
  std::array<double, 3> t_last_{};
  std::array<bool, 3> sampled_{};
};

}  // namespace adcs::sim

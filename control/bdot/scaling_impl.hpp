// Definitions of the output scaling; included only by bdot_float.cpp / bdot_fixed.cpp.
#pragma once
#include "control/bdot/scaling.hpp"

namespace adcs::control::bdot {

template <class S>
typename Num<S>::Real coil_resistance(const CoilSetParams<S>& p, typename Num<S>::Real t_C) {
  using N = Num<S>;
  using Coef = typename N::Coef;
  using Real = typename N::Real;
  // Eq. 4.7 uses 293 K = 19.85 °C as the reference temperature.
  static constexpr Real kT293_C = N::template from<Real>(19.85);
  static constexpr Coef kOne = N::template from<Coef>(1.0);
  const Real dT = t_C - kT293_C;
  const Coef f = kOne + N::template mul<Coef>(p.alpha_per_K, dT);
  return N::template mul<Real>(p.r293_ohm, f) + p.r_ext_ohm;
}

template <class S>
CoilCommand scale(const Vec3T<typename Num<S>::Dipole>& m_B, const ScalingConfig<S>& cfg,
                  const Stamped<typename Num<S>::Real>& t_coil_C) {
  using N = Num<S>;
  using Real = typename N::Real;
  using Dipole = typename N::Dipole;
  CoilCommand cmd{};
  cmd.set = cfg.set;
  const bool air = cfg.set == CoilSet::kAirCore;
  const CoilSetParams<S>& p = air ? cfg.air : cfg.iron;
  const std::uint16_t set_mask = air ? 0x03F : 0x1C0;
  cmd.driver_enable_mask = static_cast<std::uint16_t>(cfg.driver_enable_mask & set_mask);

  cmd.temp_measured = t_coil_C.valid;
  const Real t_C = t_coil_C.valid ? t_coil_C.value : cfg.t_default_C;
  const Real r = coil_resistance<S>(p, t_C);
  static constexpr Dipole half = N::template from<Dipole>(0.5);
  static constexpr Real kMilli = N::template from<Real>(1000.0);

  for (int i = 0; i < 3; ++i) {
    int n_coils = 0;
    if (air) {
      n_coils = ((cmd.driver_enable_mask >> i) & 1U) + ((cmd.driver_enable_mask >> (i + 3)) & 1U);
    } else {
      n_coils = (cmd.driver_enable_mask >> (i + 6)) & 1U;
    }
    if (n_coils == 0) {
      cmd.dead_axes |= static_cast<std::uint8_t>(1U << i);
      continue;  // duty stays at mid: 0 V
    }
    Dipole current = N::template mul<Dipole>(m_B[i], p.inv_turns_area);  // [A] Eq. 3.10 inverted
    if (n_coils == 2) {
      current = N::template mul<Dipole>(current, half);
    }
    Real v = N::template mul<Real>(current, r);  // Eq. 7.12
    if (v > cfg.v_max) {
      v = cfg.v_max;
      cmd.saturated_axes |= static_cast<std::uint8_t>(1U << i);
    } else if (v < -cfg.v_max) {
      v = -cfg.v_max;
      cmd.saturated_axes |= static_cast<std::uint8_t>(1U << i);
    }
    const std::int32_t duty = std::int32_t{cfg.duty_mid} + N::round_int(N::template mul<Real>(v, cfg.duty_per_volt));
    cmd.duty_per_10k[i] = static_cast<std::uint16_t>(duty < 0 ? 0 : (duty > 10000 ? 10000 : duty));
    cmd.voltage_mV[i] = static_cast<std::int16_t>(N::round_int(N::template mul<Real>(v, kMilli)));
  }

  cmd.on_per_10k = p.on_per_10k > 10000 ? 10000 : p.on_per_10k;
  cmd.period_us = cfg.period_us;
  // period·on/10000 in 32-bit arithmetic (no 64-bit division on the M0), exact.
  cmd.on_time_us = (cfg.period_us / 10000U) * cmd.on_per_10k + ((cfg.period_us % 10000U) * cmd.on_per_10k) / 10000U;
  const std::uint32_t off = cfg.period_us - cmd.on_time_us;
  const std::uint32_t settle = cfg.discharge_us < off ? cfg.discharge_us : off;
  cmd.measure_start_us = cmd.on_time_us + settle;
  cmd.measure_window_us = off - settle;
  return cmd;
}

}  // namespace adcs::control::bdot

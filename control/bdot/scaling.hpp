// Output scaling: dipole command -> coil voltage -> PWM duty, enables, actuation timing
// (seed 001 §3.4.3, §7.3 Eq. 7.12, Eq. 4.7, Tables 3.8/3.10, Table H.1/H.2).
//
//   R(T)  = R_293 (1 + α (T − 293 K)) + R_ext            (Eq. 4.7, plus series resistor)
//   V     = m R / (n_coils · n_w A)                       (Eq. 7.12, n_coils enabled per axis)
//   V     saturated to ±1.25 V                            (§3.4.3)
//   duty  = (V + 5 V)·10 %  -> 37.5 %..62.5 %, in 1/10000 (hal::PwmChannel::kFullScale)
//
// Drivers (Table H.2 driver1..driver9; the assignment below is this project's, docs/BDOT.md):
//   1, 2, 3 = air-core set A (x, y, z)   4, 5, 6 = air-core set B (x, y, z)
//   7, 8, 9 = iron-core (x, y, z)
// Both drivers of an axis share that axis' PWM signal (§3.4.3); enables select the coils.
// Measurement window: the coils are enabled for the first on_time_us of each period, then
// discharge (Table 3.8: 0.33481 ms to 99 %), and the magnetometer samples inside
// [measure_start_us, measure_start_us + measure_window_us) — 11.67 ms at 88 % on-time.
// The firmware applies that timing; this module only computes it.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "control/bdot/num.hpp"
#include "control/bdot/vec3.hpp"

namespace adcs::control::bdot {

enum class CoilSet : std::uint8_t {
  kAirCore = 1,   //!< Table 3.8, two coils per axis (Table H.2 magnetorquer_set = 1)
  kIronCore = 2,  //!< Table 3.10, one coil per axis (magnetorquer_set = 2)
};

inline constexpr int kNumDrivers = 9;
/// Bit of driver d (1..9, Table H.2 numbering) in an enable mask.
constexpr std::uint16_t driver_bit(int d) { return static_cast<std::uint16_t>(1U << (d - 1)); }
/// Table H.2 defaults: drivers 1–3 enabled, 4–9 disabled.
inline constexpr std::uint16_t kDefaultDriverMask = 0x007;

template <class S>
struct CoilSetParams {
  using N = Num<S>;
  typename N::Coef inv_turns_area{};  //!< [1/m²] 1/(n_w A_mt) of one coil (iron: 1/(μ n_w A))
  typename N::Real r293_ohm{};        //!< [Ω] wire resistance at 293 K (Eq. 4.7: l σ_0 / A)
  typename N::Coef alpha_per_K{};     //!< [1/K] resistivity temperature coefficient α_0
  typename N::Real r_ext_ohm{};       //!< [Ω] temperature-independent series resistor
  std::uint16_t on_per_10k = 8800;    //!< actuator on-time fraction [1/10000]
};

template <class S>
struct ScalingConfig {
  using N = Num<S>;
  using Real = typename N::Real;
  CoilSet set = CoilSet::kAirCore;
  CoilSetParams<S> air{};
  CoilSetParams<S> iron{};
  std::uint16_t driver_enable_mask = kDefaultDriverMask;  //!< bit d−1: driver d enabled
  Real v_max{};           //!< [V] coil voltage limit (1.25 V)
  Real duty_per_volt{};   //!< [1/10000 per V] 10000 / (2 · 5 V supply) = 1000
  std::uint16_t duty_mid = 5000;  //!< [1/10000] duty for 0 V
  Real t_default_C{};     //!< [°C] coil temperature used without a valid measurement (30)
  std::uint32_t period_us = 100000;   //!< [us] control / actuation period
  std::uint32_t discharge_us = 1000;  //!< [us] coil discharge before sampling (docs/BDOT.md)

  /// Seed values (Tables 3.8, 3.10, §7.3): see the definition for the derivations.
  static constexpr ScalingConfig seed();
};

struct CoilCommand {
  std::uint16_t duty_per_10k[3] = {5000, 5000, 5000};  //!< [1/10000] PWM per axis x, y, z
  std::int16_t voltage_mV[3] = {0, 0, 0};              //!< [mV] coil voltage after saturation
  std::uint16_t driver_enable_mask = 0;  //!< drivers to enable during the on-time
  std::uint8_t saturated_axes = 0;       //!< bit i: axis i voltage clipped to ±v_max
  std::uint8_t dead_axes = 0;            //!< bit i: no enabled coil on axis i (0 V)
  CoilSet set = CoilSet::kAirCore;
  bool temp_measured = false;            //!< false: default coil temperature was used
  std::uint16_t on_per_10k = 0;          //!< [1/10000] on-time fraction of the period
  std::uint32_t period_us = 0;           //!< [us]
  std::uint32_t on_time_us = 0;          //!< [us] coils enabled in [0, on_time_us)
  std::uint32_t measure_start_us = 0;    //!< [us] magnetometer window start (after discharge)
  std::uint32_t measure_window_us = 0;   //!< [us] magnetometer window length
};

/// Coil resistance at t_C [°C] (Eq. 4.7 with T = t_C + 273.15 K, plus R_ext).
template <class S>
typename Num<S>::Real coil_resistance(const CoilSetParams<S>& p, typename Num<S>::Real t_C);

/// Dipole command m_B [A m²] -> coil command. t_coil_C: measured coil temperature [°C]
/// (invalid: cfg.t_default_C). Never exceeds ±v_max, i.e. duty within mid ± v_max·duty_per_volt.
template <class S>
CoilCommand scale(const Vec3T<typename Num<S>::Dipole>& m_B, const ScalingConfig<S>& cfg,
                  const Stamped<typename Num<S>::Real>& t_coil_C = {});

template <class S>
constexpr ScalingConfig<S> ScalingConfig<S>::seed() {
  ScalingConfig c{};
  constexpr double kAlphaCu = 3.93e-3;  // [1/K] annealed copper at 20 °C (standard value)
  // Air core (Table 3.8): n_w = 250, 75 x 75 mm². R at 85 °C from the table's max current:
  // 1.25 V / 15.78 mA = 79.21 Ω -> R_293 = 79.21 / (1 + α (358.15 − 293)) = 63.07 Ω.
  c.air.inv_turns_area = N::template from<typename N::Coef>(1.0 / (250.0 * 0.075 * 0.075));
  c.air.r293_ohm = N::template from<Real>((1.25 / 0.01578) / (1.0 + kAlphaCu * (358.15 - 293.0)));
  c.air.alpha_per_K = N::template from<typename N::Coef>(kAlphaCu);
  c.air.r_ext_ohm = N::template from<Real>(0.0);
  c.air.on_per_10k = 8800;
  // Iron core (Table 3.10): μ = 1000, n_w = 200, Ø 10 mm (demagnetisation ignored, as the
  // seed's sizing does); wire 200 · π · 10 mm of AWG 36 (Ø 0.13 mm, σ_0 = 1.68e-8 Ω m) by
  // Eq. 4.7 = 7.95 Ω; series resistor 62.5 Ω (Table 3.10).
  c.iron.inv_turns_area = N::template from<typename N::Coef>(1.0 / (1000.0 * 200.0 * 3.141592653589793 * 0.005 * 0.005));
  c.iron.r293_ohm = N::template from<Real>(200.0 * 3.141592653589793 * 0.010 * 1.68e-8 /
                                           (3.141592653589793 * 0.065e-3 * 0.065e-3));
  c.iron.alpha_per_K = N::template from<typename N::Coef>(kAlphaCu);
  c.iron.r_ext_ohm = N::template from<Real>(62.5);
  c.iron.on_per_10k = 2700;
  c.v_max = N::template from<Real>(1.25);
  c.duty_per_volt = N::template from<Real>(1000.0);
  c.t_default_C = N::template from<Real>(30.0);
  return c;
}

}  // namespace adcs::control::bdot

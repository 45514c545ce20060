// Tuned UKF configuration for ADCS2 (issue G accuracy goals), as opposed to the seed's
// §6.3.3 defaults in UkfConfig. Derivation and measurements: docs/ATTITUDE.md "Tuning".
//   Q_δq   1e-9 (half-angle², per step): the kinematics are exact; only numerical slack.
//   Q_ω    1e-9 rad²/s² per step: unmodelled torque 2e-8 N m on I ≈ 0.0017 kg m² gives
//          (2e-8/0.0017 · 1 s)² ≈ 1.4e-10; ×7 for a ~1 % inertia error (gyroscopic torque
//          error ≈ 0.01·I·|ω|²). The seed's 1e-5 is 4 decades above and lets the rate follow
//          the 0.2 °/s gyro noise (9° of drift over a 35-min eclipse).
//   Q_bmag 1e-5 µT² per step, P0_bmag 100 µT² (σ 10 µT: an unknown hard-iron bias of a few µT).
//   Q_bgyro 1e-12 rad²/s² per step (bias walk 1e-6 rad/s/√s); the seed's 1e-8 lets the bias
//          estimate wander ±0.03 °/s.
//   R_gyro = σ_gyro² / n for a gyro averaged over n samples per step (10 Hz gyro, 1 Hz filter).
// The permanent magnet (seed §6.3.4) is modelled inside the filter (UkfConfig::magnet_B).
// gyro_propagation = true: the gyro drives the attitude (no dynamics model): robust to any
// inertia error, limited by the gyro's angle random walk; Q_δq = σ²Δt²/(4n), Q_ω = σ²/n.
#pragma once
#include "estimation/attitude/attitude_ukf.hpp"

namespace adcs::est {

template <class T>
UkfConfig<T> ukf_config_tuned(int gyro_samples_per_step, const math::Vec3<T>& magnet_B,
                              bool gyro_propagation = false) {
  UkfConfig<T> c;
  const T n = T(gyro_samples_per_step < 1 ? 1 : gyro_samples_per_step);
  const T var_gyro = T(1.2e-5);  // [rad²/s²] seed §6.3.3, (0.0035 rad/s)² per sample
  for (int i = 0; i < 3; ++i) {
    c.q_diag[i] = gyro_propagation ? var_gyro * c.dt_s * c.dt_s / (T(4) * n) : T(1e-9);
    c.q_diag[3 + i] = gyro_propagation ? var_gyro / n : T(1e-9);
    c.q_diag[6 + i] = T(1e-5);
    c.q_diag[9 + i] = T(1e-12);
    c.p0_diag[6 + i] = T(100);
    c.r_diag[6 + i] = var_gyro / n;
  }
  c.magnet_B = magnet_B;
  c.gyro_propagation = gyro_propagation;
  return c;
}

}  // namespace adcs::est

#include "host_sim/devices/coil_model.hpp"

#include <cmath>

namespace adcs::sim {

double coil_resistance(const CoilParams& p, double t_C) {
  const double t_K = t_C + 273.15;
  return p.r293_ohm * (1.0 + p.alpha_per_K * (t_K - 293.0)) + p.r_ext_ohm;
}

void CoilState::configure(const CoilParams& p, double t_C) {
  p_ = p;
  set_temperature_C(t_C);
}

void CoilState::set_temperature_C(double t_C) {
  t_C_ = t_C;
  r_ = shorted_ ? kShortOhm + p_.r_ext_ohm : coil_resistance(p_, t_C);
  tau_ = r_ > 0.0 ? p_.inductance_H / r_ : 0.0;
}

void CoilState::set_open(bool open) {
  open_ = open;
  if (open_) {
    v_ = 0.0;
    i_ = 0.0;
  }
}

void CoilState::set_shorted(bool shorted) {
  shorted_ = shorted;
  set_temperature_C(t_C_);
}

double CoilState::current_after(double dt) const {
  const double a = v_ / r_;
  if (tau_ <= 0.0) return a;
  return a + (i_ - a) * std::exp(-dt / tau_);
}

void CoilState::advance(double dt, double& int_i, double& int_i2) {
  if (dt <= 0.0) return;
  const double a = v_ / r_;  // steady-state current
  const double b = i_ - a;   // transient amplitude
  if (tau_ <= 0.0 || b == 0.0) {
    int_i += a * dt;
    int_i2 += a * a * dt;
    i_ = a;
    return;
  }
  // i(s) = a + b e^{−s/τ}: ∫i = a dt + b τ (1 − e); ∫i² = a² dt + 2ab τ (1 − e) + b² τ/2 (1 − e²)
  const double e = std::exp(-dt / tau_);
  int_i += a * dt + b * tau_ * (1.0 - e);
  int_i2 += a * a * dt + 2.0 * a * b * tau_ * (1.0 - e) + 0.5 * b * b * tau_ * (1.0 - e * e);
  i_ = a + b * e;
}

}  // namespace adcs::sim

#include "host_sim/devices/face_thermal.hpp"

#include <algorithm>
#include <cmath>

namespace adcs::sim {

math::Vec3d face_normal(int f) {
  const double s = (f % 2 == 0) ? 1.0 : -1.0;
  return s * math::Vec3d::Unit(f / 2);
}

FaceThermal::FaceThermal(const FaceThermalParams& p) : p_(p) { t_K_.fill(p.initial_K); }

void FaceThermal::update(const DeviceTruth& truth) {
  if (!started_) {
    started_ = true;
    t_s_ = truth.t_s;
    return;
  }
  double dt_total = truth.t_s - t_s_;
  t_s_ = truth.t_s;
  if (dt_total <= 0.0) return;
  constexpr double kSigma = 5.670374419e-8;  // [W/m^2/K^4] Stefan–Boltzmann (CODATA 2018)
  constexpr double kT0 = 4.0;                // [K] deep space (seed 000 §3.9)
  // Per-cell albedo (DeviceTruth::albedo_cells): the six face sums are refreshed at most
  // every albedo_refresh_s (time constant C/G = 150 s); the single-direction model every call.
  if (!truth.albedo_cells || truth.albedo_cells != alb_cells_ || truth.t_s - alb_t_s_ >= p_.albedo_refresh_s) {
    for (int f = 0; f < kFaces; ++f) alb_W_m2_[static_cast<std::size_t>(f)] = albedo_on(truth, face_normal(f));
    alb_cells_ = truth.albedo_cells;
    alb_t_s_ = truth.t_s;
  }
  std::array<double, kFaces> q_in{};
  for (int f = 0; f < kFaces; ++f) {
    const math::Vec3d n = face_normal(f);
    const double sun = truth.sun_irradiance * std::max(0.0, n.dot(truth.sHat_B));
    q_in[static_cast<std::size_t>(f)] =
        p_.absorptivity * p_.area_m2 * (sun + alb_W_m2_[static_cast<std::size_t>(f)] + p_.earth_ir_W_m2);
  }
  while (dt_total > 0.0) {
    const double h = std::min(dt_total, p_.max_step_s);
    dt_total -= h;
    for (int f = 0; f < kFaces; ++f) {
      double& t = t_K_[static_cast<std::size_t>(f)];
      const double q_out = p_.emissivity * p_.area_m2 * kSigma * (t * t * t * t - kT0 * kT0 * kT0 * kT0);
      const double q_cond = p_.coupling_W_K * (p_.interior_K - t);
      t += h * (q_in[static_cast<std::size_t>(f)] - q_out + q_cond) / p_.heat_capacity_J_K;
    }
  }
}

}  // namespace adcs::sim

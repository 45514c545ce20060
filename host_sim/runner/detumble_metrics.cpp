#include "host_sim/runner/detumble_metrics.hpp"

#include <cmath>

namespace adcs::sim {

void DetumbleMetrics::update(double t, double dt, const math::Vec3d& omega_BN_B, const math::Vec3d& b_B,
                             double power_W, bool in_detumble) {
  if (!started_) {
    if (!in_detumble) return;
    started_ = true;
    t_start_ = t;
    t_settled_ = t;
  }
  const double thr = scoring_.threshold_deg_s * M_PI / 180.0;
  energy_J_ += power_W * dt;
  if (omega_BN_B.cwiseAbs().maxCoeff() >= thr) {
    t_settled_ = t + dt;
    energy_settled_J_ = energy_J_;
  }
  orbit_energy_J_ += power_W * dt;
  orbit_time_s_ += dt;
  orbit_w2_ += omega_BN_B.cwiseProduct(omega_BN_B) * dt;
  const double bn = b_B.norm();
  orbit_cos_ += (bn > 0.0 ? b_B.z() / bn : 0.0) * dt;
  if (orbit_s_ > 0.0 && orbit_time_s_ >= orbit_s_ - 0.5 * dt) close_orbit();
}

void DetumbleMetrics::close_orbit() {
  orbit_power_mW_.push_back(1e3 * orbit_energy_J_ / orbit_time_s_);
  orbit_rms_deg_s_.push_back((orbit_w2_ / orbit_time_s_).cwiseSqrt() * (180.0 / M_PI));
  orbit_z_cos_.push_back(orbit_cos_ / orbit_time_s_);
  orbit_energy_J_ = 0.0;
  orbit_time_s_ = 0.0;
  orbit_w2_.setZero();
  orbit_cos_ = 0.0;
}

void DetumbleMetrics::coil_current(double i_A) { max_current_A_ = std::fmax(max_current_A_, std::fabs(i_A)); }

void DetumbleMetrics::write(nlohmann::ordered_json& j, double t_end) const {
  using json = nlohmann::ordered_json;
  const bool held = started_ && t_end - t_settled_ >= scoring_.hold_orbits * orbit_s_ - 1e-6;
  j["detumble_threshold_deg_s"] = scoring_.threshold_deg_s;
  j["detumble_start_s"] = started_ ? json(t_start_) : json(nullptr);
  j["detumble_time_s"] = held ? json(t_settled_ - t_start_) : json(nullptr);
  j["detumble_time_orbits"] = held && orbit_s_ > 0.0 ? json((t_settled_ - t_start_) / orbit_s_) : json(nullptr);
  j["energy_to_detumble_mWh"] = held ? json(energy_settled_J_ / 3.6) : json(nullptr);
  DetumbleMetrics m = *this;  // a run shorter than an orbit reports its partial orbit
  if (m.orbit_power_mW_.empty() && m.orbit_time_s_ > 0.0) m.close_orbit();
  j["avg_power_mW_per_orbit"] = m.orbit_power_mW_;
  j["max_coil_current_mA"] = 1e3 * max_current_A_;
  json rms = json::array();
  for (const math::Vec3d& r : m.orbit_rms_deg_s_) rms.push_back({r.x(), r.y(), r.z()});
  j["rate_rms_deg_s_per_orbit"] = rms;
  j["z_field_cos_per_orbit"] = m.orbit_z_cos_;
}

}  // namespace adcs::sim

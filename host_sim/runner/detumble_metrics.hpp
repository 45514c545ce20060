// Detumble summary metrics (issue D, docs/SCENARIOS.md "summary.json"), from the truth body
// rate and the actuator power of every control period. Times count from the first period in
// which the first board is in DETUMBLE (detumble scenarios start there: t = 0).
//
//   detumble_time_s         first time after which every body-axis rate stays below the
//                           threshold to the end of the run, held for at least hold_orbits;
//                           null if never (or not held long enough)
//   energy_to_detumble_mWh  coils + H-bridge drivers from DETUMBLE entry to detumble_time_s
//   avg_power_mW_per_orbit  coils + drivers per complete orbit since DETUMBLE entry (seed
//                           Table 7.1 "Orbit 1..4"); the partial orbit if none is complete
//   max_coil_current_mA     largest |current| of any coil over the run
//   rate_rms_deg_s_per_orbit  per orbit since DETUMBLE entry, RMS of each body-axis rate
//   z_field_cos_per_orbit     per orbit, mean cos(z_B, b_B): −1 = z antiparallel to the field
//                             (the −z magnet as a compass, seed §7.4 Fig. 7.5 graph 3)
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "common/math/types.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

class DetumbleMetrics {
 public:
  DetumbleMetrics(const DetumbleScoring& scoring, double orbit_period_s)
      : scoring_(scoring), orbit_s_(orbit_period_s) {}

  /// One control period [t, t + dt): omega_BN_B at t [rad/s], power averaged over the period
  /// [W] (coils + drivers), whether the first board was in DETUMBLE during it.
  void update(double t, double dt, const math::Vec3d& omega_BN_B, const math::Vec3d& b_B, double power_W,
              bool in_detumble);
  /// [A] a coil current seen during the run.
  void coil_current(double i_A);

  /// Adds the metrics to the summary; t_end = end of the run [s].
  void write(nlohmann::ordered_json& j, double t_end) const;

 private:
  void close_orbit();

  DetumbleScoring scoring_;
  double orbit_s_;
  bool started_ = false;
  double t_start_ = 0.0;         // [s] first DETUMBLE period
  double energy_J_ = 0.0;        // since t_start_
  double t_settled_ = 0.0;       // [s] end of the last period with an axis above threshold
  double energy_settled_J_ = 0.0;
  double orbit_energy_J_ = 0.0;  // current orbit
  double orbit_time_s_ = 0.0;
  std::vector<double> orbit_power_mW_;
  math::Vec3d orbit_w2_ = math::Vec3d::Zero();  // Σ ω_i² dt [rad²/s]
  double orbit_cos_ = 0.0;                      // Σ cos(z, b) dt [s]
  std::vector<math::Vec3d> orbit_rms_deg_s_;
  std::vector<double> orbit_z_cos_;
  double max_current_A_ = 0.0;
};

}  // namespace adcs::sim

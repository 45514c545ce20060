// Attitude-determination summary metrics (issue G, docs/SCENARIOS.md "summary.json") and the
// scenario → ADCS2 estimation-task configuration.
//
// The estimate (fw::EstimationTask::output(), referring to its t_us) is carried to the truth
// time with its own rate (q propagated over ≤ 0.1 s) and compared with the truth quaternion:
// error = rotation angle of q_est ⊗ q_true⁻¹.
//   convergence_time_s     first time after which the error stays < 5° to the end (null: never)
//   estimate_first_valid_s time of the first valid estimate (Wahba needs the Sun: not in eclipse)
//   attitude_error_deg     {sunlit, eclipse}: {max, p95, rms} after convergence (eclipse:
//                          truth illumination < 0.5)
//   attitude_error_after_300s_deg  {sunlit, eclipse}: {max, p95} after convergence and after
//                          the 300 s convergence allowance (the max above includes
//                          the decay from 5° right after the convergence time)
//   euler_error_max_deg    largest |1-2-3 Euler angle| of the error per seed Table 6.2 window:
//                          w1 0–1000 s, then sunlit / eclipse after 1000 s
//   sun_vector_error_deg   {p95, max} of the photodiode sun vector vs the truth (valid samples
//                          in sunlight), whole run
// Diagnostics: ADCS_EST_TRACE=file.csv writes one row per estimate (error, sun vector and its
// error, lit faces, residuals, σ, error rotation vector [deg] in B).
//   rate_error_deg_s       {p95, max, rms} of |ω_est − ω_true| after convergence
//   estimation             {valid_fraction, inits, p_resets, ukf_fault_steps, final biases,
//                          residual_dipole {estimate_Am2, truth_Am2, error_Am2, sigma_Am2,
//                          converged, converged_s}: the onboard residual-dipole estimate at the end}
#pragma once
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/math/quaternion.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "host_sim/env/environment_model.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace adcs::sim {

class SimBoard;

/// The ADCS2 estimator's set-up from the scenario: TLE lines (pointing into sc: copy them,
/// FirmwareNode::set_estimation does) and start epoch (board time 0 = start), magnet, inertia,
/// albedo compensation. In flight the orbit comes from ADCS_TLE and the time from TIME_SYNC.
fw::EstimationConfig estimation_config(const Scenario& sc, const EnvironmentModel& env);

class AttitudeMetrics {
 public:
  /// One sample at truth time t [s] (after the period), truth attitude/rate, truth Sun in B
  /// and illumination fraction.
  void update(double t, const math::Quatd& q_BN, const math::Vec3d& omega_BN_B, const math::Vec3d& sun_B,
              double illumination, const fw::EstimationTask& est);
  void write(nlohmann::ordered_json& j) const;
  AttitudeMetrics() = default;
  AttitudeMetrics(const AttitudeMetrics&) = delete;
  AttitudeMetrics& operator=(const AttitudeMetrics&) = delete;
  ~AttitudeMetrics() {
    if (trace_ != nullptr) std::fclose(trace_);
  }
  bool any() const { return !samples_.empty(); }
  /// [A m²] the truth residual dipole, for estimation.residual_dipole.error_Am2
  void set_truth_residual_dipole(const math::Vec3d& m_B) { truth_res_B_ = m_B; }

 private:
  struct Sample {
    double t, ang_deg, euler_deg, rate_deg_s;
    bool sunlit;
  };
  void trace(double t, const math::Quatd& q_BN, const math::Vec3d& sun_B, double illumination,
             const fw::EstimationTask& est);
  std::vector<Sample> samples_;
  std::FILE* trace_ = nullptr;  // ADCS_EST_TRACE=path: per-estimate CSV (diagnostics)
  TimeUs trace_last_us_ = 0;
  std::vector<double> sun_err_deg_;
  double last_bad_t_ = 0.0;  // [s] last time the error was ≥ 5° (or no valid estimate)
  bool any_valid_ = false;
  double first_valid_t_ = 0.0;  // [s] first valid estimate (the filter trusts itself)
  double init_t_ = -1.0;        // [s] first step with the filter initialised (Converging)
  std::size_t updates_ = 0, valid_ = 0;
  TimeUs last_est_us_ = 0;
  fw::EstimationTelemetry last_tm_{};
  math::Vec3d truth_res_B_ = math::Vec3d::Zero();
  double res_converged_t_ = -1.0;  // [s] first time the residual-dipole estimate converged
};

}  // namespace adcs::sim

// Pointing summary metrics (issue H, docs/SCENARIOS.md "Pointing"). Sampled once per control
// period while the ADCS2 board is in POINTING; the error is the angle of the attitude error
// between the TRUE attitude and the firmware's reference q_RN (propagated from its 1 Hz
// evaluation time with omega_RN_R; onboard SGP4 vs truth orbit adds < 0.01°):
//
//   pointing_entry_s              first POINTING entry [s]; null if never
//   acquisition_time_s            from that entry to the first time the error stays below
//                                 the requirement (10°) for 60 s; null if never
//   pointing_error_deg            {sunlit, eclipse}: {p95, two_sigma (95.45th percentile),
//                                 max, mean, n} of the samples after acquisition with a valid
//                                 reference (ground station: above the mask); sunlit =
//                                 illumination ≥ 0.5
//   pointing_euler_two_sigma_deg  {sunlit, eclipse}: per axis [roll, pitch, yaw] two_sigma of
//                                 |Euler 1-2-3 angles of q_BR| (the seed states §6.6.1 per axis)
//   pointing_knowledge_error_deg  {p95, max}: estimate vs truth, every sample in POINTING with a
//                                 valid reference (not gated by acquisition)
//   pointing_control_error_deg    {p95, max}: estimate vs reference (the controller's own view)
//   pointing_settled_deg          diagnostic, not an acceptance metric: {from_s, sunlit, eclipse,
//                                 knowledge} blocks as pointing_error_deg over the samples from
//                                 one orbit after acquisition on (from_s: that time after the
//                                 entry; null blocks if the run ends first); separates the hold
//                                 from what the capture leaves behind (docs/POINTING.md "Session 10")
//   avg_power_mW_pointing         coils + drivers averaged over the time in POINTING
//   pointing_error_by_ref_deg     {"1".."7": {p95, two_sigma, max, mean, n}}: every sample with a
//                                 valid reference of that point_ref, no acquisition gate (the
//                                 ground-station pass: while above the mask)
//   slew_time_to_0p72_deg_s       from the first valid reference in POINTING to the first time
//                                 the true body rate about the reference's rate axis reaches
//                                 0.72°/s (§6.6.2); null if never (or the reference has no rate)
//   pointing_time_s               time spent in POINTING
//   pointing_states               control periods in POINTING per PointingTask state (why no dipole)
//   pointing_max_elevation_deg    ground-station refs: highest elevation the task saw
// Percentiles: linear interpolation between order statistics (numpy's default).
#pragma once
#include <cstdint>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/math/quaternion.hpp"
#include "firmware/adcs2/pointing_task.hpp"

namespace adcs::sim {

/// Percentile p in [0, 1] of v (linear interpolation, numpy default); v is sorted in place.
double percentile_linear(std::vector<double>& v, double p);

class PointingMetrics {
 public:
  /// End of a control period at t [s]: truth, illumination, the coil+driver power of the period
  /// [W], whether the board is in POINTING, and its pointing task (nullptr if unpowered).
  void update(double t, double dt, const math::Quatd& q_BN, const math::Vec3d& omega_BN_B, double illumination,
              double power_W, bool pointing, const fw::PointingTask* task, const fw::EstimationTask* est);
  /// orbit_period_s [s]: the settling time of pointing_settled_deg.
  explicit PointingMetrics(double orbit_period_s) : orbit_s_(orbit_period_s) {}
  bool any() const { return entry_t_ >= 0.0; }
  void write(nlohmann::ordered_json& j) const;

 private:
  struct Sample {
    double t = 0.0;
    double err_deg = 0.0;
    double euler_deg[3] = {0.0, 0.0, 0.0};
    double know_deg = -1.0, ctrl_deg = -1.0;  // < 0: no estimate
    bool sunlit = false;
    int ref_id = 0;
  };
  double orbit_s_;
  double entry_t_ = -1.0;
  double below_since_ = -1.0;   // start of the present run below the requirement
  double acquired_t_ = -1.0;
  double slew_t_ = -1.0;
  double ref_valid_t_ = -1.0;  // first valid reference in POINTING
  double t_pointing_ = 0.0, e_pointing_J_ = 0.0;
  std::vector<Sample> samples_;
  std::uint64_t states_[6] = {0, 0, 0, 0, 0, 0};
  double max_el_deg_ = -90.0;
  std::FILE* trace_ = nullptr;  // ADCS_POINT_TRACE=path: a line every 10 s (debugging)
};

}  // namespace adcs::sim

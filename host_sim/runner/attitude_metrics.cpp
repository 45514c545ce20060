#include "host_sim/runner/attitude_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "estimation/time/leap_seconds.hpp"
#include "host_sim/devices/sim_board.hpp"
#include "host_sim/runner/firmware_attitude.hpp"

namespace adcs::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

nlohmann::ordered_json stats(std::vector<double> v, bool with_rms = true) {
  nlohmann::ordered_json j;
  if (v.empty()) {
    j["max"] = nullptr;
    j["p95"] = nullptr;
    if (with_rms) j["rms"] = nullptr;
    j["n"] = 0;
    return j;
  }
  std::sort(v.begin(), v.end());
  double ss = 0.0;
  for (double x : v) ss += x * x;
  j["max"] = v.back();
  j["p95"] = v[static_cast<std::size_t>(0.95 * static_cast<double>(v.size() - 1))];
  if (with_rms) j["rms"] = std::sqrt(ss / static_cast<double>(v.size()));
  j["n"] = v.size();
  return j;
}

}  // namespace

void AttitudeMetrics::trace(double t, const math::Quatd& q_BN, const math::Vec3d& sun_B, double illumination,
                            const fw::EstimationTask& est) {
  const char* path = std::getenv("ADCS_EST_TRACE");
  if (path == nullptr) return;
  const auto& o = est.output();
  if (o.t_us == trace_last_us_ || std::fabs(o.t_us * 1e-6 - t) > 0.15) return;
  trace_last_us_ = o.t_us;
  if (trace_ == nullptr) {
    trace_ = std::fopen(path, "w");
    if (trace_ == nullptr) return;
    std::fputs("t,err_deg,illum,valid,sun_valid,sun_err_deg,n_lit,flag,sx,sy,sz,tx,ty,tz,r0,r1,r2,r3,r4,r5,sig_deg,ex,ey,ez,bmx,bmy,bmz,bgx,bgy,bgz,taux,tauy,tauz,resx,resy,resz,res_flags\n", trace_);
  }
  const auto& sun = est.sun_measurement();
  const math::Vec3d s = sun.value.s_B.cast<double>();
  const double se = kDeg * std::atan2(s.cross(sun_B).norm(), s.dot(sun_B));
  const double ae = o.valid ? kDeg * math::angle_between(o.value.q_BN.cast<double>(), q_BN) : -1.0;
  const auto& tm = est.telemetry();
  const math::Vec3d ev = math::to_rotation_vector(math::attitude_error(o.value.q_BN.cast<double>(), q_BN));
  std::fprintf(trace_, "%.1f,%.4f,%.3f,%d,%d,%.4f,%d,%d,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.4f,%.0f,%.0f,%.0f,%.4f,%.4f,%.4f,%.2f,%.2f,%.2f,%.6f,%.6f,%.6f,%d\n", t, ae,
               illumination, o.valid ? 1 : 0, sun.valid ? 1 : 0, se, sun.value.n_lit, int(sun.value.flag), s.x(), s.y(),
               s.z(), sun_B.x(), sun_B.y(), sun_B.z(), double(tm.residual[0]), double(tm.residual[1]),
               double(tm.residual[2]), double(tm.residual[3]), double(tm.residual[4]), double(tm.residual[5]),
               kDeg * double(o.value.sigma_att_rad), kDeg * ev.x(), kDeg * ev.y(), kDeg * ev.z(), double(tm.mag_bias_B_nT.x()),
               double(tm.mag_bias_B_nT.y()), double(tm.mag_bias_B_nT.z()), kDeg * double(tm.gyro_bias_B.x()),
               kDeg * double(tm.gyro_bias_B.y()), kDeg * double(tm.gyro_bias_B.z()), double(tm.residual_tau_B_nNm.x()),
               double(tm.residual_tau_B_nNm.y()), double(tm.residual_tau_B_nNm.z()), 1e3 * double(tm.residual_dipole_B.x()),
               1e3 * double(tm.residual_dipole_B.y()), 1e3 * double(tm.residual_dipole_B.z()), int(tm.residual_flags));
}

fw::EstimationConfig estimation_config(const Scenario& sc, const EnvironmentModel& env) {
  fw::EstimationConfig c;
  c.tle_line1 = sc.env.tle_line1.c_str();
  c.tle_line2 = sc.env.tle_line2.c_str();
  c.utc_at_t0 = env.start_jd_utc();
  c.t0_us = 0;
  const est::CalendarDate cal = est::calendar_from_jd(env.start_jd_utc());
  const Result<int> leap = est::tai_minus_utc_s(cal);
  c.tai_minus_utc_s = leap.ok() ? leap.value() : 37;
  // The permanent magnet only (measured before flight); the residual dipole is unknown onboard
  // (est::ResidualDipoleRls learns it). Session 4 gave the filter magnet + true residual.
  c.magnet_B = sc.spacecraft.permanent_magnet_B.cast<float>();
  c.inertia_B = sc.spacecraft.inertia_B.cast<float>();  // nominal (the truth has inertia_error)
  c.residual_dipole = sc.residual_dipole_estimation;
  c.albedo_compensation = sc.albedo_compensation != "off";
  c.albedo.zonal = sc.albedo_compensation == "zonal";
  c.mag_alignment = sc.mag_alignment;
  c.trust_sigma_rad = float(sc.trust_sigma_deg * 3.14159265358979 / 180.0);
  return c;
}

void AttitudeMetrics::update(double t, const math::Quatd& q_BN, const math::Vec3d& omega_BN_B,
                             const math::Vec3d& sun_B, double illumination, const fw::EstimationTask& est) {
  ++updates_;
  last_tm_ = est.telemetry();
  const auto& sun = est.sun_measurement();
  if (sun.valid && illumination > 0.5 && sun.t_us != last_est_us_ && std::fabs(sun.t_us * 1e-6 - t) < 0.2) {
    sun_err_deg_.push_back(kDeg * std::atan2(sun.value.s_B.cast<double>().cross(sun_B).norm(),
                                             sun.value.s_B.cast<double>().dot(sun_B)));
  }
  const auto& o = est.output();
  if (init_t_ < 0.0 && last_tm_.inits > 0) init_t_ = t;
  if (res_converged_t_ < 0.0 && (last_tm_.residual_flags & 2u) != 0) res_converged_t_ = t;
  trace(t, q_BN, sun_B, illumination, est);
  if (!o.valid) {
    last_bad_t_ = t;
    return;
  }
  if (o.t_us == last_est_us_) return;  // one sample per new estimate
  last_est_us_ = o.t_us;
  ++valid_;
  if (!any_valid_) first_valid_t_ = t;
  any_valid_ = true;
  const math::Quatd q_est = estimate_at(est, t);  // lag ≤ 0.1 s
  Sample s;
  s.t = t;
  s.ang_deg = kDeg * math::angle_between(q_est, q_BN);
  s.euler_deg = kDeg * math::to_euler123(math::attitude_error(q_est, q_BN)).cwiseAbs().maxCoeff();
  s.rate_deg_s = kDeg * (o.value.omega_BN_B.cast<double>() - omega_BN_B).norm();
  s.sunlit = illumination >= 0.5;
  if (s.ang_deg >= 5.0) last_bad_t_ = t;
  samples_.push_back(s);
}

void AttitudeMetrics::write(nlohmann::ordered_json& j) const {
  const bool conv = any_valid_ && !samples_.empty() && samples_.back().ang_deg < 5.0;
  j["convergence_time_s"] = conv ? nlohmann::ordered_json(last_bad_t_) : nlohmann::ordered_json(nullptr);
  j["filter_init_s"] = init_t_ >= 0.0 ? nlohmann::ordered_json(init_t_) : nlohmann::ordered_json(nullptr);
  j["estimate_first_valid_s"] = any_valid_ ? nlohmann::ordered_json(first_valid_t_) : nlohmann::ordered_json(nullptr);
  std::vector<double> sunlit, eclipse, rate, w1, e_sun, e_ecl, sunlit300, eclipse300;
  for (const Sample& s : samples_) {
    if (s.t <= 1000.0) w1.push_back(s.euler_deg);
    else (s.sunlit ? e_sun : e_ecl).push_back(s.euler_deg);
    if (conv && s.t > 300.0 && s.t > last_bad_t_) (s.sunlit ? sunlit300 : eclipse300).push_back(s.ang_deg);
    if (!conv || s.t <= last_bad_t_) continue;
    (s.sunlit ? sunlit : eclipse).push_back(s.ang_deg);
    rate.push_back(s.rate_deg_s);
  }
  nlohmann::ordered_json a;
  a["sunlit"] = stats(sunlit);
  a["eclipse"] = stats(eclipse);
  j["attitude_error_deg"] = a;
  j["attitude_error_after_300s_deg"] = {{"sunlit", stats(sunlit300, false)}, {"eclipse", stats(eclipse300, false)}};
  // The last 300 s of the run, whatever happened before (issue F: the error after an injected fault).
  std::vector<double> last300;
  for (const Sample& s : samples_) {
    if (s.t > samples_.back().t - 300.0) last300.push_back(s.ang_deg);
  }
  j["attitude_error_last_300s_deg"] = stats(last300, false);
  const auto mx = [](const std::vector<double>& v) {
    return v.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(*std::max_element(v.begin(), v.end()));
  };
  j["euler_error_max_deg"] = {{"w1_0_1000s", mx(w1)}, {"sunlit_after_1000s", mx(e_sun)}, {"eclipse_after_1000s", mx(e_ecl)}};
  nlohmann::ordered_json sv = stats(sun_err_deg_, false);
  j["sun_vector_error_deg"] = sv;
  j["rate_error_deg_s"] = stats(rate);
  const fw::EstimationTelemetry& tm = last_tm_;
  nlohmann::ordered_json e;
  e["valid_fraction"] = updates_ > 0 ? static_cast<double>(valid_) * 10.0 / static_cast<double>(updates_) : 0.0;
  e["state"] = static_cast<int>(tm.state);
  e["inits"] = tm.inits;
  e["p_resets"] = tm.p_resets;
  e["ukf_fault_steps"] = tm.ukf_fault_count;
  e["gyro_bias_deg_s"] = {tm.gyro_bias_B.x() * kDeg, tm.gyro_bias_B.y() * kDeg, tm.gyro_bias_B.z() * kDeg};
  e["mag_bias_nT"] = {tm.mag_bias_B_nT.x(), tm.mag_bias_B_nT.y(), tm.mag_bias_B_nT.z()};
  e["mag_align_deg"] = {tm.mag_align_rad.x() * kDeg, tm.mag_align_rad.y() * kDeg, tm.mag_align_rad.z() * kDeg};
  e["mag_align_valid"] = tm.mag_align_valid;
  e["mag_align_samples"] = tm.mag_align_samples;
  e["gyro_samples"] = tm.gyro_samples;
  e["gyro_invalid"] = tm.gyro_invalid;
  e["gyro_excluded"] = tm.gyro_excluded;  // issue F: 10 Hz samples left out after an FDI gyro fault
  const math::Vec3d m_est = tm.residual_dipole_B.cast<double>();
  e["residual_dipole"] = {{"estimate_Am2", {m_est.x(), m_est.y(), m_est.z()}},
                          {"truth_Am2", {truth_res_B_.x(), truth_res_B_.y(), truth_res_B_.z()}},
                          {"error_Am2", (m_est - truth_res_B_).norm()},
                          {"sigma_Am2", tm.residual_sigma_Am2},
                          {"samples", tm.residual_samples},
                          {"skipped", tm.residual_skipped},
                          {"converged", (tm.residual_flags & 2u) != 0},
                          {"converged_s", res_converged_t_ >= 0.0 ? nlohmann::ordered_json(res_converged_t_) : nlohmann::ordered_json(nullptr)}};
  j["estimation"] = e;
}

}  // namespace adcs::sim

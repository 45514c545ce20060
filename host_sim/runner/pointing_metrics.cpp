#include "host_sim/runner/pointing_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "host_sim/runner/firmware_attitude.hpp"

namespace adcs::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kRequirementDeg = 10.0;   // §6.6.1 sunlit requirement: acquisition threshold
constexpr double kAcquireHold_s = 60.0;    // issue H: below the requirement for 60 s
constexpr double kSlewRate = 0.72 / kDeg;  // [rad/s] §6.6.2
constexpr double kTwoSigma = 0.9545;

nlohmann::ordered_json null_or(double v) { return v >= 0.0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

nlohmann::ordered_json block(std::vector<double> v) {
  nlohmann::ordered_json j;
  j["n"] = v.size();
  if (v.empty()) {
    j["p95"] = j["two_sigma"] = j["max"] = j["mean"] = nullptr;
    return j;
  }
  double sum = 0.0;
  for (double x : v) sum += x;
  j["p95"] = percentile_linear(v, 0.95);
  j["two_sigma"] = percentile_linear(v, kTwoSigma);
  j["max"] = v.back();
  j["mean"] = sum / static_cast<double>(v.size());
  return j;
}

}  // namespace

double percentile_linear(std::vector<double>& v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  const double f = pos - static_cast<double>(i);
  return v[i] + f * (v[i + 1] - v[i]);
}

void PointingMetrics::update(double t, double dt, const math::Quatd& q_BN, const math::Vec3d& omega_BN_B,
                             double illumination, double power_W, bool pointing, const fw::PointingTask* task,
                             const fw::EstimationTask* est) {
  if (!pointing || task == nullptr) {
    below_since_ = -1.0;
    return;
  }
  if (entry_t_ < 0.0) entry_t_ = t - dt;
  t_pointing_ += dt;
  e_pointing_J_ += power_W * dt;
  const fw::PointingTelemetry& tm = task->telemetry();
  const auto st = static_cast<std::size_t>(tm.state);
  if (st < 6) ++states_[st];
  if (tm.point_ref == 1 || tm.point_ref == 2) max_el_deg_ = std::fmax(max_el_deg_, kDeg * tm.elevation_rad);
  math::Quatd q_RN;
  if (!reference_at(*task, t, q_RN)) {
    below_since_ = -1.0;
    return;
  }
  const auto& ref = task->reference();
  const math::Quatd q_BR = math::attitude_error(q_BN, q_RN);
  Sample s;
  s.t = t;
  s.err_deg = kDeg * math::angle_between(q_BN, q_RN);
  const math::Vec3d e = math::to_euler123(q_BR).cwiseAbs() * kDeg;
  for (int i = 0; i < 3; ++i) s.euler_deg[i] = e[i];
  s.sunlit = illumination >= 0.5;
  s.ref_id = task->telemetry().point_ref;
  if (ref_valid_t_ < 0.0) ref_valid_t_ = t;
  if (est != nullptr && est->output().valid) {
    const math::Quatd q_est = estimate_at(*est, t);
    s.know_deg = kDeg * math::angle_between(q_est, q_BN);
    s.ctrl_deg = kDeg * math::angle_between(q_est, q_RN);
  }
  // Slew: true rate about the reference's rate axis (in B) against 0.72 deg/s.
  const math::Vec3d w_R = ref.value.omega_RN_R.cast<double>();
  if (slew_t_ < 0.0 && w_R.norm() > 1e-9) {
    const math::Vec3d axis_B = math::rotate(q_BR, w_R.normalized());
    if (omega_BN_B.dot(axis_B) >= kSlewRate) slew_t_ = t - ref_valid_t_;
  }
  if (acquired_t_ < 0.0) {
    if (s.err_deg >= kRequirementDeg) {
      below_since_ = -1.0;
    } else {
      if (below_since_ < 0.0) below_since_ = t;
      if (t - below_since_ >= kAcquireHold_s) acquired_t_ = below_since_;
    }
  }
  samples_.push_back(s);
  if (trace_ == nullptr && std::getenv("ADCS_POINT_TRACE") != nullptr) trace_ = std::fopen(std::getenv("ADCS_POINT_TRACE"), "w");
  if (trace_ != nullptr && std::fmod(t + 1e-6, 10.0) < 0.05) {  // every 10 s: t, error, knowledge, control, Euler, |w|, m
    const auto& m = task->dipole();
    std::fprintf(trace_, "%.1f %.2f %.2f %.2f %.2f %.2f %.2f %.4f %d %.5f %.5f %.5f\n", t, s.err_deg, s.know_deg, s.ctrl_deg,
                 e[0], e[1], e[2], kDeg * omega_BN_B.norm(), int(tm.state), m.value.x(), m.value.y(), m.value.z());
    std::fflush(trace_);
  }
}

void PointingMetrics::write(nlohmann::ordered_json& j) const {
  j["pointing_entry_s"] = null_or(entry_t_);
  j["acquisition_time_s"] = acquired_t_ >= 0.0 ? nlohmann::ordered_json(acquired_t_ - entry_t_) : nlohmann::ordered_json(nullptr);
  std::vector<double> err[2], eul[2][3], know, ctrl, settled[2], settled_know;
  const double settled_t = acquired_t_ + orbit_s_;
  for (const Sample& s : samples_) {
    if (s.know_deg >= 0.0) {  // every sample in POINTING with a valid reference
      know.push_back(s.know_deg);
      ctrl.push_back(s.ctrl_deg);
    }
    if (acquired_t_ < 0.0 || s.t < acquired_t_) continue;
    const int k = s.sunlit ? 0 : 1;
    err[k].push_back(s.err_deg);
    if (s.t >= settled_t) {
      settled[k].push_back(s.err_deg);
      if (s.know_deg >= 0.0) settled_know.push_back(s.know_deg);
    }
    for (int i = 0; i < 3; ++i) eul[k][i].push_back(s.euler_deg[i]);
  }
  nlohmann::ordered_json pe, pu;
  const char* names[2] = {"sunlit", "eclipse"};
  for (int k = 0; k < 2; ++k) {
    pe[names[k]] = block(err[k]);
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (auto& v : eul[k]) a.push_back(v.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(percentile_linear(v, kTwoSigma)));
    pu[names[k]] = a;
  }
  j["pointing_error_deg"] = pe;
  nlohmann::ordered_json by = nlohmann::ordered_json::object();
  for (int id = 1; id <= 7; ++id) {
    std::vector<double> v;
    for (const Sample& s : samples_)
      if (s.ref_id == id) v.push_back(s.err_deg);
    if (!v.empty()) by[std::to_string(id)] = block(v);
  }
  j["pointing_error_by_ref_deg"] = by;
  j["pointing_euler_two_sigma_deg"] = pu;
  nlohmann::ordered_json kn = block(know), ct = block(ctrl);
  j["pointing_settled_deg"] = {{"from_s", acquired_t_ >= 0.0 ? nlohmann::ordered_json(settled_t - entry_t_) : nlohmann::ordered_json(nullptr)},
                                {"sunlit", block(settled[0])},
                                {"eclipse", block(settled[1])},
                                {"knowledge", block(settled_know)}};
  j["pointing_knowledge_error_deg"] = {{"p95", kn["p95"]}, {"max", kn["max"]}};
  j["pointing_control_error_deg"] = {{"p95", ct["p95"]}, {"max", ct["max"]}};
  j["avg_power_mW_pointing"] = t_pointing_ > 0.0 ? nlohmann::ordered_json(1e3 * e_pointing_J_ / t_pointing_) : nlohmann::ordered_json(nullptr);
  j["slew_time_to_0p72_deg_s"] = null_or(slew_t_);
  j["pointing_time_s"] = t_pointing_;
  const char* names_st[6] = {"inactive", "no_estimate", "no_orbit", "no_reference", "no_field", "active"};
  nlohmann::ordered_json sts;
  for (int i = 0; i < 6; ++i) sts[names_st[i]] = states_[i];
  j["pointing_states"] = sts;
  j["pointing_max_elevation_deg"] = max_el_deg_;
}

}  // namespace adcs::sim

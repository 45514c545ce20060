#include "firmware/adcs2/estimation_task.hpp"

#include <cmath>
#include <initializer_list>

#include "estimation/attitude/ukf_tuning.hpp"
#include "estimation/attitude/wahba.hpp"
#include "estimation/frames/ecef.hpp"
#include "estimation/frames/orbit_frame.hpp"
#include "estimation/sun/eclipse.hpp"
#include "estimation/sun/sun.hpp"
#include "estimation/sunsensor/albedo_pipeline.hpp"
#include "estimation/time/gmst.hpp"

namespace adcs::fw {
namespace {

est::JulianDate add_us(const est::JulianDate& jd, std::int64_t dt_us) {
  const std::int64_t day_us = 86400LL * 1000000LL;
  const std::int64_t whole = dt_us / day_us;
  const double rem = double(dt_us - whole * day_us) / double(day_us);
  return est::normalized(est::JulianDate{jd.day + double(whole), jd.frac + rem});
}

/// Decimal year for the IGRF date (Julian years from J2000; < 1 day off, irrelevant for SV).
float decimal_year(const est::JulianDate& jd) {
  return float(2000.0 + ((jd.day - est::kJdJ2000) + jd.frac) / 365.25);
}

}  // namespace

Status EstimationTask::configure(const EstimationConfig& cfg, hal::Adc* adc) {
  configured_ = false;
  tm_ = EstimationTelemetry{};
  out_ = Stamped<AttitudeEstimate>{};
  if (cfg.tle_line1 == nullptr || cfg.tle_line2 == nullptr) return Status::InvalidArgument;
  for (const float q : {cfg.q_omega_nadir, cfg.q_omega_hold}) {
    if (!(q >= 0.0f) || !std::isfinite(q)) return Status::InvalidArgument;
  }
  est::Tle tle;
  if (!est::parse_tle(cfg.tle_line1, cfg.tle_line2, tle).ok()) return Status::InvalidArgument;
  if (sgp4_.init(tle) != est::Sgp4Error::None) return Status::InvalidArgument;
  est::UkfConfig<float> uc = est::ukf_config_tuned<float>(cfg.gyro_samples_per_step, cfg.magnet_B, cfg.gyro_propagation);
  uc.inertia_C = cfg.inertia_B;
  for (int i = 0; i < 3; ++i) {
    uc.r_diag[i] = cfg.sun_sigma_rad * cfg.sun_sigma_rad;
    if (!cfg.gyro_propagation) uc.q_diag[3 + i] = cfg.q_omega;
    uc.p0_diag[i] = cfg.p0_attitude;
  }
  const Status s = ukf_.configure(uc);
  if (!ok(s)) return s;
  cfg_ = cfg;
  cfg_.tle_line1 = nullptr;  // not kept: the caller's buffers
  cfg_.tle_line2 = nullptr;
  gyro_ = drivers::AnalogGyro(adc, cfg.gyro);
  sun_panels_ = drivers::SunPanels(adc, cfg.sun);
  adc_ = adc;
  est::sun::tilted_normals(cfg.tilted.tilt_rad, cell_n_B_);
  igrf_day_ = -1.0;
  align_ = est::MagAlignment(cfg.mag_alignment_cfg);
  gyro_sum_.setZero();
  gyro_n_ = 0;
  dipole_sum_uAm2_.setZero();
  dipole_n_ = 0;
  res_rls_.configure(cfg.residual);
  res_prev_ = ResidualPrev{};
  res_.value.setZero();
  res_.valid = false;
  configured_ = true;
  tm_.state = EstState::WaitingInit;
  return Status::Ok;
}

void EstimationTask::read_gyro(TimeUs now_us) {
  last_gyro_ = configured_ ? gyro_.read(now_us, NAN) : Stamped<drivers::GyroSample>{};  // no gyro thermometer modelled
}

Status EstimationTask::set_tle(const char* line1, const char* line2) {
  if (line1 == nullptr || line2 == nullptr) return Status::InvalidArgument;
  est::Tle tle;
  if (!est::parse_tle(line1, line2, tle).ok()) return Status::InvalidArgument;
  est::Sgp4 fresh;
  if (fresh.init(tle) != est::Sgp4Error::None) return Status::InvalidArgument;
  if (configured_) sgp4_ = fresh;
  return Status::Ok;
}

void EstimationTask::set_time_reference(const est::JulianDate& utc_at_t0, TimeUs t0_us) {
  cfg_.utc_at_t0 = utc_at_t0;
  cfg_.t0_us = t0_us;
  igrf_day_ = -1.0;  // the IGRF date follows the clock at the next step
}

void EstimationTask::sample_gyro(TimeUs now_us) {
  if (!configured_) return;
  read_gyro(now_us);
  const Stamped<drivers::GyroSample>& g = last_gyro_;
  if (!gyro_usable_) {
    ++tm_.gyro_excluded;
    return;
  }
  if (!g.valid) {
    ++tm_.gyro_invalid;
    return;
  }
  gyro_sum_ += g.value.omega_B;
  ++gyro_n_;
  ++tm_.gyro_samples;
}

std::uint8_t EstimationTask::orbit_field(const est::JulianDate& utc, math::Vec3d& r_km, math::Vec3d& v_km_s,
                                         double& gmst, math::Vec3f& b_N_nT, est::Sgp4Error* sgp4_error) const {
  const est::Sgp4Error e = sgp4_.propagate_jd(utc.day, utc.frac, r_km, v_km_s);
  if (sgp4_error != nullptr) *sgp4_error = e;
  if (e != est::Sgp4Error::None) return 1u;
  gmst = est::gmst82_rad(utc);  // UT1 ≈ UTC (|DUT1| < 0.9 s: 0.004° of Earth rotation)
  const math::Mat3f dcm_EN = est::dcm_EN<float>(float(gmst));
  const math::Vec3f r_N_m = (r_km * 1000.0).cast<float>();
  const Result<math::Vec3f> b_E = igrf_.field_ecef_nT(dcm_EN * r_N_m);
  if (!b_E.ok()) return 4u;
  b_N_nT = dcm_EN.transpose() * b_E.value();
  return 0u;
}

Status EstimationTask::predict_field_O_T(TimeUs t_us, math::Vec3f& b_O_T) const {
  if (!models_valid()) return Status::NotReady;
  const est::JulianDate utc = add_us(cfg_.utc_at_t0, std::int64_t(t_us) - std::int64_t(cfg_.t0_us));
  math::Vec3d r_km, v_km_s;
  double gmst = 0.0;
  math::Vec3f b_N_nT;
  if (orbit_field(utc, r_km, v_km_s, gmst, b_N_nT) != 0u) return Status::InvalidArgument;
  const Result<math::Mat3f> o = est::dcm_ON<float>(r_km.cast<float>(), v_km_s.cast<float>());
  if (!o.ok()) return Status::InvalidArgument;
  b_O_T = o.value() * b_N_nT * 1e-9F;
  return Status::Ok;
}

bool EstimationTask::models(TimeUs now_us) {
  const est::JulianDate utc = add_us(cfg_.utc_at_t0, std::int64_t(now_us) - std::int64_t(cfg_.t0_us));
  tm_.model_faults = 0;
  tm_.sgp4_error = 0;
  if (utc.day != igrf_day_) {
    if (!ok(igrf_.set_date(decimal_year(utc)))) {
      tm_.model_faults = 2u;
      return false;
    }
    igrf_day_ = utc.day;
  }
  math::Vec3d r_km, v_km_s;
  double gmst = 0.0;
  est::Sgp4Error e = est::Sgp4Error::None;
  tm_.model_faults = orbit_field(utc, r_km, v_km_s, gmst, b_N_nT_, &e);
  tm_.sgp4_error = std::uint8_t(e);
  if (tm_.model_faults != 0u) return false;
  r_N_km_ = r_km.cast<float>();
  v_N_km_s_ = v_km_s.cast<float>();
  gmst_rad_ = float(gmst);
  const est::JulianDate tt = add_us(utc, (std::int64_t(cfg_.tai_minus_utc_s) * 1000000LL) + 32184000LL);
  const est::SunVector sv = est::sun_N(tt);
  sun_N_ = sv.sHat.cast<float>();
  const auto il = est::illumination_conical<double>(r_km, sv.sHat * sv.dist_km);
  eclipse_ = !il.ok() || il.value().fraction < 0.95;  // penumbra too: no sun vector (dimmed faces under the cut)
  tm_.eclipse = eclipse_;
  return true;
}

bool EstimationTask::tilted_cosines(const drivers::SunPanelsSample& p, float (&c)[est::sun::kTiltedCells]) {
  // Seed 000 §5.4 cell order n1..n12 on faces +x +x +y +y +z +z −x −x −y −y −z −z.
  static constexpr int kFace[est::sun::kTiltedCells] = {0, 0, 2, 2, 4, 4, 1, 1, 3, 3, 5, 5};
  const float vref = float(adc_->reference_uV()) * 1e-6f;
  const float full = float((1u << adc_->resolution_bits()) - 1u);
  for (int k = 0; k < est::sun::kTiltedCells; ++k) {
    std::uint16_t counts = 0;
    if (!ok(adc_->read(std::uint8_t(cfg_.cell_channel0 + k), counts))) return false;
    const float i_A = float(counts) * vref / full / cfg_.cell_V_per_A;
    const float t_C = std::isfinite(p.t_C[kFace[k]]) ? p.t_C[kFace[k]] : cfg_.cell_cal.t_ref_C;
    const est::sun::NormalisedCurrent n = est::sun::normalise_current(cfg_.cell_cal, i_A, t_C, est::sun::TempModel::Proportional);
    if (n.saturated) return false;
    c[k] = n.c;
  }
  return true;
}

void EstimationTask::measure_sun(TimeUs now_us) {
  sun_.valid = false;
  sun_.t_us = now_us;
  const Stamped<drivers::SunPanelsSample> p = sun_panels_.read(now_us);
  if (!p.valid) {
    tm_.sun_flag = std::uint8_t(est::sun::SunFlag::Saturated);
    return;
  }
  est::sun::ChannelCal cal[est::sun::kFaces];
  float t_C[est::sun::kFaces];
  for (int f = 0; f < est::sun::kFaces; ++f) {
    cal[f] = cfg_.photodiode_cal;
    t_C[f] = std::isfinite(p.value.t_C[f]) ? p.value.t_C[f] : cfg_.photodiode_cal.t_ref_C;
  }
  float c[est::sun::kFaces];
  (void)est::sun::normalise_faces(cal, p.value.i_A, t_C, est::sun::TempModel::Proportional, c);
  if (cfg_.tilted_cells) {
    float ct[est::sun::kTiltedCells];
    if (adc_ == nullptr || !tilted_cosines(p.value, ct)) {
      tm_.sun_flag = std::uint8_t(est::sun::SunFlag::Saturated);
      return;
    }
    if (cfg_.albedo_compensation && ukf_.initialised() && out_.valid) {
      est::sun::AlbedoInputs ai;
      ai.r_N_km = r_N_km_;
      ai.sHat_N = sun_N_;
      ai.q_BN = out_.value.q_BN;
      sun_ = est::sun::stamp(est::sun::sun_tilted_compensated(cfg_.tilted, cell_n_B_, cfg_.albedo, ct, ai, 1), now_us);
    } else {
      sun_ = est::sun::stamp(est::sun::sun_tilted(cfg_.tilted, cell_n_B_, ct), now_us);
    }
  } else if (cfg_.albedo_compensation && ukf_.initialised() && out_.valid) {
    // Onboard Earth-albedo compensation (estimation/sunsensor/albedo_pipeline.hpp) with the
    // present attitude estimate: predict, subtract, solve, re-align, once.
    est::sun::AlbedoInputs ai;
    ai.r_N_km = r_N_km_;
    ai.sHat_N = sun_N_;
    ai.q_BN = out_.value.q_BN;
    sun_ = est::sun::stamp(est::sun::sun_six_compensated(cfg_.six_face, est::sun::SixFaceAlgo::ThreeLargest,
                                                         cfg_.albedo, c, ai, 1), now_us);
  } else {
    sun_ = est::sun::stamp(est::sun::sun_three_largest(cfg_.six_face, c), now_us);
  }
  tm_.sun_flag = std::uint8_t(sun_.value.flag);
}

void EstimationTask::sample_dipole(const DetumbleTelemetry& tm) {
  if (dipole_n_ >= 1000) return;  // bounded: steps are 1 s (10 periods); a stall keeps the mean
  dipole_sum_uAm2_ += math::Vec3f(float(tm.m_avg_B_uAm2[0]), float(tm.m_avg_B_uAm2[1]), float(tm.m_avg_B_uAm2[2]));
  ++dipole_n_;
}

void EstimationTask::step(TimeUs now_us, const DetumbleTelemetry& mag) {
  if (!configured_) return;
  ++tm_.steps;
  if (!models(now_us)) {
    tm_.state = EstState::NoOrbit;
    out_.valid = false;
    return;
  }
  measure_sun(now_us);
  const bool mag_fresh = mag.b_valid && mag.b_t_us != last_mag_t_us_;
  if (mag_fresh) last_mag_t_us_ = mag.b_t_us;
  const math::Vec3f b_raw_nT(float(mag.b_B_nT[0]), float(mag.b_B_nT[1]), float(mag.b_B_nT[2]));
  const bool gyro_ok = gyro_n_ > 0;
  const math::Vec3f gyro = gyro_ok ? math::Vec3f(gyro_sum_ / float(gyro_n_)) : math::Vec3f(math::Vec3f::Zero());
  gyro_sum_.setZero();
  gyro_n_ = 0;
  const math::Vec3f dipole_B = dipole_n_ > 0 ? math::Vec3f(dipole_sum_uAm2_ * (1e-6f / float(dipole_n_))) : math::Vec3f(math::Vec3f::Zero());
  dipole_sum_uAm2_.setZero();
  dipole_n_ = 0;
  const bool sun_ok = sun_.valid && !eclipse_;
  // Magnetometer alignment from the Sun–field angle: accurate samples only (three lit faces,
  // the filter trusted, so its bias estimate has converged); the field corrected once valid.
  if (cfg_.mag_alignment && trusted_ && sun_ok && mag_fresh && sun_.value.n_lit == 3) {
    if (align_.add(b_raw_nT, tm_.mag_bias_B_nT, b_N_nT_, sun_.value.s_B, sun_N_)) align_.solve(now_us);
  }
  const math::Vec3f b_B_nT = align_.correct(b_raw_nT, tm_.mag_bias_B_nT);
  tm_.mag_align_rad = align_.delta().value;
  tm_.mag_align_valid = align_.delta().valid;
  tm_.mag_align_samples = align_.samples();
  if (!ukf_.initialised()) {
    // Table 6.1 step 0.1: SVD Wahba with the seed weights σ⁻² (§6.2.2), only when trusted.
    est::VectorObservation<float> o[2];
    o[0].b_B = sun_.value.s_B; o[0].r_N = sun_N_; o[0].weight = 1.0f / 0.0034f; o[0].valid = sun_ok;
    o[1].b_B = b_B_nT; o[1].r_N = b_N_nT_; o[1].weight = 1.0f / 0.0027f; o[1].valid = mag_fresh;
    const est::WahbaSolution<float> w = est::wahba_svd(o, 2);
    const est::UkfBiasMemory<float> mem = ukf_.bias_memory();
    if (gyro_ok && ok(ukf_.init_from_wahba(w, gyro, now_us, mem.valid ? &mem : nullptr))) {
      ++tm_.inits;
      trusted_ = false;
      last_step_us_ = now_us;
    }
    tm_.state = ukf_.initialised() ? EstState::Converging : EstState::WaitingInit;
    out_.valid = false;
    return;
  }
  est::UkfInput<float> in;
  in.t_us = now_us;
  in.dt_s = float(double(now_us - last_step_us_) * 1e-6);
  last_step_us_ = now_us;
  in.sun_B = sun_.value.s_B; in.sun_N = sun_N_; in.sun_fresh = sun_.valid; in.eclipse = eclipse_;
  if (cfg_.sun_geometry_r && sun_.value.var_B.maxCoeff() > 0.0f) {
    in.sun_var_B = sun_.value.var_B.cwiseMax(cfg_.sun_var_floor);
    for (int a = 0; a < 3; ++a) {
      if (sun_.value.s_B[a] == 0.0f) in.sun_var_B[a] = cfg_.sun_dark_axis_var;  // cut axis
    }
  }
  in.mag_B_nT = b_B_nT; in.mag_N_nT = b_N_nT_; in.mag_fresh = mag_fresh;
  in.omega_meas_B = gyro; in.gyro_fresh = gyro_ok;
  // The coils' torque on the dynamics model (issue H), plus the converged residual dipole.
  const math::Vec3f fed_B = res_.valid ? res_.value : math::Vec3f(math::Vec3f::Zero());
  in.dipole_B = dipole_B + fed_B;
  if (!cfg_.gyro_propagation) {  // the values checked by configure(): Ok by construction
    const float q = rate_noise_ == RateNoise::NadirHold      ? cfg_.q_omega_hold
                    : rate_noise_ == RateNoise::NadirCapture ? cfg_.q_omega_nadir
                                                             : cfg_.q_omega;
    (void)ukf_.set_rate_process_noise(q);
  }
  const Status s = ukf_.step(in);
  const auto& e = ukf_.output();
  out_.value.q_BN = e.value.q_BN;
  out_.value.omega_BN_B = e.value.omega_BN_B;
  out_.value.sigma_att_rad = e.value.attitude_sigma_rad;  // full-angle σ = 2·√P_qq (half-angle state)
  out_.t_us = now_us;
  if (e.valid && e.value.attitude_sigma_rad <= cfg_.trust_sigma_rad) trusted_ = true;
  out_.valid = e.valid && trusted_;
  tm_.gyro_bias_B = e.value.gyro_bias_B;
  tm_.mag_bias_B_nT = e.value.mag_bias_B_nT;
  for (int i = 0; i < 9; ++i) tm_.residual[i] = e.value.residual[i];
  tm_.blocks = e.value.blocks;
  tm_.ukf_faults = e.value.faults;
  tm_.ukf_fault_count = e.value.fault_count;
  tm_.p_resets = e.value.p_reset_count;
  tm_.state = !ok(s) ? EstState::Degraded : (trusted_ ? EstState::Running : EstState::Converging);
  sample_residual(in, s, fed_B);
}

// Residual dipole, estimation/attitude/residual_dipole.hpp Eq. (1), sample of interval k−1 → k:
//   τ_{k−1} = J (c_{k−1} + r_k − r_{k−1}) / Δt + m_fed,{k−1} × b_{k−1},
// c = ω⁺ − ω⁻ the UKF's rate correction, r = ω_meas − ω̂⁻ − b̂_g⁻ its gyro residual (≈ the
// a-priori rate error, truth − ω⁻, plus noise): the truth obeys ω_k = F(ω_{k−1}) + τ Δt/J and the
// filter ω⁻_k = F(ω⁺_{k−1}), so (ω_k − ω⁻_k) − (ω_{k−1} − ω⁺_{k−1}) = τ Δt/J. The correction
// alone lags the torque by the rate loop's ≈ 100 s time constant (√(q_ω/R_gyro) ≈ 0.01 per
// step), which shrinks the estimate when the field turns faster than that in B (a tumble);
// the residual difference r_k − r_{k−1} restores it, and its noise is differenced (a regressor
// that turns slowly cancels it in the sums). b is the onboard field rotated by the a-priori
// attitude of step k−1: the posterior carries that step's gyro noise (through the attitude-rate
// gain), which also enters the sample through −r_{k−1} scaled by J/Δt, and a regressor whose
// noise correlates with the sample's biases least squares (errors in variables: a common
// (30, 7, 60) µA m² over the nadir Monte Carlo, ∝ σ_gyro², docs/POINTING.md "Session 14").
// m_fed × b added back: the regression sees the whole residual whatever part the filter
// already models, so feeding the estimate back does not close a loop on it. Sampled only on
// clean steps of a trusted filter with the gyro used in both steps, whatever the coils drive:
// a gate on the coil dipole selects steps by the controller's answer to the very torque
// sampled, which biased the estimate (docs/POINTING.md "Session 13").
void EstimationTask::sample_residual(const est::UkfInput<float>& in, Status s, const math::Vec3f& fed_B) {
  tm_.residual_flags = 0;
  if (!cfg_.residual_dipole) return;
  const auto& e = ukf_.output().value;
  const bool clean = ok(s) && out_.valid && in.gyro_fresh && (e.blocks & est::kBlockGyro) != 0 && in.dt_s > 0.5f &&
                     in.dt_s < 2.0f;
  const math::Vec3f r_gyro(e.residual[6], e.residual[7], e.residual[8]);
  if (clean && res_prev_.ok) {
    const math::Vec3f dw = res_prev_.c + r_gyro - res_prev_.r;
    const math::Vec3f tau_nNm = cfg_.inertia_B * dw * (1e9f / in.dt_s) + res_prev_.fed_B.cross(res_prev_.b_uT) * 1e3f;
    tm_.residual_tau_B_nNm = tau_nNm;
    if (res_rls_.update(tau_nNm, res_prev_.b_uT)) tm_.residual_flags |= 4u;
  }
  res_prev_.ok = clean;
  res_prev_.c = e.omega_BN_B - e.omega_prior_BN_B;
  res_prev_.r = r_gyro;
  res_prev_.fed_B = fed_B;
  res_prev_.b_uT = math::rotate(e.q_prior_BN, b_N_nT_) * 1e-3f;
  const est::ResidualDipoleEstimate& r = res_rls_.estimate();
  // Fed only when significant (|m̂| > residual_significance · √trace P): a dipole the RLS
  // cannot tell from zero would add its estimation error (≈ 2e-5 A m²) as a torque bias.
  const bool use = r.converged && r.m_B.norm() > cfg_.residual_significance * r.sigma_Am2;
  res_.value = use ? r.m_B : math::Vec3f(math::Vec3f::Zero());
  res_.valid = use;
  res_.t_us = in.t_us;
  tm_.residual_dipole_B = r.m_B;
  tm_.residual_sigma_Am2 = r.sigma_Am2;
  tm_.residual_samples = r.samples;
  tm_.residual_skipped = r.skipped;
  if (r.valid) tm_.residual_flags |= 1u;
  if (r.converged) tm_.residual_flags |= 2u;
}

}  // namespace adcs::fw

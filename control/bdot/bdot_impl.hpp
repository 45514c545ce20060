// Member definitions of Bdot<S>; included only by bdot_float.cpp and bdot_fixed.cpp, which
// instantiate it explicitly (so the ADCS1 image links only the fixed-point one).
#pragma once
#include "control/bdot/bdot.hpp"

namespace adcs::control::bdot {

template <class S>
Status Bdot<S>::configure(const BdotConfig<S>& c) {
  configured_ = false;
  // Constants as constexpr locals: evaluated at compile time, no double at run time on ADCS1.
  static constexpr Gain kGainLimit = N::template from<Gain>(16.0);
  static constexpr Field kFieldLimit = N::template from<Field>(256.0);
  static constexpr Coef kOne = N::template from<Coef>(1.0);
  static constexpr Sq kOneSq = N::template from<Sq>(1.0);
  const Real zero{};
  const bool ok_rates = c.ts_s > zero && c.wc_rad_s > zero;
  const bool ok_window = c.outlier_window >= 3 && c.outlier_window <= kMaxWindow;
  const bool ok_gain = c.schedule == GainSchedule::kConstant
                           ? c.cd >= Gain{}
                           : (c.k_sched >= Gain{} && c.k_sched < kGainLimit &&
                              c.b_floor_uT > Field{});
  bool ok_limits = c.b_abs_max_uT > Field{} && c.b_abs_max_uT <= kFieldLimit;
  for (int i = 0; i < 3; ++i) {
    ok_limits = ok_limits && c.m_max_B[i] >= Dipole{};
  }
  // enter <= leave <= 1 rad/s (the fixed comparison needs ω_thr² <= 1 to stay in 64 bits).
  const bool ok_done = c.done.shift >= 1 && c.done.shift <= 20 && c.done.vec_shift >= 1 && c.done.vec_shift <= 12 &&
                       !N::sq_less(kOneSq, kOneSq, c.done.raw_max_rate2) &&
                       !N::sq_less(c.done.leave_rate2, kOneSq, c.done.enter_rate2) &&
                       !N::sq_less(kOneSq, kOneSq, c.done.leave_rate2);
  // fast branch: leave <= enter <= 1 rad² per sample, EMA shift 0..8
  const bool ok_fast = c.fast_shift <= 8 && !N::sq_less(c.fast_enter_step2, kOneSq, c.fast_leave_step2) &&
                       !N::sq_less(kOneSq, kOneSq, c.fast_enter_step2);
  if (!(ok_rates && ok_window && ok_gain && ok_limits && ok_done && ok_fast)) {
    return Status::InvalidArgument;
  }
  cfg_ = c;
  a_ = N::exp_neg(N::template mul<Real>(c.wc_rad_s, c.ts_s));
  if (c.svf_unit_dc) {
    b_ = N::template div<Real>(kOne - a_, c.ts_s);
  } else {
    b_ = c.wc_rad_s;
  }
  svf_.set_coefficients(a_, b_);
  inv_ts_ = N::template div<Real>(N::template from<Real>(1.0), c.ts_s);
  outlier_.configure(c.outlier_window, c.outlier_threshold_uT);
  det_.configure(c.done);
  b2_floor_ = N::norm2(Vec3T<Field>{c.b_floor_uT, Field{}, Field{}});
  b2_norm_min_ = N::norm2(Vec3T<Field>{c.b_norm_min_uT, Field{}, Field{}});
  configured_ = true;
  reset();
  return Status::Ok;
}

template <class S>
void Bdot<S>::reset() {
  svf_.reset();
  outlier_.reset();
  det_.reset();
  same_run_ = 0;
  have_accepted_ = false;
  t_accepted_ = 0;
  bad_run_ = 0;
  m_last_ = {};
  last_raw_ = {};
  have_prev_ = false;
  fast_ = false;
  lp_step2_ = Sq{};
  big_run_ = 0;
}

// Ḃ at t_k of a field turning between two samples: for a rotation ω over T_s,
// (b_k × b_{k−1})/|b|² = sin θ · ω̂⊥ ≈ ω⊥ T_s, so Ḃ(t_k) = −ω⊥ × b_k = −(c_n × b_k)/T_s with
// c_n = (b_k × b_{k−1})/|b_k|². Unlike the difference (b_k − b_{k−1})/T_s (the chord, i.e.
// Ḃ at t_k − T_s/2) it has no half-sample lag, and its direction stays right up to θ = π
// (|ω⊥| < π/T_s = 1800 deg/s at 10 Hz, the aliasing limit). Field-typed intermediates: c in
// uT² (Q16 on ADCS1: |b| <= 181 uT, the HMC6343 range is checked before), c_n dimensionless.
// The result is Ḃ predicted to the centre of the coming actuation (the coils hold m for
// 88 ms while the body turns by up to 1.3 rad at 866 deg/s).
template <class S>
Vec3T<typename Num<S>::Rate> Bdot<S>::cross_rate_bdot(const Vec3T<Field>& b, const Vec3T<Field>& b_prev) const {
  const auto mul = [](Field u, Field v) { return N::template mul<Field>(u, v); };
  const Vec3T<Field> c{mul(b.y, b_prev.z) - mul(b.z, b_prev.y), mul(b.z, b_prev.x) - mul(b.x, b_prev.z),
                       mul(b.x, b_prev.y) - mul(b.y, b_prev.x)};
  const Field b2 = mul(b.x, b.x) + mul(b.y, b.y) + mul(b.z, b.z);
  // 1/|b|² [1/uT²] once (Coef: Q24 on ADCS1, relative resolution 2e-4 at 60 uT), then c_n
  const Coef inv_b2 = N::template div<Coef>(N::template from<Field>(1.0), b2);
  Vec3T<Field> cn{};
  for (int i = 0; i < 3; ++i) {
    cn[i] = N::template mul<Field>(c[i], inv_b2);
  }
  const auto cross_cn = [&](const Vec3T<Field>& v) {
    return Vec3T<Field>{mul(cn.y, v.z) - mul(cn.z, v.y), mul(cn.z, v.x) - mul(cn.x, v.z),
                        mul(cn.x, v.y) - mul(cn.y, v.x)};
  };
  // Predict the field to the centre of the coming actuation (sample ≈ t_k, coils on for
  // 88 ms from t_k): b(t_k + T_s/2) ≈ b_k + (T_s/2) Ḃ(t_k) = b_k − e/2 with e = c_n × b_k.
  const Vec3T<Field> e0 = cross_cn(b);
  Vec3T<Field> b_mid{};
  for (int i = 0; i < 3; ++i) {
    b_mid[i] = b[i] - N::template mul<Field>(e0[i], N::template from<Coef>(0.5));
  }
  const Vec3T<Field> e = cross_cn(b_mid);
  Vec3T<Rate> d{};
  for (int i = 0; i < 3; ++i) {
    d[i] = -N::template mul<Rate>(inv_ts_, e[i]);
  }
  return d;
}

template <class S>
bool Bdot<S>::update_fast(const Vec3T<Field>& x) {
  static constexpr Sq kZero = N::template from<Sq>(0.0);
  if (!have_prev_ || !N::sq_less(kZero, N::template from<Sq>(1.0), cfg_.fast_enter_step2)) {
    return false;  // no previous sample, or the branch is off (enter == 0)
  }
  const Sq step2 = N::norm2(x - x_prev_);
  N::ema(lp_step2_, step2, cfg_.fast_shift);
  const Sq b2 = N::norm2(x);
  // Entry needs kFastRun large steps in a row: a glitch makes at most two (in and out), and
  // the outlier window handles it; 3 deg noise exceeds 0.15 rad with p ≈ 1.6 % per sample.
  constexpr std::uint8_t kFastRun = 4;
  const bool big = !N::sq_less(step2, cfg_.fast_enter_step2, b2);
  big_run_ = big ? static_cast<std::uint8_t>(big_run_ < kFastRun ? big_run_ + 1 : kFastRun) : 0;
  if (!fast_ && big_run_ >= kFastRun) {
    fast_ = true;
    lp_step2_ = step2;
    ++faults_.fast_entries;
  } else if (fast_ && N::sq_less(lp_step2_, cfg_.fast_leave_step2, b2)) {
    fast_ = false;
    svf_.reset();  // stale state: re-seed the normal path on its next sample
    outlier_.reset();
  }
  return fast_;
}

template <class S>
SampleVerdict Bdot<S>::check(const MagSample<S>& s, TimeUs t) {
  if (!s.valid) {
    ++faults_.missing;
    return SampleVerdict::kMissing;
  }
  for (int i = 0; i < 3; ++i) {
    if (!N::finite(s.b_B_uT[i]) || N::abs(s.b_B_uT[i]) > cfg_.b_abs_max_uT) {
      ++faults_.invalid;
      return SampleVerdict::kInvalid;
    }
  }
  static constexpr Sq kOneSq = N::template from<Sq>(1.0);
  if (N::sq_less(N::norm2(s.b_B_uT), kOneSq, b2_norm_min_)) {
    ++faults_.invalid;
    return SampleVerdict::kInvalid;
  }
  if (have_accepted_ && t <= t_accepted_) {
    ++faults_.out_of_order;
    return SampleVerdict::kOutOfOrder;
  }
  // Stuck: the run counts identical valid samples, including the rejected ones.
  same_run_ = (same_run_ > 0 && s.b_B_uT == last_raw_) ? static_cast<std::uint16_t>(same_run_ + 1) : 1;
  last_raw_ = s.b_B_uT;
  if (cfg_.stuck_samples > 0 && same_run_ >= cfg_.stuck_samples) {
    same_run_ = cfg_.stuck_samples;  // saturate the run
    ++faults_.stuck;
    return SampleVerdict::kStuck;
  }
  return SampleVerdict::kAccepted;
}

template <class S>
BdotOutput<S> Bdot<S>::reject(SampleVerdict v, TimeUs t) {
  BdotOutput<S> out{};
  out.verdict = v;
  if (bad_run_ < 0xFFFF) {
    ++bad_run_;
  }
  if (bad_run_ > cfg_.hold_steps) {
    m_last_ = {};
  }
  out.m_B = {m_last_, t, false};
  out.b_dot_B = {svf_.output(), t, false};
  out.detumbled = {det_.done(), t, false};
  return out;
}

template <class S>
Vec3T<typename Num<S>::Dipole> Bdot<S>::law(const Vec3T<Rate>& b_dot, const Vec3T<Field>& b, Gain& g,
                                             std::uint8_t& sat) const {
  g = cfg_.schedule == GainSchedule::kConstant ? cfg_.cd : N::gain_over_b2(cfg_.k_sched, N::norm2(b), b2_floor_);
  Vec3T<Dipole> m{};
  sat = 0;
  for (int i = 0; i < 3; ++i) {
    Dipole mi = -N::template mul<Dipole>(g, b_dot[i]);
    if (cfg_.pm_term == PmTerm::kCompensate) {
      mi = mi - cfg_.m_pm_B[i];
    }
    const Dipole lim = cfg_.m_max_B[i];
    if (mi > lim) {
      mi = lim;
      sat |= static_cast<std::uint8_t>(1U << i);
    } else if (mi < -lim) {
      mi = -lim;
      sat |= static_cast<std::uint8_t>(1U << i);
    }
    m[i] = mi;
  }
  return m;
}

template <class S>
BdotOutput<S> Bdot<S>::step(const MagSample<S>& s, TimeUs t) {
  if (!configured_) {
    BdotOutput<S> out{};
    out.m_B.t_us = t;
    return out;
  }
  const SampleVerdict v = check(s, t);
  if (v != SampleVerdict::kAccepted) {
    return reject(v, t);
  }
  bad_run_ = 0;
  if (have_accepted_ && t - t_accepted_ > cfg_.gap_us) {
    ++faults_.gaps;
    svf_.reset();
    outlier_.reset();
    have_prev_ = false;
  }
  have_accepted_ = true;
  t_accepted_ = t;

  BdotOutput<S> out{};
  if (update_fast(s.b_B_uT)) {
    const Vec3T<Rate> d = cross_rate_bdot(s.b_B_uT, x_prev_);
    x_prev_ = s.b_B_uT;
    const bool done = det_.update(d, s.b_B_uT);
    m_last_ = law(d, s.b_B_uT, out.gain, out.saturated_axes);
    out.verdict = SampleVerdict::kAccepted;
    out.fast_tumble = true;
    out.m_B = {m_last_, t, true};
    out.b_dot_B = {d, t, true};
    out.detumbled = {done, t, true};
    return out;
  }
  x_prev_ = s.b_B_uT;
  have_prev_ = true;
  const typename OutlierFilter<S>::Result r = outlier_.apply(s.b_B_uT);
  for (int i = 0; i < 3; ++i) {
    faults_.outliers += (r.replaced >> i) & 1U;
    faults_.reseeds += (r.reseeded >> i) & 1U;
  }
  const bool seeding = !svf_.primed();
  const Vec3T<Rate> b_dot = svf_.step(r.x);
  if (seeding) {
    m_last_ = {};
    out.verdict = SampleVerdict::kSeeded;
    out.m_B = {m_last_, t, false};
    out.b_dot_B = {b_dot, t, false};
    out.detumbled = {det_.done(), t, false};
    return out;
  }
  const bool done = det_.update(b_dot, r.x);
  m_last_ = law(b_dot, r.x, out.gain, out.saturated_axes);
  out.verdict = r.replaced != 0 ? SampleVerdict::kReplaced : SampleVerdict::kAccepted;
  out.m_B = {m_last_, t, true};
  out.b_dot_B = {b_dot, t, true};
  out.detumbled = {done, t, true};
  return out;
}

}  // namespace adcs::control::bdot

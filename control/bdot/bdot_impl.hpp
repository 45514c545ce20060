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
  const bool ok_fast = c.fast_leave_q10 <= c.fast_enter_q10 && c.fast_enter_q10 <= 1024;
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
  lp_step2_ = 0;
  big_run_ = 0;
}

// Ḃ at t_k of a field turning between two samples: for a rotation ω over T_s,
// (b_k × b_{k−1})/|b|² = sin θ · ω̂⊥ ≈ ω⊥ T_s, so Ḃ(t_k) = −ω⊥ × b_k = −(c_n × b_k)/T_s with
// c_n = (b_k × b_{k−1})/|b_k|². Unlike the difference (b_k − b_{k−1})/T_s (the chord, i.e.
// Ḃ at t_k − T_s/2) it has no half-sample lag, and its direction stays right up to θ = π
// (|ω⊥| < π/T_s = 1800 deg/s at 10 Hz, the aliasing limit). The result is Ḃ predicted to the
// centre of the coming actuation, b(t_k + T_s/2) ≈ b_k − (c_n × b_k)/2 (the coils hold m for
// 88 ms while the body turns by up to 1.3 rad at 866 deg/s).
// 32-bit integers, same for float and fixed point: fields in 1/4 uT (|b_i| <= 8192, products
// < 2^27), c_n in Q14 via one division 2^30/|b|² (|b|² >= (5 uT)², so the quotient < 2^22).
template <class S>
Vec3T<typename Num<S>::Rate> Bdot<S>::cross_rate_bdot(const Vec3T<Field>& b_f, const Vec3T<Field>& bp_f) const {
  std::int32_t b[3];
  std::int32_t p[3];
  for (int i = 0; i < 3; ++i) {
    b[i] = N::to_q4(b_f[i]) >> 2;
    p[i] = N::to_q4(bp_f[i]) >> 2;
  }
  const std::int32_t b2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  if (b2 < 400) {
    return Vec3T<Rate>{};  // below 5 uT (rejected by check() already): no direction
  }
  const std::int32_t inv = (std::int32_t{1} << 30) / b2;
  const std::int32_t c[3] = {b[1] * p[2] - b[2] * p[1], b[2] * p[0] - b[0] * p[2], b[0] * p[1] - b[1] * p[0]};
  std::int32_t cn[3];
  for (int i = 0; i < 3; ++i) {
    cn[i] = static_cast<std::int32_t>((static_cast<std::int64_t>(c[i]) * inv) >> 16);  // Q14, |cn| <= 2^14
  }
  const auto cross_cn = [&cn](const std::int32_t v[3], std::int32_t out[3]) {
    out[0] = (cn[1] * v[2] - cn[2] * v[1]) >> 14;
    out[1] = (cn[2] * v[0] - cn[0] * v[2]) >> 14;
    out[2] = (cn[0] * v[1] - cn[1] * v[0]) >> 14;
  };
  std::int32_t e[3];
  cross_cn(b, e);
  std::int32_t mid[3];
  for (int i = 0; i < 3; ++i) {
    mid[i] = b[i] - e[i] / 2;
  }
  cross_cn(mid, e);
  Vec3T<Rate> d{};
  for (int i = 0; i < 3; ++i) {
    d[i] = -N::template mul<Rate>(inv_ts_, N::field_from_q2(e[i]));
  }
  return d;
}

template <class S>
bool Bdot<S>::update_fast(const Vec3T<Field>& x) {
  if (!have_prev_ || cfg_.fast_enter_q10 == 0) {
    return false;  // no previous sample, or the branch is off
  }
  // 1/16 uT integers: |x_i| <= 2^15 -> squares and sums < 2^31 / 1024 after the >> 10 below
  std::int32_t step2 = 0;
  std::int32_t b2 = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int32_t xi = N::to_q4(x[i]) >> 2;  // 1/4 uT: |xi| <= 8192, xi² <= 2^26
    const std::int32_t di = xi - (N::to_q4(x_prev_[i]) >> 2);
    step2 += di * di > (1 << 26) ? (1 << 26) : di * di;
    b2 += xi * xi;
  }
  lp_step2_ += (step2 - lp_step2_) / 8;
  // Entry needs kFastRun large steps in a row: a glitch makes at most two (in and out), and
  // the outlier window handles it; 3 deg noise exceeds 0.15 rad with p ≈ 1.6 % per sample.
  constexpr std::uint8_t kFastRun = 4;
  const std::int32_t b2_10 = b2 >> 10;  // |b|²/1024 in (1/4 uT)²: thresholds are rad²·1024
  const bool big = step2 >= static_cast<std::int32_t>(cfg_.fast_enter_q10) * b2_10;
  big_run_ = big ? static_cast<std::uint8_t>(big_run_ < kFastRun ? big_run_ + 1 : kFastRun) : 0;
  if (!fast_ && big_run_ >= kFastRun) {
    fast_ = true;
    lp_step2_ = step2;
    ++faults_.fast_entries;
  } else if (fast_ && lp_step2_ < static_cast<std::int32_t>(cfg_.fast_leave_q10) * b2_10) {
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
  b2_ = N::norm2(s.b_B_uT);
  if (N::sq_less(b2_, kOneSq, b2_norm_min_)) {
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
Vec3T<typename Num<S>::Dipole> Bdot<S>::law(const Vec3T<Rate>& b_dot, Gain& g, std::uint8_t& sat) const {
  // |b|² of this sample is b2_ (computed once in check())
  g = cfg_.schedule == GainSchedule::kConstant ? cfg_.cd : N::gain_over_b2(cfg_.k_sched, b2_, b2_floor_);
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
    const bool done = det_.update(d, b2_);
    m_last_ = law(d, out.gain, out.saturated_axes);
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
  const bool done = det_.update(b_dot, b2_);
  m_last_ = law(b_dot, out.gain, out.saturated_axes);
  out.verdict = r.replaced != 0 ? SampleVerdict::kReplaced : SampleVerdict::kAccepted;
  out.m_B = {m_last_, t, true};
  out.b_dot_B = {b_dot, t, true};
  out.detumbled = {done, t, true};
  return out;
}

}  // namespace adcs::control::bdot

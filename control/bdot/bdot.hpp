// B-dot detumble controller (seed 001 ch. 7), pure flight logic, one implementation for
// float (ADCS2) and Q fixed point (ADCS1): see num.hpp for the formats.
//
//   sample check (missing / NaN / range / stuck / time order / gap)
//   -> outlier replacement (moving-window median, §7.3)
//   -> state-variable filter Ḃ_B (Eq. 7.13–7.14)
//   -> gain (constant C_d, or Avanzini–Giulietti k/|B|²)
//   -> m_B = −gain · Ḃ_B (+ −m_pm_B if the magnet is compensated), per-axis clip to ±m_max
//
// Eq. 7.2 reads m_ctrl = −C_d Ḃ + m_pm. Its Lyapunov proof (Eq. 7.10–7.11) holds only if
// m_ctrl is the TOTAL dipole of the spacecraft, i.e. the coils command −C_d Ḃ and m_pm is the
// physical magnet, kept on purpose as a compass (§7.1, Fig. 7.5 graph 3). PmTerm::kNone is
// that reading (seed default); PmTerm::kCompensate makes the coils cancel the magnet so the
// total dipole is −C_d Ḃ. tests/unit/bdot/bdot_law_test.cpp checks both numerically, and that
// adding +m_pm to the coil command (the literal alternative) breaks the energy decrease.
#pragma once
#include <cstdint>

#include "common/core/stamped.hpp"
#include "common/core/status.hpp"
#include "control/bdot/detumble_detector.hpp"
#include "control/bdot/num.hpp"
#include "control/bdot/outlier.hpp"
#include "control/bdot/svf.hpp"
#include "control/bdot/vec3.hpp"

namespace adcs::control::bdot {

enum class GainSchedule : std::uint8_t {
  kConstant,   //!< m = −C_d Ḃ (seed §7.3, C_d = 6000 A m² s/T)
  kInverseB2,  //!< m = −(k/|B|²) Ḃ, k = 2n(1 + sin ξ_m) J_min (Avanzini & Giulietti 2012)
};

enum class PmTerm : std::uint8_t {
  kNone,        //!< coils −gain·Ḃ; the magnet acts as designed (Eq. 7.2 = total dipole)
  kCompensate,  //!< coils −gain·Ḃ − m_pm_B: total dipole −gain·Ḃ, no compass torque
};

/// Magnetometer sample as delivered by the driver: calibrated field in the body frame.
template <class S>
struct MagSample {
  Vec3T<typename Num<S>::Field> b_B_uT{};  //!< [uT] field in SBRF
  bool valid = false;                      //!< false: the driver has no sample this period
};

template <class S>
struct BdotConfig {
  using N = Num<S>;
  using Field = typename N::Field;
  using Dipole = typename N::Dipole;
  using Gain = typename N::Gain;
  using Real = typename N::Real;
  using Sq = typename N::Sq;

  Real ts_s{};                          //!< [s] sample period T_s
  Real wc_rad_s{};                      //!< [rad/s] SVF cutoff w_c
  bool svf_unit_dc = false;             //!< false: seed numerator w_c; true: (1 − a)/T_s
  GainSchedule schedule = GainSchedule::kConstant;
  Gain cd{};                            //!< [A m²/(uT/s)] constant gain (C_d·1e-6)
  Gain k_sched{};                       //!< [A m² uT/s] k·1e6 for kInverseB2 (k [kg m²/s]); < 16
  Field b_floor_uT{};                   //!< [uT] |B| floor of the schedule (bounds the gain)
  Vec3T<Dipole> m_max_B{};              //!< [A m²] per-axis dipole limit (coil capability)
  Vec3T<Dipole> m_pm_B{};               //!< [A m²] permanent magnet dipole in SBRF
  PmTerm pm_term = PmTerm::kNone;
  Field b_abs_max_uT{};                 //!< [uT] per-axis plausibility limit
  Field b_norm_min_uT{};                //!< [uT] smallest plausible |B|
  std::uint16_t stuck_samples = 10;     //!< identical samples in a row => stuck (0: off)
  std::uint32_t gap_us = 150000;        //!< [us] larger spacing re-seeds the filter
  std::uint16_t hold_steps = 2;         //!< rejected samples: hold last dipole, then zero
  std::uint8_t outlier_window = 5;      //!< [samples] median window, 3..kMaxWindow
  Field outlier_threshold_uT{};         //!< [uT] |x − median| above => outlier (<= 0: off)
  DetectorConfig<S> done{};             //!< detumble-done detection
  // Fast-tumble branch (docs/BDOT.md "Fast tumbles and the 10 Hz limit"): when the
  // per-sample field rotation |Δb|²/|b|² exceeds fast_enter four samples in a row the
  // outlier window and the SVF are bypassed (their lag turns damping into spin-up above
  // ~150 deg/s) and Ḃ(t_k) comes from the field's rotation between two samples (cross product,
  // no half-sample lag); when its EMA (1/8) is below fast_leave the normal path resumes.
  // Integer test on the field in 1/16 uT, identical for float and fixed point.
  std::uint16_t fast_enter_q10 = 0;     //!< [rad²·1024] per sample; 0: branch off (seed preset)
  std::uint16_t fast_leave_q10 = 0;     //!< [rad²·1024] per sample, <= fast_enter_q10

  /// Seed 001 §7.3: C_d = 6000, w_c = 0.7 rad/s, T_s = 0.1 s, no magnet compensation.
  static constexpr BdotConfig seed();
  /// Project design (docs/BDOT.md): Avanzini–Giulietti gain, unit-DC-gain SVF.
  static constexpr BdotConfig designed();
};

enum class SampleVerdict : std::uint8_t {
  kAccepted,    //!< used as measured
  kReplaced,    //!< used, one or more axes replaced by the window median
  kSeeded,      //!< first sample after (re)start or gap: filter seeded, no derivative yet
  kMissing,     //!< driver had no sample
  kInvalid,     //!< NaN/Inf, outside ±b_abs_max, or |B| below b_norm_min
  kStuck,       //!< identical to the previous stuck_samples − 1 samples
  kOutOfOrder,  //!< time not after the last accepted sample
  kNotConfigured,
};

struct BdotFaults {
  std::uint32_t missing = 0;
  std::uint32_t invalid = 0;
  std::uint32_t stuck = 0;
  std::uint32_t out_of_order = 0;
  std::uint32_t gaps = 0;      //!< filter re-seeded because samples were too far apart
  std::uint32_t outliers = 0;  //!< axis-samples replaced by the median
  std::uint32_t reseeds = 0;   //!< persistent steps accepted (outlier window re-seeded)
  std::uint32_t fast_entries = 0;  //!< entries into the fast-tumble branch
};

template <class S>
struct BdotOutput {
  using N = Num<S>;
  Stamped<Vec3T<typename N::Dipole>> m_B;  //!< [A m²] coil dipole command; always within
                                           //!< ±m_max. valid=false: held or zero (safe to apply)
  Stamped<Vec3T<typename N::Rate>> b_dot_B;  //!< [uT/s] filtered field derivative
  Stamped<bool> detumbled;                   //!< detumble-done flag (hysteresis)
  typename N::Gain gain{};                   //!< [A m²/(uT/s)] gain applied this step
  SampleVerdict verdict = SampleVerdict::kNotConfigured;
  std::uint8_t saturated_axes = 0;           //!< bit i: axis i clipped to ±m_max
  bool fast_tumble = false;                  //!< the fast-tumble branch produced m_B
};

template <class S>
class Bdot {
 public:
  using N = Num<S>;
  using Field = typename N::Field;
  using Rate = typename N::Rate;
  using Dipole = typename N::Dipole;
  using Gain = typename N::Gain;
  using Coef = typename N::Coef;
  using Real = typename N::Real;
  using Sq = typename N::Sq;

  /// Validates and applies a configuration, resets the filters. On error the controller
  /// is unconfigured and step() commands zero.
  [[nodiscard]] Status configure(const BdotConfig<S>& cfg);
  /// Forget history (filters, windows, detector); keeps configuration and fault counters.
  void reset();
  /// One control period: magnetometer sample b_B taken at time t.
  BdotOutput<S> step(const MagSample<S>& b_B, TimeUs t);

  const BdotFaults& faults() const { return faults_; }
  const BdotConfig<S>& config() const { return cfg_; }
  Coef svf_pole() const { return a_; }   //!< e^{−w_c T_s}
  Real svf_gain() const { return b_; }   //!< numerator coefficient [1/s]
  const DetumbleDetector<S>& detector() const { return det_; }

 private:
  SampleVerdict check(const MagSample<S>& s, TimeUs t);
  BdotOutput<S> reject(SampleVerdict v, TimeUs t);
  Vec3T<Dipole> law(const Vec3T<Rate>& b_dot, Gain& g, std::uint8_t& sat) const;
  bool update_fast(const Vec3T<Field>& x);
  Vec3T<Rate> cross_rate_bdot(const Vec3T<Field>& b, const Vec3T<Field>& b_prev) const;

  BdotConfig<S> cfg_{};
  bool configured_ = false;
  Coef a_{};
  Real b_{};
  Sq b2_floor_{};
  Sq b2_norm_min_{};
  Svf<S> svf_{};
  OutlierFilter<S> outlier_{};
  DetumbleDetector<S> det_{};
  BdotFaults faults_{};
  Vec3T<Field> last_raw_{};
  std::uint16_t same_run_ = 0;
  bool have_accepted_ = false;
  TimeUs t_accepted_ = 0;
  std::uint16_t bad_run_ = 0;
  Vec3T<Dipole> m_last_{};
  Real inv_ts_{};            // [1/s]
  Vec3T<Field> x_prev_{};    // last accepted raw sample (fast branch)
  bool have_prev_ = false;
  bool fast_ = false;
  std::int32_t lp_step2_ = 0;  // EMA of |Δb|² [(1/16 uT)²]
  Sq b2_{};                  // |b|² of the sample being processed [uT²]
  std::uint8_t big_run_ = 0; // consecutive samples above the entry step
};

// ---- configuration presets (constexpr: double only at compile time) ----

template <class S>
constexpr BdotConfig<S> BdotConfig<S>::seed() {
  BdotConfig c{};
  c.ts_s = N::template from<Real>(0.1);      // §7.3: magnetometer at 10 Hz
  c.wc_rad_s = N::template from<Real>(0.7);  // §7.3
  c.svf_unit_dc = false;
  c.schedule = GainSchedule::kConstant;
  c.cd = N::template from<Gain>(6000.0e-6);  // §7.3: C_d = 6000 A m² s/T
  c.k_sched = N::template from<Gain>(0.0);
  c.b_floor_uT = N::template from<Field>(10.0);
  // One air-core coil per axis at 85 °C: 250 · 0.075² m² · 15.78 mA (Table 3.8).
  const Dipole mmax = N::template from<Dipole>(250.0 * 0.075 * 0.075 * 0.01578);
  c.m_max_B = {mmax, mmax, mmax};
  // Table 3.6: 0.003 A m²; §7.1: placed opposite to the z axis.
  c.m_pm_B = {N::template from<Dipole>(0.0), N::template from<Dipole>(0.0), N::template from<Dipole>(-0.003)};
  c.pm_term = PmTerm::kNone;
  c.b_abs_max_uT = N::template from<Field>(200.0);  // HMC6343 range ±2 G (§3.1.3)
  c.b_norm_min_uT = N::template from<Field>(5.0);   // LEO field >= 18 uT at 630 km (§4.5)
  c.outlier_threshold_uT = N::template from<Field>(10.0);
  // detumble-done on |LP(Ḃ)|/|B| (an estimate of |ω⊥|, the rate perpendicular to B): enter
  // below 0.2 deg/s, leave above 0.5 deg/s (>= the per-axis 0.3 of Table 7.1 on two axes)
  c.done.enter_rate2 = N::template from<Sq>((0.20 * 0.017453292519943295) * (0.20 * 0.017453292519943295));
  c.done.leave_rate2 = N::template from<Sq>((0.50 * 0.017453292519943295) * (0.50 * 0.017453292519943295));
  c.done.raw_max_rate2 = N::template from<Sq>((20.0 * 0.017453292519943295) * (20.0 * 0.017453292519943295));
  c.fast_enter_q10 = 0;  // the seed has no fast-tumble branch
  c.fast_leave_q10 = 0;
  return c;
}

template <class S>
constexpr BdotConfig<S> BdotConfig<S>::designed() {
  BdotConfig c = seed();
  c.svf_unit_dc = true;
  c.schedule = GainSchedule::kInverseB2;
  // k = 2 n (1 + sin ξ_m) J_min: n = sqrt(μ/a³) at a = 7001 km (630 km, §4), ξ_m ≈ i = 98°,
  // J_min = 0.0017 kg m² (Table B.2). k = 7.29e-6 kg m²/s; stored ·1e6 (field in uT).
  constexpr double kN = 1.0777e-3;  // [rad/s]
  constexpr double kSinXi = 0.99027;  // sin 98°
  c.k_sched = N::template from<Gain>(2.0 * kN * (1.0 + kSinXi) * 0.0017 * 1.0e6);
  // The magnetometer noise (3 deg 1σ, §4.6.1) alone gives 2σ² = 0.0055 rad² per sample; the
  // thresholds sit above it: enter at 0.15² (true rotation 0.13 rad = 75 deg/s at 10 Hz), leave
  // at 0.12² (0.094 rad = 54 deg/s), where the SVF lag (atan(ω/w_c) ≈ 57°) still damps.
  c.fast_enter_q10 = 23;  // 0.15² · 1024
  c.fast_leave_q10 = 15;  // 0.12² · 1024
  return c;
}

}  // namespace adcs::control::bdot

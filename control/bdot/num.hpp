// Numeric policy of the B-dot chain: one implementation, two scalar families.
//
//  * S = float (ADCS2, Cortex-M4F): every quantity is a float.
//  * S = QB = fixed::Q<16> (ADCS1, Cortex-M0): each quantity has its own Q format, chosen
//    for its range (docs/BDOT.md "Fixed-point formats"):
//      Field  [uT]              Q16.16  range ±32768 uT,   step 1.5e-5 uT (0.015 nT)
//      Rate   [uT/s]            Q16.16  range ±32768 uT/s, step 1.5e-5 uT/s
//      Dipole [A m^2]           Q8.24   range ±128 A m^2,  step 6.0e-8 A m^2
//      Gain   [A m^2/(uT/s)]    Q8.24   (seed C_d = 6000 A m^2 s/T = 0.006 A m^2 s/uT)
//      Coef   [-], [1/K], [1/m^2] Q8.24 (filter pole e^{-w_c T_s}, copper alpha, 1/(n_w A))
//      Real   [1/s], [V], [ohm], [degC], [counts]  Q16.16
//      Sq     [uT^2], [(uT/s)^2], [rad^2/s^2]  int64 holding Q32 (products of two Q16 raws)
//
// All run-time arithmetic on the fixed family is integer (32x32->64 multiply, shifts, one
// 32-bit unsigned division in gain_over_b2()); double appears only in constexpr from().
#pragma once
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "common/fixed/q_format.hpp"
#include "control/bdot/vec3.hpp"

namespace adcs::control::bdot {

using QB = fixed::Q<16>;  //!< base scalar of the ADCS1 instantiation

/// Squared norms in the fixed family: raw value in Q32.
struct Sq32 {
  std::int64_t raw = 0;
};

template <class S>
struct Num;

template <>
struct Num<float> {
  using Field = float;
  using Rate = float;
  using Dipole = float;
  using Gain = float;
  using Coef = float;
  using Real = float;
  using Sq = float;

  template <class T>
  static constexpr T from(double v) { return static_cast<T>(v); }
  /// a·b converted to R.
  template <class R>
  static constexpr R mul(float a, float b) { return a * b; }
  static constexpr bool finite(float v) { return v == v && (v - v) == 0.0f; }
  static constexpr float abs(float v) { return v < 0.0f ? -v : v; }
  static constexpr Sq norm2(const Vec3T<float>& v) { return v.x * v.x + v.y * v.y + v.z * v.z; }
  /// k / max(b2, b2_min): gain of the |B|^-2 schedule.
  static constexpr Gain gain_over_b2(Gain k, Sq b2, Sq b2_min) { return k / (b2 > b2_min ? b2 : b2_min); }
  /// First-order low-pass y += (x − y)·2^-shift.
  static constexpr void ema(Sq& y, Sq x, int shift) {
    y += (x - y) * (1.0f / static_cast<float>(std::uint32_t{1} << shift));
  }
  /// a < t2·b.
  static constexpr bool sq_less(Sq a, Sq t2, Sq b) { return a < t2 * b; }
  /// Field [uT] as an integer in 1/16 uT (the HMC6343 LSB is 1/10 uT), clamped to ±2^15.
  static constexpr std::int32_t to_q4(float v) {
    const float s = v * 16.0f;
    return s > 32768.0f ? 32768 : (s < -32768.0f ? -32768 : static_cast<std::int32_t>(s >= 0.0f ? s + 0.5f : s - 0.5f));
  }
  /// Integer field in 1/4 uT (|v| < 2^17) back to a Field value [uT].
  static constexpr float field_from_q2(std::int32_t v) { return static_cast<float>(v) * 0.25f; }
  static constexpr std::int32_t round_int(float v) {
    return static_cast<std::int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f);
  }
  /// e^{-x} for x >= 0 (configuration time only).
  static Coef exp_neg(Real x) { return std::exp(-x); }
  /// a / b converted to R (configuration time only; b != 0).
  template <class R>
  static constexpr R div(float a, float b) { return a / b; }
};

template <>
struct Num<QB> {
  using Field = fixed::Q<16>;
  using Rate = fixed::Q<16>;
  using Dipole = fixed::Q<24>;
  using Gain = fixed::Q<24>;
  using Coef = fixed::Q<24>;
  using Real = fixed::Q<16>;
  using Sq = Sq32;

  template <class T>
  static constexpr T from(double v) {
    if constexpr (std::is_same_v<T, Sq32>) {
      const double s = v * 4294967296.0;
      return Sq32{static_cast<std::int64_t>(s >= 0 ? s + 0.5 : s - 0.5)};
    } else {
      return T::from_double(v);
    }
  }
  /// a·b rounded to nearest and saturated into R's format.
  template <class R, int Fa, int Fb>
  static constexpr R mul(fixed::Q<Fa> a, fixed::Q<Fb> b) {
    const std::int64_t p = std::int64_t{a.raw()} * b.raw();
    bool sat = false;
    const std::int32_t r = fixed::saturate_i64(fixed::round_shift(p, Fa + Fb - R::kFracBits), sat);
    if (sat) {
      fixed::note_saturation();
    }
    return R::from_raw(r);
  }
  static constexpr bool finite(fixed::Q<16>) { return true; }
  template <int F>
  static constexpr fixed::Q<F> abs(fixed::Q<F> v) { return fixed::abs(v); }
  /// Sum of squares of Q16 components, Q32. Components are clamped to |raw| <= 2^30 so the
  /// sum stays below 2^62 (values that large are saturated anyway).
  static constexpr Sq norm2(const Vec3T<fixed::Q<16>>& v) {
    std::int64_t s = 0;
    for (int i = 0; i < 3; ++i) {
      std::int64_t r = v[i].raw();
      constexpr std::int64_t kLim = std::int64_t{1} << 30;
      r = r > kLim ? kLim : (r < -kLim ? -kLim : r);
      s += r * r;
    }
    return Sq32{s};
  }
  /// k / max(b2, b2_min) with one 32-bit unsigned division: numerator k in Q28 (k < 16),
  /// denominator |B|^2 rounded to Q4 [uT^2] (|B| <= 256 uT), result Q24.
  static constexpr Gain gain_over_b2(Gain k, Sq b2, Sq b2_min) {
    const std::int64_t b = b2.raw > b2_min.raw ? b2.raw : b2_min.raw;
    std::int64_t den = fixed::round_shift(b, 28);
    den = den < 1 ? 1 : (den > 0x7FFFFFFF ? 0x7FFFFFFF : den);
    const std::uint32_t num = static_cast<std::uint32_t>(k.raw() < 0 ? 0 : k.raw()) << 4;
    const std::uint32_t d = static_cast<std::uint32_t>(den);
    const std::uint32_t q = num / d;
    const std::uint32_t rem = num - q * d;
    const std::uint32_t rounded = q + (rem >= d - rem ? 1U : 0U);
    return Gain::from_raw(static_cast<std::int32_t>(rounded > 0x7FFFFFFFU ? 0x7FFFFFFFU : rounded));
  }
  static constexpr void ema(Sq& y, Sq x, int shift) { y.raw += fixed::round_shift(x.raw - y.raw, shift); }
  /// EMA of a Q16 value (rate vector components): y += (x − y)·2^-shift, rounded.
  static constexpr void ema(fixed::Q<16>& y, fixed::Q<16> x, int shift) {
    // 32-bit: |x|, |y| < 2^30 (16 384 uT/s) keeps x − y in range; larger rates are clamped
    constexpr std::int32_t kLim = 1 << 30;
    const std::int32_t xr = x.raw() > kLim ? kLim : (x.raw() < -kLim ? -kLim : x.raw());
    const std::int32_t d = xr - y.raw();
    y = fixed::Q<16>::from_raw(y.raw() + ((d + (1 << (shift - 1))) >> shift));
  }
  /// a < t2·b with t2 <= 1 (Q32) and b < 2^50 (Q32): b is reduced to Q12 before the product.
  static constexpr bool sq_less(Sq a, Sq t2, Sq b) {
    const std::int64_t b12 = fixed::round_shift(b.raw, 20);
    return a.raw < fixed::round_shift(t2.raw * b12, 12);
  }
  static constexpr std::int32_t round_int(fixed::Q<16> v) { return v.round_to_int(); }
  /// Integer field in 1/4 uT (|v| < 2^17) back to Q16 uT.
  static constexpr fixed::Q<16> field_from_q2(std::int32_t v) { return fixed::Q<16>::from_raw(v * (1 << 14)); }
  /// Field [uT] as an integer in 1/16 uT, clamped to ±2^15 (Q16 -> Q4, rounded).
  static constexpr std::int32_t to_q4(fixed::Q<16> v) {
    const std::int32_t r = (v.raw() + (1 << 11)) >> 12;  // arithmetic shift (gcc, clang, C++20)
    return r > 32768 ? 32768 : (r < -32768 ? -32768 : r);
  }
  /// e^{-x} for x >= 0, integer only (configuration time; uses 64-bit divisions):
  /// e^{-x} = 2^{-k} · e^{-u}, u = frac(x·log2 e)·ln 2 in [0, ln 2), Taylor to u^12
  /// (truncation < 1e-12), result rounded to Q24 (error <= 2^-25 + 1e-9).
  static constexpr Coef exp_neg(Real x) {
    if (x.raw() <= 0) {
      return Coef::from_raw(Coef::kOne);
    }
    if (x >= Real::from_int(20)) {
      return Coef::from_raw(0);  // e^-20 < 2^-28: below one Q24 step
    }
    constexpr std::int64_t kLog2eQ30 = 1549082005;  // log2(e)·2^30
    constexpr std::int64_t kLn2Q30 = 744261118;     // ln(2)·2^30
    const std::int64_t t = (std::int64_t{x.raw()} * kLog2eQ30) >> 16;  // Q30, < 29·2^30
    const int k = static_cast<int>(t >> 30);
    const std::int64_t f = t - (std::int64_t{k} << 30);  // Q30 in [0, 1)
    const std::int64_t u = (f * kLn2Q30) >> 30;          // Q30 in [0, ln 2)
    std::int64_t term = std::int64_t{1} << 30;
    std::int64_t sum = term;
    for (int n = 1; n <= 12; ++n) {
      term = -((term * u) >> 30) / n;
      sum += term;
    }
    return Coef::from_raw(static_cast<std::int32_t>(fixed::round_shift(sum, 6 + k)));
  }
  /// a / b rounded to nearest and saturated into R (configuration time; b != 0).
  template <class R, int Fa, int Fb>
  static constexpr R div(fixed::Q<Fa> a, fixed::Q<Fb> b) {
    if (b.raw() == 0) {
      fixed::note_saturation();
      return a.raw() >= 0 ? R::max() : R::min();
    }
    const int sh = R::kFracBits + Fb - Fa;  // 0 <= sh <= 30 for the formats used here
    const std::int64_t num = std::int64_t{a.raw()} * (std::int64_t{1} << sh);
    const std::int64_t den = b.raw();
    const bool neg = (num < 0) != (den < 0);
    const std::int64_t an = num < 0 ? -num : num;
    const std::int64_t ad = den < 0 ? -den : den;
    // cppcheck-suppress zerodivcond ; b.raw() == 0 returned above, so ad >= 1
    const std::int64_t q = (an + ad / 2) / ad;
    bool sat = false;
    const std::int32_t r = fixed::saturate_i64(neg ? -q : q, sat);
    if (sat) {
      fixed::note_saturation();
    }
    return R::from_raw(r);
  }
};

}  // namespace adcs::control::bdot

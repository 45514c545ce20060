// Saturating signed fixed-point numbers for ADCS1 (Cortex-M0, no FPU, no float library).
//
// Q<F> stores value · 2^F in an int32_t: resolution 2^-F, range [−2^(31−F), 2^(31−F) − 2^-F].
// Examples used on ADCS1 (docs/CONVENTIONS.md "Fixed point"):
//   Q<16>  range ±32768,      resolution 1.5e-5   — general gains, unit vectors
//   Q<24>  range ±128,        resolution 6.0e-8   — filter coefficients
// Every operation saturates to the range instead of wrapping, and counts saturations in a
// global counter that telemetry reports. Intermediate products use int64 (integer helpers
// such as __aeabi_lmul are allowed on ADCS1; float helpers are not).
//
// Rounding: multiplication and division round to nearest (ties away from zero).
// Conversions from double are constexpr only and meant for compile-time constants:
// at run time on ADCS1 they would pull in a float routine, which fails the image link check.
#pragma once
#include <cstdint>
#include <limits>

namespace adcs::fixed {

/// Number of saturations since boot (all Q types).
std::uint32_t saturation_count();
void note_saturation();

constexpr std::int32_t saturate_i64(std::int64_t v, bool& saturated) {
  if (v > std::numeric_limits<std::int32_t>::max()) {
    saturated = true;
    return std::numeric_limits<std::int32_t>::max();
  }
  if (v < std::numeric_limits<std::int32_t>::min()) {
    saturated = true;
    return std::numeric_limits<std::int32_t>::min();
  }
  return static_cast<std::int32_t>(v);
}

/// Round-to-nearest arithmetic right shift (ties away from zero).
constexpr std::int64_t round_shift(std::int64_t v, int shift) {
  if (shift <= 0) {
    return v;
  }
  const std::int64_t half = std::int64_t{1} << (shift - 1);
  return v >= 0 ? (v + half) >> shift : -((-v + half) >> shift);
}

template <int F>
class Q {
  static_assert(F >= 0 && F <= 30, "Q<F>: F in 0..30");

 public:
  static constexpr int kFracBits = F;
  static constexpr std::int32_t kOne = std::int32_t{1} << F;

  constexpr Q() = default;

  static constexpr Q from_raw(std::int32_t raw) { return Q(raw); }
  static constexpr Q from_int(std::int32_t v) { return Q(sat(std::int64_t{v} * (std::int64_t{1} << F))); }
  /// num/den rounded to nearest; den == 0 saturates toward the sign of num (and counts).
  static constexpr Q from_ratio(std::int64_t num, std::int64_t den) {
    return Q(sat(div_round(num * (std::int64_t{1} << F), den)));
  }
  /// Compile-time constants only (see header comment).
  static constexpr Q from_double(double v) {
    const double scaled = v * static_cast<double>(kOne);
    return Q(sat(static_cast<std::int64_t>(scaled >= 0 ? scaled + 0.5 : scaled - 0.5)));
  }
  static constexpr Q max() { return Q(std::numeric_limits<std::int32_t>::max()); }
  static constexpr Q min() { return Q(std::numeric_limits<std::int32_t>::min()); }

  constexpr std::int32_t raw() const { return raw_; }
  /// Integer part, rounded to nearest.
  constexpr std::int32_t round_to_int() const { return static_cast<std::int32_t>(round_shift(raw_, F)); }
  /// Host-side inspection (tests, telemetry decoding). Not for ADCS1 run-time code.
  constexpr double to_double() const { return static_cast<double>(raw_) / static_cast<double>(kOne); }

  /// Change of format with rounding and saturation.
  template <int G>
  constexpr Q<G> as() const {
    if constexpr (G >= F) {
      return Q<G>::from_raw(sat(std::int64_t{raw_} * (std::int64_t{1} << (G - F))));
    } else {
      return Q<G>::from_raw(sat(round_shift(raw_, F - G)));
    }
  }

  friend constexpr Q operator+(Q a, Q b) { return Q(sat(std::int64_t{a.raw_} + b.raw_)); }
  friend constexpr Q operator-(Q a, Q b) { return Q(sat(std::int64_t{a.raw_} - b.raw_)); }
  friend constexpr Q operator-(Q a) { return Q(sat(-std::int64_t{a.raw_})); }
  friend constexpr Q operator*(Q a, Q b) {
    return Q(sat(round_shift(std::int64_t{a.raw_} * b.raw_, F)));
  }
  /// Division; b == 0 saturates toward the sign of a (and counts).
  friend constexpr Q operator/(Q a, Q b) {
    if (b.raw_ == 0) {
      return a.raw_ >= 0 ? saturated(max()) : saturated(min());
    }
    return Q(sat(div_round(std::int64_t{a.raw_} * kOne, b.raw_)));
  }
  /// Multiply by an integer.
  friend constexpr Q operator*(Q a, std::int32_t k) { return Q(sat(std::int64_t{a.raw_} * k)); }

  constexpr Q& operator+=(Q b) { return *this = *this + b; }
  constexpr Q& operator-=(Q b) { return *this = *this - b; }
  constexpr Q& operator*=(Q b) { return *this = *this * b; }

  friend constexpr bool operator==(Q a, Q b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Q a, Q b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Q a, Q b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator>(Q a, Q b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator<=(Q a, Q b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>=(Q a, Q b) { return a.raw_ >= b.raw_; }

 private:
  constexpr explicit Q(std::int32_t raw) : raw_(raw) {}

  static constexpr std::int32_t sat(std::int64_t v) {
    bool s = false;
    const std::int32_t r = saturate_i64(v, s);
    if (s && !is_constant_evaluated_()) {
      note_saturation();
    }
    return r;
  }
  static constexpr Q saturated(Q v) {
    if (!is_constant_evaluated_()) {
      note_saturation();
    }
    return v;
  }
  static constexpr std::int64_t div_round(std::int64_t num, std::int64_t den) {
    const bool neg = (num < 0) != (den < 0);
    const std::int64_t an = num < 0 ? -num : num;
    const std::int64_t ad = den < 0 ? -den : den;
    if (ad == 0) {  // x/0 saturates toward the sign of x (sat() counts it)
      return num < 0 ? std::numeric_limits<std::int64_t>::min() : std::numeric_limits<std::int64_t>::max();
    }
    const std::int64_t q = (an + ad / 2) / ad;
    return neg ? -q : q;
  }
  static constexpr bool is_constant_evaluated_() { return __builtin_is_constant_evaluated(); }

  std::int32_t raw_ = 0;
};

template <int F>
constexpr Q<F> abs(Q<F> a) { return a.raw() < 0 ? -a : a; }

/// Integer square root of a non-negative 64-bit value (floor), bounded loop of 32 steps.
constexpr std::uint32_t isqrt64(std::uint64_t v) {
  std::uint64_t res = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  for (int i = 0; i < 32; ++i) {
    if (bit == 0) {
      break;
    }
    if (bit <= v) {
      break;
    }
    bit >>= 2;
  }
  for (int i = 0; i < 32 && bit != 0; ++i) {
    if (v >= res + bit) {
      v -= res + bit;
      res = (res >> 1) + bit;
    } else {
      res >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<std::uint32_t>(res);
}

/// Square root of a non-negative Q<F> (negative inputs return 0 and count a saturation).
template <int F>
constexpr Q<F> sqrt(Q<F> a) {
  if (a.raw() <= 0) {
    if (a.raw() < 0) {
      note_saturation();
    }
    return Q<F>::from_raw(0);
  }
  // sqrt(raw · 2^-F) · 2^F = sqrt(raw · 2^F)
  return Q<F>::from_raw(static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(a.raw()) << F)));
}

}  // namespace adcs::fixed

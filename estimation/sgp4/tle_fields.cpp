#include "estimation/sgp4/tle_fields.hpp"

namespace adcs::est::tle_detail {
namespace {

// Exact powers of ten (all representable in double up to 1e22).
constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8,
                             1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16};
constexpr int kMaxDigits = 15;  // integer mantissa stays below 2^53: conversion is exact

int skip_blanks(Field f, int i) {
  while (i < f.n && f.p[i] == ' ') ++i;
  return i;
}

}  // namespace

int bounded_length(const char* s, int max_len) {
  int n = 0;
  while (n < max_len && s[n] != '\0') ++n;
  return n;
}

bool read_unsigned(Field f, bool allow_blank, std::uint32_t& out) {
  int i = skip_blanks(f, 0);
  if (i == f.n) {
    out = 0;
    return allow_blank;
  }
  std::uint32_t v = 0;
  for (; i < f.n; ++i) {
    if (!is_digit(f.p[i])) return false;
    v = v * 10U + static_cast<std::uint32_t>(f.p[i] - '0');  // fields are <= 5 digits
  }
  out = v;
  return true;
}

bool read_decimal(Field f, double& out) {
  int i = skip_blanks(f, 0);
  double sign = 1.0;
  if (i < f.n && (f.p[i] == '-' || f.p[i] == '+')) {
    sign = f.p[i] == '-' ? -1.0 : 1.0;
    ++i;
  }
  std::uint64_t mantissa = 0;
  int digits = 0;
  int frac_digits = -1;  // -1: no '.' seen yet
  for (; i < f.n; ++i) {
    const char c = f.p[i];
    if (c == '.' && frac_digits < 0) {
      frac_digits = 0;
      continue;
    }
    if (!is_digit(c) || digits >= kMaxDigits) return false;
    mantissa = mantissa * 10U + static_cast<std::uint64_t>(c - '0');
    ++digits;
    if (frac_digits >= 0) ++frac_digits;
  }
  if (digits == 0) return false;
  const int scale = frac_digits < 0 ? 0 : frac_digits;
  out = sign * (static_cast<double>(mantissa) / kPow10[scale]);
  return true;
}

bool read_implied_fraction(Field f, double& out) {
  if (f.n > kMaxDigits) return false;
  std::uint64_t mantissa = 0;
  for (int i = 0; i < f.n; ++i) {
    if (!is_digit(f.p[i])) return false;
    mantissa = mantissa * 10U + static_cast<std::uint64_t>(f.p[i] - '0');
  }
  out = static_cast<double>(mantissa) / kPow10[f.n];
  return true;
}

bool read_exponent_field(Field f, double& out) {
  if (f.n != 8) return false;
  const char s = f.p[0];
  if (s != ' ' && s != '+' && s != '-') return false;
  // Mantissa: columns 2-6, leading blanks allowed, at least one digit.
  std::uint32_t mantissa = 0;
  if (!read_unsigned(Field{f.p + 1, 5}, false, mantissa)) return false;
  const char es = f.p[6];
  if ((es != '+' && es != '-') || !is_digit(f.p[7])) return false;
  const int e = f.p[7] - '0';
  // 0.MMMMM * 10^(+-e) = MMMMM * 10^(+-e - 5).
  const int p = (es == '-' ? -e : e) - 5;
  const double m = static_cast<double>(mantissa);
  const double v = p < 0 ? m / kPow10[-p] : m * kPow10[p];
  out = s == '-' ? -v : v;
  return true;
}

}  // namespace adcs::est::tle_detail

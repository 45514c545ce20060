// Fixed-column field readers used by the TLE parser (internal to estimation/sgp4).
// All loops are bounded by the field width; nothing allocates.
#pragma once
#include <cstdint>

namespace adcs::est::tle_detail {

/// A view of columns [first, last] (1-based, inclusive) of a TLE line.
struct Field {
  const char* p;  //!< first character
  int n;          //!< number of characters
};

constexpr Field columns(const char* line, int first, int last) {
  return Field{line + (first - 1), last - first + 1};
}

constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// Length of a NUL-terminated string, counting at most max_len characters.
int bounded_length(const char* s, int max_len);

/// Unsigned integer: leading blanks, then digits to the end of the field.
/// allow_blank: an all-blank field reads as 0.
bool read_unsigned(Field f, bool allow_blank, std::uint32_t& out);

/// Decimal number "[blanks][sign]digits[.digits]" or "[blanks][sign].digits" filling the
/// field to its end. The value is (integer of all digits) / 10^(digits after '.'): one
/// correctly rounded division, the same double strtod would return.
bool read_decimal(Field f, double& out);

/// Implied-decimal fraction: all n characters digits, value = digits / 10^n (eccentricity).
bool read_implied_fraction(Field f, double& out);

/// TLE exponent notation "sMMMMMsE" (8 columns): value = +-0.MMMMM * 10^(+-E).
/// Blanks are allowed before the mantissa digits and as the leading sign.
bool read_exponent_field(Field f, double& out);

}  // namespace adcs::est::tle_detail

// Shared helpers of the `adcs_model` host tool (host only: exceptions and heap are fine).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "estimation/time/calendar.hpp"

namespace adcs::cli {

/// Bad input from the user (malformed TLE, out-of-range date, bad number, ...): the tool
/// prints what() to stderr and exits with kExitBadInput.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Well-formed input that the model cannot handle (deep-space TLE, SGP4 init failure).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitModel = 3;

/// Throws UsageError("<what>: not a finite number") unless v is finite.
double require_finite(double v, const std::string& what);

/// Parses "YYYY-MM-DDTHH:MM:SS[.f]Z" (estimation/time/iso8601.hpp) and returns the split
/// Julian date in TT. UsageError on syntax errors, out-of-range fields and dates outside the
/// leap-second table (1972 .. its validity date).
est::JulianDate jd_tt_from_iso_utc(const std::string& utc);

/// Parses "x,y,z" already split by CLI11 into exactly three finite numbers.
std::vector<double> require_vec3(const std::vector<double>& v, const std::string& what);

}  // namespace adcs::cli

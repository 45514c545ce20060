#include "host_sim/cli/cli_common.hpp"

#include <cmath>
#include <cstdio>

#include "estimation/time/iso8601.hpp"
#include "estimation/time/leap_seconds.hpp"
#include "estimation/time/time_scales.hpp"

namespace adcs::cli {

double require_finite(double v, const std::string& what) {
  if (!std::isfinite(v)) {
    throw UsageError(what + ": not a finite number");
  }
  return v;
}

est::JulianDate jd_tt_from_iso_utc(const std::string& utc) {
  const Result<est::CalendarDate> c = est::parse_iso8601_utc(utc.c_str(), utc.size() + 1);
  if (!c.ok()) {
    if (c.status() == Status::OutOfRange) {
      throw UsageError("--utc '" + utc + "': a field is out of range (month, day, hour, ...)");
    }
    throw UsageError("--utc '" + utc + "': not an ISO-8601 UTC time YYYY-MM-DDTHH:MM:SS[.f]Z");
  }
  const Result<est::JulianDate> jd = est::jd_tt_from_utc(c.value());
  if (!jd.ok()) {
    const est::LeapSecondTable& t = est::default_leap_seconds();
    char until[16];
    std::snprintf(until, sizeof until, "%04d-%02d-%02d", t.valid_until_year, t.valid_until_month,
                  t.valid_until_day);
    if (jd.status() == Status::OutOfRange) {
      throw UsageError("--utc '" + utc + "': date out of range: UTC->TT needs the leap-second "
                       "table, known from 1972-01-01 to " + until);
    }
    throw UsageError("--utc '" + utc + "': not a valid UTC instant (23:59:60 on a day "
                     "without a leap second?)");
  }
  return jd.value();
}

std::vector<double> require_vec3(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 3) {
    throw UsageError(what + ": expected three comma-separated numbers x,y,z, got " +
                     std::to_string(v.size()));
  }
  for (double x : v) {
    require_finite(x, what);
  }
  return v;
}

}  // namespace adcs::cli

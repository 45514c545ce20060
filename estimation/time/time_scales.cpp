#include "estimation/time/time_scales.hpp"

namespace adcs::est {
namespace {

Result<JulianDate> shifted(const CalendarDate& utc, const LeapSecondTable& table, double extra_s) {
  const Result<int> dat = tai_minus_utc_s(utc, table);
  if (!dat.ok()) {
    return dat.status();
  }
  // During 23:59:60.x jd_from_calendar lands on the next day's first second while TAI−UTC
  // still has the old value: the sum is the correct TAI instant.
  const Result<JulianDate> jd = jd_from_calendar(utc);
  if (!jd.ok()) {
    return jd.status();
  }
  JulianDate out = jd.value();
  out.frac += (static_cast<double>(dat.value()) + extra_s) / kSecondsPerDay;
  return normalized(out);
}

}  // namespace

Result<JulianDate> jd_tai_from_utc(const CalendarDate& utc, const LeapSecondTable& table) {
  return shifted(utc, table, 0.0);
}

Result<JulianDate> jd_tt_from_utc(const CalendarDate& utc, const LeapSecondTable& table) {
  return shifted(utc, table, kTtMinusTaiS);
}

}  // namespace adcs::est

// UTC calendar dates and split Julian dates (day part + fraction, so that a JD near 2.46e6
// keeps microsecond resolution in double). Proleptic Gregorian calendar.
//
// References: Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed., §3.5
// (Julian date, Algorithm 14 JDAY); the day-count arithmetic is the standard civil-from-days
// integer algorithm (H. Hinnant, "chrono-compatible low-level date algorithms"), valid for
// any Gregorian date and free of loops.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"

namespace adcs::est {

/// A calendar instant in some time scale (UTC unless a function says otherwise).
struct CalendarDate {
  int year = 2000;     //!< Gregorian year
  int month = 1;       //!< 1..12
  int day = 1;         //!< 1..days in month
  int hour = 0;        //!< 0..23
  int minute = 0;      //!< 0..59
  double second = 0;   //!< [s] 0 <= s < 60, or < 61 at 23:59 (leap second, UTC only)
};

/// Julian date split in two parts: jd = day + frac. Functions here return day = JD at 0h
/// (ends in .5) and 0 <= frac < 1 (fraction of a 86400 s day), but any split is accepted.
struct JulianDate {
  double day = 2451544.5;  //!< [d]
  double frac = 0.5;       //!< [d]
  constexpr double jd() const { return day + frac; }  //!< single double (loses ~20 us)
};

inline constexpr double kJdJ2000 = 2451545.0;     //!< JD of J2000.0 (2000-01-01T12:00 TT)
inline constexpr double kMjdOffset = 2400000.5;   //!< JD − MJD [d]
inline constexpr double kDaysPerCentury = 36525.0;
inline constexpr double kSecondsPerDay = 86400.0;

/// Days since 1970-01-01 of a Gregorian date (no validation).
std::int64_t days_from_civil(int year, int month, int day);
/// Gregorian date of a day count since 1970-01-01.
void civil_from_days(std::int64_t days, int* year, int* month, int* day);

/// Number of days in a month (0 for an invalid month).
int days_in_month(int year, int month);

/// Checks ranges of every field. A second in [60, 61) is accepted only at 23:59 (possible
/// leap second; whether that day really has one is the leap-second table's business).
[[nodiscard]] Status validate(const CalendarDate& c);

/// Split JD of a calendar instant: day = JD of 0h, frac = (h·3600 + m·60 + s)/86400.
/// A leap second 23:59:60.x maps onto the first second of the next day (JD cannot hold it;
/// use the calendar or MissionTime for time-scale conversions). Years 1..9999.
Result<JulianDate> jd_from_calendar(const CalendarDate& c);

/// Calendar instant of a split JD (inverse of jd_from_calendar; never yields second 60).
CalendarDate calendar_from_jd(const JulianDate& jd);

/// Moves whole days from frac into day so that 0 <= frac < 1 (day itself is not rounded).
JulianDate normalized(const JulianDate& jd);

/// Julian centuries since J2000.0 of a split JD, computed without losing the fraction.
double centuries_since_j2000(const JulianDate& jd);

}  // namespace adcs::est

// UTC -> TAI -> TT. TT = TAI + 32.184 s (IAU 1991 Res. A4 / IERS Conventions 2010 §5.1);
// TDB is taken equal to TT (|TDB − TT| < 2 ms, far below what the sun model resolves).
// UT1 is taken equal to UTC onboard (|UT1 − UTC| < 0.9 s by definition of UTC; ~0.004°
// of Earth rotation at most).
#pragma once
#include "common/core/status.hpp"
#include "estimation/time/calendar.hpp"
#include "estimation/time/leap_seconds.hpp"

namespace adcs::est {

inline constexpr double kTtMinusTaiS = 32.184;  //!< [s]

/// Split JD in TAI of a UTC calendar instant (leap seconds handled through the table).
Result<JulianDate> jd_tai_from_utc(const CalendarDate& utc,
                                   const LeapSecondTable& table = default_leap_seconds());
/// Split JD in TT of a UTC calendar instant. OutOfRange past the table's validity.
Result<JulianDate> jd_tt_from_utc(const CalendarDate& utc,
                                  const LeapSecondTable& table = default_leap_seconds());

}  // namespace adcs::est

// The time the firmware keeps after a time-sync telecommand.
//
// MissionTime counts SI seconds (the onboard oscillator's seconds, i.e. a TAI-like,
// leap-second-free scale) elapsed since the mission epoch
//     E = 2000-01-01T12:00:00 UTC  (= 12:00:32 TAI = 12:01:04.184 TT; TAI − UTC was 32 s),
// stored as int64 seconds + int32 microseconds (0 <= us < 1 000 000; negative times have
// s < 0 and us >= 0). Because the count has no leap seconds:
//   * TT (for the sun model) follows without any table: JD_TT = 2451545.0 + (t + 64.184 s)/86400;
//   * UTC (for SGP4 tsince, GMST, telemetry) needs the leap-second table, and fails with
//     Status::OutOfRange past its validity date (see leap_seconds.hpp);
//   * a leap second does not disturb the onboard clock; it only changes the UTC labels.
// Ground sends UTC in the time-sync telecommand; mission_time_from_utc() converts once.
#pragma once
#include <cstdint>

#include "common/core/status.hpp"
#include "estimation/time/calendar.hpp"
#include "estimation/time/leap_seconds.hpp"

namespace adcs::est {

struct MissionTime {
  std::int64_t s = 0;   //!< [s] whole SI seconds since 2000-01-01T12:00:00 UTC
  std::int32_t us = 0;  //!< [us] 0..999999
};

inline constexpr int kEpochTaiMinusUtcS = 32;  //!< TAI − UTC at the mission epoch [s]

/// Total microseconds (exact for |t| < 292 000 years).
constexpr std::int64_t to_us(const MissionTime& t) { return t.s * 1000000 + t.us; }
/// MissionTime from total microseconds (floor division keeps 0 <= us < 1e6).
MissionTime from_us(std::int64_t total_us);
/// t + dt_us.
MissionTime add_us(const MissionTime& t, std::int64_t dt_us);

/// Mission time of a UTC instant (rounded to the microsecond; 23:59:60.x accepted on
/// leap-second days). OutOfRange before 1972 or past the table's validity.
Result<MissionTime> mission_time_from_utc(const CalendarDate& utc,
                                          const LeapSecondTable& table = default_leap_seconds());
/// UTC calendar of a mission time (yields 23:59:60.x inside a leap second).
Result<CalendarDate> utc_from_mission_time(const MissionTime& t,
                                           const LeapSecondTable& table = default_leap_seconds());
/// Split JD in UTC (≈ UT1 for GMST, SGP4 tsince). During a leap second see jd_from_calendar().
Result<JulianDate> jd_utc_from_mission_time(const MissionTime& t,
                                            const LeapSecondTable& table = default_leap_seconds());
/// Split JD in TT; exact, no table needed.
JulianDate jd_tt_from_mission_time(const MissionTime& t);

}  // namespace adcs::est

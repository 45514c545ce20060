// Leap seconds: TAI − UTC as a table, with an explicit validity date.
//
// Source of the entries: IERS Bulletin C (every bulletin since C 1) — the steps from
// 1972-01-01 (10 s) to 2017-01-01 (37 s). Cross-checked against ERFA's eraDat by
// tests/unit/time (tests/unit/time/time_oracle_data.hpp, from scripts/oracle_sun.py).
//
// VALIDITY ASSUMPTION: UTC − TAI = −37 s "until further notice" (Bulletin C 54 onwards).
// A leap second can only be inserted at the end of June or December and is announced about
// six months ahead. The default table is declared valid through 2027-06-30 (inclusive),
// i.e. it assumes that Bulletin C 72 (July 2026) announced no leap second for the end of
// December 2026. That bulletin was not available when this table was written (the last
// one seen was C 70, July 2025: no step at the end of December 2025). Extend kValidUntil
// after each further bulletin; past the validity date every conversion that needs the table
// returns Status::OutOfRange instead of guessing.
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/core/status.hpp"
#include "estimation/time/calendar.hpp"

namespace adcs::est {

/// From 0h UTC of the 1st of (year, month) on, TAI − UTC = tai_minus_utc_s.
struct LeapSecondEntry {
  std::int16_t year;
  std::int8_t month;
  std::int8_t tai_minus_utc_s;  //!< [s]
};

struct LeapSecondTable {
  const LeapSecondEntry* entries;  //!< ascending dates, steps of +1 s
  std::size_t count;
  int valid_until_year;   //!< last UTC day (inclusive) the table is known to be complete for
  int valid_until_month;
  int valid_until_day;
};

/// The built-in table (1972-01-01 .. 2017-01-01, valid through 2027-06-30, see above).
const LeapSecondTable& default_leap_seconds();

/// TAI − UTC [s] at a UTC instant. OutOfRange for invalid fields, before 1972-01-01 or after
/// the validity date;
/// InvalidArgument for second >= 60 on a day that does not end with a leap second.
Result<int> tai_minus_utc_s(const CalendarDate& utc,
                            const LeapSecondTable& table = default_leap_seconds());

/// True if the UTC day (year, month, day) ends with a positive leap second (23:59:60).
bool has_leap_second(int year, int month, int day,
                     const LeapSecondTable& table = default_leap_seconds());

}  // namespace adcs::est

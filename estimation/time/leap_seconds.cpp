#include "estimation/time/leap_seconds.hpp"

namespace adcs::est {
namespace {

// IERS Bulletin C: dates on which TAI − UTC changed, and the value from then on.
constexpr LeapSecondEntry kEntries[] = {
    {1972, 1, 10}, {1972, 7, 11}, {1973, 1, 12}, {1974, 1, 13}, {1975, 1, 14},
    {1976, 1, 15}, {1977, 1, 16}, {1978, 1, 17}, {1979, 1, 18}, {1980, 1, 19},
    {1981, 7, 20}, {1982, 7, 21}, {1983, 7, 22}, {1985, 7, 23}, {1988, 1, 24},
    {1990, 1, 25}, {1991, 1, 26}, {1992, 7, 27}, {1993, 7, 28}, {1994, 7, 29},
    {1996, 1, 30}, {1997, 7, 31}, {1999, 1, 32}, {2006, 1, 33}, {2009, 1, 34},
    {2012, 7, 35}, {2015, 7, 36}, {2017, 1, 37},
};

constexpr LeapSecondTable kDefault{kEntries, sizeof(kEntries) / sizeof(kEntries[0]), 2027, 6, 30};

int month_index(int year, int month) { return year * 12 + (month - 1); }

}  // namespace

const LeapSecondTable& default_leap_seconds() { return kDefault; }

bool has_leap_second(int year, int month, int day, const LeapSecondTable& table) {
  if (day != days_in_month(year, month)) {
    return false;
  }
  const int next = month_index(year, month) + 1;
  for (std::size_t i = 1; i < table.count; ++i) {
    if (month_index(table.entries[i].year, table.entries[i].month) == next) {
      return table.entries[i].tai_minus_utc_s - table.entries[i - 1].tai_minus_utc_s == 1;
    }
  }
  return false;
}

Result<int> tai_minus_utc_s(const CalendarDate& utc, const LeapSecondTable& table) {
  const Status valid = validate(utc);
  if (!ok(valid)) {
    return valid;  // OutOfRange for a field outside its range, as jd_from_calendar()
  }
  if (table.count == 0) {
    return Status::NotReady;
  }
  const std::int64_t d = days_from_civil(utc.year, utc.month, utc.day);
  if (d > days_from_civil(table.valid_until_year, table.valid_until_month, table.valid_until_day)) {
    return Status::OutOfRange;
  }
  if (utc.second >= 60.0 && !has_leap_second(utc.year, utc.month, utc.day, table)) {
    return Status::InvalidArgument;
  }
  const int m = month_index(utc.year, utc.month);
  for (std::size_t i = table.count; i > 0; --i) {
    const LeapSecondEntry& e = table.entries[i - 1];
    if (m >= month_index(e.year, e.month)) {
      return static_cast<int>(e.tai_minus_utc_s);
    }
  }
  return Status::OutOfRange;  // before 1972-01-01: UTC had rubber seconds, not supported
}

}  // namespace adcs::est
